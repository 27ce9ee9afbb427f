// Ground vehicles: they plan at their ride height over the floor, checked by their own shape
// (not its bounding sphere), and never over a hole or off an edge.
#include "manobra/world/ground.h"

#include <gtest/gtest.h>

#include <filesystem>

#include "manobra/planning/plan.h"
#include "manobra/planning/world_space.h"
#include "manobra/world/world.h"

namespace manobra::planning {
namespace {

namespace fs = std::filesystem;
using world::Aabb;
using world::Occupancy;
using world::Point;

/// A 10 × 4 m floor (its top at z = 0, 0.1 m voxels) in open space up to z = 2. `hole`: a gap
/// in the floor at x ∈ [4.5, 5.5], across y ∈ [hole_y0, hole_y1].
std::shared_ptr<world::Map> floor_map(double hole_y0 = 0.0, double hole_y1 = 0.0) {
  auto map = std::make_shared<world::Map>(0.1);
  map->set_box(Aabb{Point(0, 0, -0.4), Point(10, 4, 2)}, Occupancy::Free);
  map->set_box(Aabb{Point(0, 0, -0.2), Point(10, 4, 0)}, Occupancy::Occupied);
  if (hole_y1 > hole_y0)
    map->set_box(Aabb{Point(4.5, hole_y0, -0.2), Point(5.5, hole_y1, 0)}, Occupancy::Free);
  map->prune();
  return map;
}

world::World floor_world(double hole_y0 = 0.0, double hole_y1 = 0.0,
                         world::VehicleKind kind = world::VehicleKind::Ground) {
  auto w = world::World::create(floor_map(hole_y0, hole_y1), world::Vehicle::defaults(kind));
  EXPECT_TRUE(w) << w.error();
  return std::move(*w);
}

/// Every segment of the path free and on the floor, as WorldSpace::segment_free decides it.
bool segments_free(const WorldSpace& space, const Path& path) {
  for (std::size_t i = 1; i < path.size(); ++i)
    if (!space.segment_free(path[i - 1], path[i])) return false;
  return true;
}

double ride(const world::World& w) {
  return world::ride_height(w.checker(), 0.0);
}

PlanRequest across(const WorldSpace& space, double z, double y = 2.0) {
  PlanRequest req;
  req.bounds = space.bounds();
  req.start = {{1, y, z}, 0};
  req.goal = {{9, y, z}, 0};
  req.seed = 3;
  return req;
}

TEST(Ground, TheRideHeightIsTheShapesHalfHeightWithItsMarginOverTheFloor) {
  const world::World w = floor_world();
  // The default ground vehicle: a vertical cylinder 0.6 m long, margin 0.1 m.
  EXPECT_NEAR(world::half_height(w.checker().shape()), 0.4, 1e-9);
  EXPECT_NEAR(ride(w), 0.4 + 0.025, 1e-9);
  const auto on = world::ground_contact(w.checker(), world::Pose::at(2, 2, ride(w)));
  EXPECT_TRUE(on.supported);
  ASSERT_TRUE(on.floor_top);
  EXPECT_NEAR(*on.floor_top, 0.0, 1e-9);
}

TEST(Ground, AWheelOverAHoleOrOffTheEdgeIsNotSupported) {
  const world::World w = floor_world(1.5, 2.5);
  const double z = ride(w);
  const auto over = world::ground_contact(w.checker(), world::Pose::at(5, 2, z));
  EXPECT_FALSE(over.supported);
  // A rim point over the hole: the centre stands on the floor, one side does not.
  const auto rim = world::ground_contact(w.checker(), world::Pose::at(4.3, 2, z));
  EXPECT_FALSE(rim.supported);
  EXPECT_GT(rim.unsupported.x(), 4.5);
  // Off the floor's edge at x = 10, the map's free space goes on to nothing below.
  EXPECT_FALSE(world::ground_contact(w.checker(), world::Pose::at(9.8, 2, z)).supported);
  // Too high over the floor to touch it.
  EXPECT_FALSE(world::ground_contact(w.checker(), world::Pose::at(2, 2, z + 0.5)).supported);
  EXPECT_TRUE(world::ground_contact(w.checker(), world::Pose::at(2, 2, z)).supported);
}

TEST(Ground, PlansAtItsRideHeightOnTheFloorAndFclAgrees) {
  const world::World w = floor_world();
  const WorldSpace space(w.checker());
  ASSERT_TRUE(space.on_ground());
  const double z = ride(w);
  const PlanResult r = plan(across(space, z), space);
  ASSERT_EQ(r.status, PlanStatus::Solved) << r.message;
  for (const auto& p : r.path) {
    EXPECT_EQ(p.position.z(), z);
    EXPECT_TRUE(space.supported(p));
  }
  EXPECT_TRUE(path_free_exact(w.checker(), r.path, 0.02));
  EXPECT_GE(r.min_clearance, 0.0);
}

TEST(Ground, GoesRoundAHoleAndRefusesOneItCannotPass) {
  {
    const world::World w = floor_world(1.0, 3.0);
    const WorldSpace space(w.checker());
    const PlanResult r = plan(across(space, ride(w)), space);
    ASSERT_EQ(r.status, PlanStatus::Solved) << r.message;
    for (const auto& p : r.path) EXPECT_TRUE(space.supported(p)) << p.position.transpose();
    EXPECT_TRUE(segments_free(space, r.path));
    EXPECT_TRUE(path_free_exact(w.checker(), r.path, 0.02));
  }
  const world::World w = floor_world(0.0, 4.0);
  const WorldSpace space(w.checker());
  PlanRequest req = across(space, ride(w));
  req.budget.max_iterations = 3000;
  const PlanResult r = plan(req, space);
  EXPECT_EQ(r.status, PlanStatus::NoSolution) << r.message;
  // The same query for a multirotor, which needs no floor, flies over the hole.
  const world::World flyer = floor_world(0.0, 4.0, world::VehicleKind::Multirotor);
  const WorldSpace air(flyer.checker());
  PlanRequest high = across(air, 1.0);
  high.budget.max_iterations = 3000;
  EXPECT_EQ(plan(high, air).status, PlanStatus::Solved);
}

TEST(Ground, AGoalAtAnotherHeightOrAStartOverAHoleIsRefusedAndSaysWhy) {
  const world::World w = floor_world(1.5, 2.5);
  const WorldSpace space(w.checker());
  PlanRequest up = across(space, ride(w));
  up.goal.position.z() += 0.5;
  const PlanResult climb = plan(up, space);
  EXPECT_EQ(climb.status, PlanStatus::InvalidGoal);
  EXPECT_EQ(climb.message,
            "a ground vehicle stays at its ride height: the goal is 0.50 m above its start");
  PlanRequest hole = across(space, ride(w));
  hole.start.position.x() = 5.0;
  EXPECT_EQ(plan(hole, space).status, PlanStatus::InvalidStart);
}

// The shipped rover on the shipped warehouse: an aisle driven at floor level. Its bounding
// sphere (0.64 m) reaches into the floor there; its cylinder does not.
TEST(Ground, TheShippedRoverDrivesAWarehouseAisleOnTheFloor) {
  const fs::path source = MANOBRA_SOURCE_DIR;
  auto map = world::Map::load(source / "maps/warehouse.bt");
  ASSERT_TRUE(map) << map.error().message;
  auto rover = world::load_vehicle(source / "maps/vehicles/rover.yaml");
  ASSERT_TRUE(rover);
  auto w = world::World::create(std::make_shared<world::Map>(std::move(*map)), *rover);
  ASSERT_TRUE(w) << w.error();
  const WorldSpace space(w->checker());
  const auto contact = world::ground_contact(w->checker(), world::Pose::at(5, 15.5, 2.0));
  ASSERT_TRUE(contact.floor_top);
  const double z = world::ride_height(w->checker(), *contact.floor_top);
  EXPECT_LT(z, 0.7);
  EXPECT_LT(world::ground_contact(w->checker(), world::Pose::at(5, 15.5, z)).floor_top.value_or(9),
            z);
  EXPECT_LT(w->checker().clearance_bound(world::Pose::at(5, 15.5, z)), 0.0);
  PlanRequest req;
  req.bounds = space.bounds();
  req.start = {{5, 15.5, z}, 0};
  req.goal = {{30, 15.5, z}, 0};
  req.seed = 1;
  const PlanResult r = plan(req, space);
  ASSERT_EQ(r.status, PlanStatus::Solved) << r.message;
  EXPECT_TRUE(path_free_exact(w->checker(), r.path, 0.05));
  for (const auto& p : r.path) EXPECT_TRUE(space.supported(p));
}

}  // namespace
}  // namespace manobra::planning
