// Poses and paths as the planners see them; positions and boxes in the world's types.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <optional>
#include <vector>

#include "manobra/world/types.h"

namespace manobra::planning {

/// What the planners sample and interpolate: a position in metres (map frame) and a heading
/// (yaw, radians, counter-clockwise from +x); roll and pitch are not planned. Boxes are
/// world::Aabb. It becomes a world::Pose in one place only: to_world() (world_space.h).
struct YawPose {
  Eigen::Vector3d position = Eigen::Vector3d::Zero();
  double yaw = 0.0;
};

/// Does `box` bound a region to plan in: finite, and min < max on every axis?
bool plannable(const world::Aabb& box);

/// A path as a polyline of poses; consecutive poses are joined by straight segments.
using Path = std::vector<YawPose>;

/// Euclidean length of the polyline (positions only).
double path_length(const Path& path);

/// The shortest signed angle from `from` to `to`, in (-pi, pi].
double angle_diff(double from, double to);

/// How many equal steps of at most `step` cover `length` (ceil(length / step); 0 for 0),
/// computed before a walk:
/// nullopt, and the walk is not made, when `length` is negative or not finite, `step` is not
/// positive, or the count passes world::kMaxSegmentSteps (the bound of the world's own
/// segment checks).
std::optional<std::uint64_t> step_count(double length, double step);

/// The point at fraction `t` in [0, 1] of the segment a→b (position linear, yaw along the shortest
/// turn).
YawPose interpolate(const YawPose& a, const YawPose& b, double t);

}  // namespace manobra::planning
