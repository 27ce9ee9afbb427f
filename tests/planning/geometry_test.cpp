#include <gtest/gtest.h>

#include <numbers>

#include "spheres.h"

namespace manobra::planning {
namespace {

using testing::SpheresSpace;

TEST(Geometry, AngleDiffTakesTheShortestTurn) {
  EXPECT_NEAR(angle_diff(0.1, -0.1), -0.2, 1e-12);
  EXPECT_NEAR(angle_diff(3.0, -3.0), 2.0 * std::numbers::pi - 6.0, 1e-12);
  EXPECT_NEAR(angle_diff(0.0, std::numbers::pi), std::numbers::pi, 1e-12);
}

TEST(Geometry, InterpolateIsLinearInPositionAndTurnsTheShortWay) {
  const YawPose a{{0, 0, 0}, 3.0};
  const YawPose b{{2, 4, -2}, -3.0};
  const YawPose m = interpolate(a, b, 0.5);
  EXPECT_TRUE(m.position.isApprox(Eigen::Vector3d(1, 2, -1)));
  EXPECT_NEAR(std::abs(m.yaw), std::numbers::pi, 1e-9);
}

TEST(Geometry, PathLengthSumsSegments) {
  EXPECT_DOUBLE_EQ(path_length({}), 0.0);
  EXPECT_DOUBLE_EQ(path_length({{{0, 0, 0}, 0}, {{3, 4, 0}, 0}, {{3, 4, 2}, 0}}), 7.0);
}

TEST(Geometry, DefaultSegmentCheckFindsAThinObstacle) {
  // An obstacle thinner than most clearance jumps, sitting on the segment.
  const SpheresSpace space({{{5.0, 0.0, 0.0}, 0.06}}, 0.0, 0.05);
  EXPECT_FALSE(space.segment_free({{0, 0, 0}, 0}, {{10, 0, 0}, 0}));
  EXPECT_TRUE(space.segment_free({{0, 1, 0}, 0}, {{10, 1, 0}, 0}));
  // Blocked at the very end.
  EXPECT_FALSE(space.segment_free({{0, 0, 0}, 0}, {{5, 0, 0}, 0}));
}

TEST(Geometry, MinClearanceAlongAPath) {
  const SpheresSpace space({{{5.0, 2.0, 0.0}, 1.0}}, 0.25, 0.05);
  const Path path{{{0, 0, 0}, 0}, {{10, 0, 0}, 0}};
  EXPECT_NEAR(min_clearance(space, path), 2.0 - 1.0 - 0.25, 1e-9);
  EXPECT_TRUE(path_free(space, path));
  EXPECT_FALSE(path_free(space, {{{0, 2, 0}, 0}, {{10, 2, 0}, 0}}));
}

}  // namespace
}  // namespace manobra::planning
