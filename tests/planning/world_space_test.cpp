// Planning over a real world::World (OctoMap + distance field + FCL): paths re-checked with FCL.
#include "manobra/planning/world_space.h"

#include <gtest/gtest.h>

#include "manobra/planning/follower.h"
#include "manobra/planning/plan.h"
#include "room_fixture.h"

namespace manobra::planning {
namespace {

using world::Aabb;
using world::Occupancy;
using world::Point;

/// The planning tests' room (a wall at x = 5 with a 1.2 m door at y ∈ [4, 5.2]) for a sphere
/// vehicle of the given radius.
world::World room_with_door(double vehicle_radius) {
  return testing::room(vehicle_radius,
                       world::Vehicle::defaults(world::VehicleKind::Multirotor).max_speed);
}

TEST(WorldSpace, PlansThroughTheDoorAndFclAgrees) {
  const world::World w = room_with_door(0.25);
  const WorldSpace space(w.checker());
  PlanRequest req;
  req.bounds = space.bounds();
  req.start = {{2, 2, 1.5}, 0};
  req.goal = {{8, 2, 1.5}, 0};
  req.seed = 5;
  ASSERT_FALSE(space.segment_free(req.start, req.goal));
  const PlanResult r = plan(req, space);
  ASSERT_EQ(r.status, PlanStatus::Solved) << r.message;
  EXPECT_TRUE(path_free_exact(w.checker(), r.path, 0.02));
  // The only way is the door.
  bool through_door = false;
  for (std::size_t i = 1; i < r.path.size(); ++i) {
    const auto& a = r.path[i - 1].position;
    const auto& b = r.path[i].position;
    if ((a.x() - 5.0) * (b.x() - 5.0) <= 0.0) {
      const double t = (5.0 - a.x()) / (b.x() - a.x());
      const double y = a.y() + t * (b.y() - a.y());
      through_door = y > 4.0 && y < 5.2;
    }
  }
  EXPECT_TRUE(through_door);
  // The field's distance is a lower bound that may undershoot by up to a voxel; FCL (above) is
  // the ground truth.
  EXPECT_GT(r.min_clearance, -0.1);
}

// A flat box flown along the wall 0.2 m from it: FCL calls every pose free, and the reported
// clearance is the box's own distance to the wall (within a voxel), not its bounding sphere's
// (which reaches 0.43 m past the wall).
TEST(WorldSpace, ReportedClearanceIsTheShapesOwnAndNeverNegativeWhereFree) {
  world::Vehicle v = world::Vehicle::defaults(world::VehicleKind::FixedWing);
  v.shape = world::Shape{world::ShapeType::Box, 0.0, 0.0, Eigen::Vector3d(0.3, 1.2, 0.2), false};
  v.safety_margin = 0.0;
  auto w = world::World::create(std::make_shared<world::Map>(testing::room_map()), v);
  ASSERT_TRUE(w) << w.error();
  const WorldSpace space(w->checker());
  const Path path{{{4.45, 1.0, 1.5}, 0.0}, {{4.45, 3.0, 1.5}, 0.0}};
  ASSERT_TRUE(path_free_exact(w->checker(), path, 0.02));
  EXPECT_LT(space.clearance(path.front()), 0.0) << "the bounding sphere's bound";
  const double reported = min_clearance(space, path);
  EXPECT_GE(reported, 0.0);
  EXPECT_LE(reported, 0.2 + 1e-6);
  EXPECT_GE(reported, 0.2 - w->checker().resolution());
  for (const auto& p : path) {
    EXPECT_GE(space.measured_clearance(p), 0.0);
    EXPECT_GE(space.measured_clearance(p), space.clearance(p));
  }
}

// A simplified Dubins plan through the door, climbing 1 m, flown by the follower: never tighter
// than the turn radius, never climbing faster than the climb rate, free by FCL.
TEST(WorldSpace, SimplifiedCurvePlanFlownKeepsTheTurnAndClimbLimits) {
  const world::World w = room_with_door(0.2);
  const WorldSpace space(w.checker());
  PlanRequest req;
  req.bounds = space.bounds();
  req.space = SpaceKind::DubinsAltitude;
  req.turn_radius = 0.8;
  req.start = {{2, 2, 1.0}, 0};
  req.goal = {{8, 2, 2.0}, 0};
  req.budget.max_checks = 1'000'000;
  for (std::uint32_t seed = 1; seed <= 3; ++seed) {
    req.seed = seed;
    const PlanResult r = plan(req, space);
    ASSERT_EQ(r.status, PlanStatus::Solved) << r.message;
    EXPECT_LE(r.length, r.raw_length + 1e-6);
    constexpr double kClimb = 0.25, kStep = 0.05;
    auto f = PathFollower::make(r.path, 2.0, MotionLimits{2.0, kClimb, 0.0, kClimb});
    ASSERT_TRUE(f) << f.error();
    Path flown{f->pose()};
    std::vector<Eigen::Vector3d> track{f->pose().position};
    while (!f->arrived() && flown.size() < 100'000) {
      f->advance(kStep);
      EXPECT_LE(std::abs(f->pose().position.z() - flown.back().position.z()),
                kClimb * kStep + 1e-9);
      flown.push_back(f->pose());
      track.push_back(f->pose().position);
    }
    ASSERT_TRUE(f->arrived());
    EXPECT_GE(testing::tightest_turn(track), 0.9 * req.turn_radius) << "seed " << seed;
    EXPECT_TRUE(path_free_exact(w.checker(), flown, 0.02)) << "seed " << seed;
  }
}

TEST(WorldSpace, FclOnlyCheckingAsksFclAndStillPlansThroughTheDoor) {
  const world::World w = room_with_door(0.25);
  const WorldSpace fast(w.checker());
  const WorldSpace fcl(w.checker(), 0.0, Checking::FclOnly);
  EXPECT_EQ(fcl.checking(), Checking::FclOnly);
  // On and around the wall, every pose is answered as FCL answers it.
  for (double x = 4.3; x <= 5.7; x += 0.05)
    for (double y = 3.0; y <= 6.0; y += 0.1) {
      const YawPose p{{x, y, 1.5}, 0.3};
      EXPECT_EQ(fcl.pose_free(p), w.checker().check_exact(to_world(p)) == world::Validity::Free)
          << x << "," << y;
    }
  // A motion through the wall is refused by both; one along the free side by neither.
  const YawPose a{{4.0, 1.0, 1.5}, 0}, b{{6.0, 1.0, 1.5}, 0}, c{{4.0, 3.0, 1.5}, 0};
  EXPECT_FALSE(fcl.segment_free(a, b));
  EXPECT_FALSE(fast.segment_free(a, b));
  EXPECT_TRUE(fcl.segment_free(a, c));
  EXPECT_TRUE(fast.segment_free(a, c));
  PlanRequest req;
  req.bounds = fcl.bounds();
  req.start = {{2, 2, 1.5}, 0};
  req.goal = {{8, 2, 1.5}, 0};
  req.seed = 5;
  const PlanResult r = plan(req, fcl);
  ASSERT_EQ(r.status, PlanStatus::Solved) << r.message;
  EXPECT_TRUE(path_free_exact(w.checker(), r.path, 0.02));
}

TEST(WorldSpace, FclOnlyMotionsAreSampledByFclEveryResolutionStep) {
  const world::World w = room_with_door(0.25);
  const WorldSpace fast(w.checker());
  const WorldSpace fcl(w.checker(), 0.0, Checking::FclOnly);
  EXPECT_EQ(fast.motion_checking(), MotionChecking::Clearance);
  EXPECT_EQ(fcl.motion_checking(), MotionChecking::Sampled);
  // A free straight motion of 3 m: clearance balls certify it with a few lookups, FCL alone
  // checks a pose every resolution() along it.
  PlanRequest req;
  req.bounds = fcl.bounds();
  req.start = {{1, 1, 1.5}, 0};
  req.goal = {{4, 1, 1.5}, 0};
  req.simplify = false;
  const PlanResult by_fcl = plan(req, fcl);
  const PlanResult by_field = plan(req, fast);
  ASSERT_EQ(by_fcl.status, PlanStatus::Solved) << by_fcl.message;
  ASSERT_EQ(by_field.status, PlanStatus::Solved) << by_field.message;
  EXPECT_GE(static_cast<double>(by_fcl.checks), 3.0 / fcl.resolution());
  EXPECT_LT(by_field.checks, 20u);
  // Dubins curves through the door, FCL alone: the path is free by FCL at a finer step.
  req.space = SpaceKind::DubinsAltitude;
  req.turn_radius = 0.6;
  req.start = {{2, 2, 1.0}, 0};
  req.goal = {{8, 2, 2.0}, 0};
  req.budget.max_checks = 2'000'000;
  const PlanResult curved = plan(req, fcl);
  ASSERT_EQ(curved.status, PlanStatus::Solved) << curved.message;
  EXPECT_TRUE(path_free_exact(w.checker(), curved.path, 0.02));
}

TEST(WorldSpace, DubinsPathOverTheWorldIsFree) {
  const world::World w = room_with_door(0.2);
  const WorldSpace space(w.checker());
  PlanRequest req;
  req.space = SpaceKind::DubinsAltitude;
  req.turn_radius = 0.6;
  req.bounds = space.bounds();
  req.start = {{2, 2, 1.0}, 0};
  req.goal = {{8, 2, 2.0}, 0};
  req.budget.max_checks = 400'000;
  const PlanResult r = plan(req, space);
  ASSERT_EQ(r.status, PlanStatus::Solved) << r.message;
  EXPECT_TRUE(path_free_exact(w.checker(), r.path, 0.02));
}

TEST(WorldSpace, GoalInsideTheWallIsInvalid) {
  const world::World w = room_with_door(0.25);
  const WorldSpace space(w.checker());
  PlanRequest req;
  req.bounds = space.bounds();
  req.start = {{2, 2, 1.5}, 0};
  req.goal = {{5, 2, 1.5}, 0};
  EXPECT_EQ(plan(req, space).status, PlanStatus::InvalidGoal);
}

TEST(WorldSpace, AnObstacleAddedLaterBlocksANewSnapshotOnly) {
  world::World w = room_with_door(0.25);
  const WorldSpace before(w.checker());
  const YawPose a{{1, 1, 1.5}, 0}, b{{4, 1, 1.5}, 0};
  ASSERT_TRUE(before.segment_free(a, b));
  ASSERT_TRUE(w.add_obstacle(world::Obstacle::box(Point(2.5, 1, 1.5), {0.6, 1.0, 1.0})));
  const WorldSpace after(w.checker());
  EXPECT_FALSE(after.segment_free(a, b));
  EXPECT_TRUE(before.segment_free(a, b));
  EXPECT_FALSE(path_free_exact(after.checker(), {a, b}, 0.02));
}

}  // namespace
}  // namespace manobra::planning
