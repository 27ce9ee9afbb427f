// On the shipped tunnel map, the tunnel action's query (an asymptotically optimal planner with
// the clearance objective) keeps farther from the walls than RRTConnect on the same query.
#include <gtest/gtest.h>

#include <filesystem>

#include "manobra/planning/plan.h"
#include "manobra/planning/planners.h"
#include "manobra/planning/world_space.h"
#include "manobra/world/world.h"

namespace manobra::planning {
namespace {

TEST(TunnelClearance, BeatsRRTConnectOnTheShippedTunnel) {
  auto map = world::Map::load(std::filesystem::path(MANOBRA_SOURCE_DIR) / "maps/tunnel.bt");
  ASSERT_TRUE(map) << map.error().text();
  auto w = world::World::create(std::make_shared<world::Map>(std::move(*map)),
                                world::Vehicle::defaults(world::VehicleKind::Multirotor));
  ASSERT_TRUE(w) << w.error();
  const WorldSpace space(w->checker());
  PlanRequest r;
  r.bounds = space.bounds();
  r.start = {{3.0, 20.31, 3.497}, 0};  // tunnel_entry and tunnel_mid of maps/tunnel.points.json
  r.goal = {{50.0, 26.156, 3.39}, 0};
  r.seed = 7;
  r.budget.max_checks = 200'000;  // what TIME_LIMIT="2" gives the action
  r.budget.max_iterations = 10'000;
  PlanRequest fast = r;
  fast.planner = "RRTConnect";
  PlanRequest tunnel = r;
  tunnel.planner = std::string(kDefaultOptimizingPlanner);
  tunnel.objective = Objective::ClearanceAndLength;
  const PlanResult a = plan(fast, space), b = plan(tunnel, space);
  ASSERT_EQ(a.status, PlanStatus::Solved) << a.message;
  ASSERT_EQ(b.status, PlanStatus::Solved) << b.message;
  EXPECT_GT(b.min_clearance, a.min_clearance);
  EXPECT_TRUE(path_free_exact(w->checker(), b.path, 0.02));
}

}  // namespace
}  // namespace manobra::planning
