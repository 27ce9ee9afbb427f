// Every action reaches its goal without collision on the shipped maps, in one mission per map:
// goto a named point, goto a spot with a heading, straight, curve, tunnel, waypoints, hover,
// home. The flown path is re-checked with FCL alone every 2 cm; the flown curve is never tighter
// than its radius. Where straight and curve fly is found from the map (home or a named point,
// and a heading with room ahead), not written down. Not the maze: its 2 m corridors leave no
// room for a straight and a turn at its named points, and RRTConnect does not reach its centre
// within a test's budget.
#include <fmt/format.h>
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <numbers>

#include "manobra/planning/binding.h"
#include "manobra/planning/world_space.h"
#include "room_fixture.h"

namespace manobra::planning {
namespace {

namespace fs = std::filesystem;

struct MapCase {
  std::string map;
  std::string far;     ///< a named point to fly to and back
  int time_limit = 5;  ///< planning budget (s of work) of the legs to and from it
};

/// Where straight and curve fly: a point, a heading, and the room ahead of it.
struct Spot {
  Eigen::Vector3d at;
  double yaw = 0, length = 0, radius = 0;
};

/// A heading at `p` with the straight ahead and the left curve after it clear by 0.1 m.
std::optional<Spot> room_ahead(const WorldSpace& space, const Eigen::Vector3d& p) {
  for (const double radius : {2.0, 1.0, 0.5}) {
    for (const double length : {3.0, 1.5, 0.5}) {
      for (int k = 0; k < 16; ++k) {
        const double yaw = k * std::numbers::pi / 8;
        const Eigen::Vector3d dir(std::cos(yaw), std::sin(yaw), 0), left(-dir.y(), dir.x(), 0);
        bool ok = true;
        for (double s = 0; s <= length && ok; s += 0.05)
          ok = space.clearance({p + s * dir, yaw}) > 0.1;
        const Eigen::Vector3d e = p + length * dir, centre = e + radius * left;
        for (double a = 0; a <= std::numbers::pi / 2 && ok; a += 0.02) {
          const Eigen::Vector3d q = centre - radius * (std::cos(a) * left - std::sin(a) * dir);
          ok = space.clearance({q, yaw + a}) > 0.1;
        }
        if (ok) return Spot{p, yaw, length, radius};
      }
    }
  }
  return std::nullopt;
}

class EveryAction : public ::testing::TestWithParam<MapCase> {};

TEST_P(EveryAction, ReachesItsGoalWithoutCollision) {
  const MapCase& c = GetParam();
  const fs::path source = MANOBRA_SOURCE_DIR;
  mission::Registry registry;
  ASSERT_EQ(mission::register_builtins(registry), mission::RegisterStatus::Ok);
  ASSERT_EQ(register_planning(registry), mission::RegisterStatus::Ok);
  // A first load only to bind the map (the mission text needs the heading found on it).
  auto probe =
      mission::load_mission_text("<MMAN=\"a\"><TTRANS=\"always\" JPM=\"END\"></MMAN>", registry);
  ASSERT_TRUE(probe.mission);
  BindingOptions o;
  o.map = source / "maps" / c.map;
  auto b = Binding::create(o, *probe.mission);
  ASSERT_TRUE(b) << b.error();
  Flight& flight = (*b)->flight();
  const Eigen::Vector3d home = flight.start().position;
  std::optional<Spot> spot = room_ahead(flight.space(), home);
  for (const auto& [name, p] : flight.points()) {
    if (!spot) spot = room_ahead(flight.space(), p);
  }
  ASSERT_TRUE(spot) << "no named point with room for a straight and a curve";
  const double deg = spot->yaw * 180 / std::numbers::pi;
  const double length = spot->length, radius = spot->radius;
  const Eigen::Vector3d ahead =
      spot->at + length * Eigen::Vector3d(std::cos(spot->yaw), std::sin(spot->yaw), 0);
  const std::string step = R"(<TTRANS="failed" JPM="ABORT">
  <TTRANS="done" JPM="{}">
</MMAN>
)";
  std::string text;
  const auto maneuver = [&](const std::string& name, const std::string& action,
                            const std::string& next) {
    text += "<MMAN=\"" + name + "\">\n  " + action + "\n  " + fmt::format(fmt::runtime(step), next);
  };
  maneuver("to_far",
           fmt::format(R"(<MAC="goto" TARGET="{}" SPEED="3" TIME_LIMIT="{}"></MAC>)", c.far,
                       c.time_limit),
           "to_spot");
  maneuver(
      "to_spot",
      fmt::format(R"(<MAC="goto" X="{}" Y="{}" Z="{}" YAW="{}" SPEED="3" TIME_LIMIT="{}"></MAC>)",
                  spot->at.x(), spot->at.y(), spot->at.z(), deg, c.time_limit),
      "straight");
  maneuver("straight", fmt::format(R"(<MAC="straight" LENGTH="{}" SPEED="2"></MAC>)", length),
           "curve");
  maneuver("curve", fmt::format(R"(<MAC="curve" ANGLE="90" RADIUS="{}" SPEED="1"></MAC>)", radius),
           "tunnel");
  maneuver("tunnel",
           fmt::format(R"(<MAC="tunnel" TARGET="{}" SPEED="3" TIME_LIMIT="{}"></MAC>)", c.far,
                       c.time_limit),
           "waypoints");
  maneuver(
      "waypoints",
      fmt::format(R"(<MAC="waypoints" POINTS="home; {},{},{}" SPEED="3" TIME_LIMIT="{}"></MAC>)",
                  ahead.x(), ahead.y(), ahead.z(), c.time_limit),
      "hover");
  maneuver("hover", R"(<MAC="hover" DURATION="1"></MAC>)", "home");
  maneuver("home", fmt::format(R"(<MAC="home" SPEED="3" TIME_LIMIT="{}"></MAC>)", c.time_limit),
           "END");
  auto loaded = mission::load_mission_text(text, registry);
  ASSERT_TRUE(loaded.mission) << mission::format_diagnostic(loaded.diagnostics.at(0)) << text;
  mission::Services services;
  (*b)->provide(services);
  mission::RunOptions run;
  run.services = &services;
  run.until = 900'000'000;
  const testing::Recorded r = testing::record_run(*loaded.mission, run);
  EXPECT_EQ(r.result.outcome, mission::RunOutcome::Completed) << r.result.message;
  for (const char* m : {"to_far", "to_spot", "straight", "curve", "tunnel", "home"}) {
    bool arrived = false;
    for (const auto& e : r.events) arrived = arrived || (e.event == "arrived" && e.maneuver == m);
    EXPECT_TRUE(arrived) << m;
  }
  for (const auto& e : r.events) EXPECT_NE(e.event, "collision") << e.maneuver;
  Path flown;
  std::vector<Eigen::Vector3d> curve;
  for (const FlownSample& s : flight.flown()) {
    flown.push_back(s.pose);
    if (s.maneuver == "curve") curve.push_back(s.pose.position);
  }
  EXPECT_TRUE(flown.back().position.isApprox(home, 1e-6));
  EXPECT_TRUE(path_free_exact((*b)->world().checker(), flown, 0.02));
  ASSERT_GT(curve.size(), 10U);
  EXPECT_GE(testing::tightest_turn(curve), radius * 0.9);
}

INSTANTIATE_TEST_SUITE_P(
    ShippedMaps, EveryAction,
    ::testing::Values(MapCase{"tunnel.bt", "tunnel_mid"}, MapCase{"warehouse.bt", "cross_aisle"},
                      MapCase{"forest.bt", "clearing"}, MapCase{"urban.bt", "crossroads"},
                      MapCase{"cave.bt", "cave_entry"}),
    [](const auto& info) { return info.param.map.substr(0, info.param.map.find('.')); });

}  // namespace
}  // namespace manobra::planning
