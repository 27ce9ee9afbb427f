#include "manobra/planning/follower.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace manobra::planning {
namespace {

const Path kLine{{{0, 0, 0}, 0}, {{10, 0, 0}, 0}};

TEST(Follower, AdvancesAtSpeed) {
  auto f = PathFollower::make(kLine, 2.0, {5.0, 0.0, 0.0});
  ASSERT_TRUE(f);
  f->advance(1.5);
  EXPECT_NEAR(f->pose().position.x(), 3.0, 1e-12);
  EXPECT_NEAR(f->progress(), 0.3, 1e-12);
  EXPECT_FALSE(f->arrived());
  ASSERT_EQ(f->remaining().size(), 2u);
  EXPECT_NEAR(f->remaining().front().position.x(), 3.0, 1e-12);
  f->advance(10.0);
  EXPECT_TRUE(f->arrived());
  EXPECT_DOUBLE_EQ(f->progress(), 1.0);
  EXPECT_TRUE(f->pose().position.isApprox(Eigen::Vector3d(10, 0, 0)));
}

TEST(Follower, SpeedIsClampedToTheVehicle) {
  auto f = PathFollower::make(kLine, 20.0, {4.0, 0.0, 0.0});
  ASSERT_TRUE(f);
  EXPECT_DOUBLE_EQ(f->speed(), 4.0);
  f->advance(1.0);
  EXPECT_NEAR(f->pose().position.x(), 4.0, 1e-12);
}

TEST(Follower, DurationIsTheTimeToArriveLimitsIncluded) {
  // 10 m level at 2 m/s (5 s), then 3 m up over 4 m ahead at a 1 m/s climb limit (3 s).
  auto f =
      PathFollower::make({{{0, 0, 0}, 0}, {{10, 0, 0}, 0}, {{14, 0, 3}, 0}}, 2.0, {5.0, 1.0, 0.0});
  ASSERT_TRUE(f);
  EXPECT_NEAR(f->duration(), 8.0, 1e-12);
  f->advance(7.999);
  EXPECT_FALSE(f->arrived());
  f->advance(0.002);
  EXPECT_TRUE(f->arrived());
}

TEST(Follower, ClimbRateSlowsASteepSegment) {
  // 3 m up over 4 m ahead: 5 m at 5 m/s would climb at 3 m/s; the limit is 1 m/s.
  auto f = PathFollower::make({{{0, 0, 0}, 0}, {{4, 0, 3}, 0}}, 5.0, {5.0, 1.0, 0.0});
  ASSERT_TRUE(f);
  f->advance(1.5);
  EXPECT_NEAR(f->pose().position.z(), 1.5, 1e-12);
  f->advance(1.5);
  EXPECT_TRUE(f->arrived());
}

TEST(Follower, DescentIsLimitedByTheDiveRateNotTheClimbRate) {
  // 3 m down over 4 m ahead at 5 m/s: the dive rate (0.5 m/s) holds it, the climb rate (2 m/s)
  // does not.
  auto f = PathFollower::make({{{0, 0, 3}, 0}, {{4, 0, 0}, 0}}, 5.0,
                              {.max_speed = 5.0, .max_climb_rate = 2.0, .max_dive_rate = 0.5});
  ASSERT_TRUE(f);
  f->advance(3.0);
  EXPECT_NEAR(f->pose().position.z(), 1.5, 1e-12);
  f->advance(2.9);
  EXPECT_FALSE(f->arrived());
  f->advance(0.1);
  EXPECT_TRUE(f->arrived());
  // And up again at the climb rate: 3 m at 2 m/s.
  auto up = PathFollower::make({{{0, 0, 0}, 0}, {{4, 0, 3}, 0}}, 5.0,
                               {.max_speed = 5.0, .max_climb_rate = 2.0, .max_dive_rate = 0.5});
  ASSERT_TRUE(up);
  up->advance(1.5);
  EXPECT_TRUE(up->arrived());
  EXPECT_FALSE(PathFollower::make(kLine, 1.0, {.max_speed = 1.0, .max_dive_rate = -1.0}));
}

TEST(Follower, YawRateLimitsATurnInPlace) {
  const Path turn{{{0, 0, 0}, 0}, {{0, 0, 0}, std::numbers::pi / 2}};
  auto f = PathFollower::make(turn, 1.0, {1.0, 0.0, std::numbers::pi / 4});
  ASSERT_TRUE(f);
  f->advance(1.0);
  EXPECT_NEAR(f->pose().yaw, std::numbers::pi / 4, 1e-12);
  EXPECT_FALSE(f->arrived());
  f->advance(1.0);
  EXPECT_TRUE(f->arrived());
}

TEST(Follower, CrossesSeveralSegmentsInOneStep) {
  const Path zig{{{0, 0, 0}, 0}, {{1, 0, 0}, 0}, {{1, 1, 0}, 0}, {{2, 1, 0}, 0}};
  auto f = PathFollower::make(zig, 1.0, {1.0, 0.0, 0.0});
  ASSERT_TRUE(f);
  f->advance(2.5);
  EXPECT_TRUE(f->pose().position.isApprox(Eigen::Vector3d(1.5, 1, 0)));
  EXPECT_NEAR(f->travelled(), 2.5, 1e-12);
}

TEST(Follower, RejectsBadInput) {
  EXPECT_FALSE(PathFollower::make({}, 1.0, {}));
  EXPECT_FALSE(PathFollower::make(kLine, 0.0, {}));
  EXPECT_FALSE(PathFollower::make(kLine, std::nan(""), {}));
  EXPECT_FALSE(PathFollower::make(kLine, 1.0, {0.0, 0.0, 0.0}));
  EXPECT_FALSE(PathFollower::make(kLine, 1.0, {1.0, -1.0, 0.0}));
  EXPECT_FALSE(PathFollower::make({{{0, 0, std::nan("")}, 0}}, 1.0, {}));
  const auto bad = PathFollower::make(kLine, -2.0, {});
  ASSERT_FALSE(bad);
  EXPECT_NE(bad.error().find("speed"), std::string::npos);
}

TEST(Follower, SinglePoseHasArrived) {
  auto f = PathFollower::make({{{1, 2, 3}, 0}}, 1.0, {});
  ASSERT_TRUE(f);
  EXPECT_TRUE(f->arrived());
  EXPECT_DOUBLE_EQ(f->progress(), 1.0);
}

}  // namespace
}  // namespace manobra::planning
