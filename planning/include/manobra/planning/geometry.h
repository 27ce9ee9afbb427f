// Poses, bounds and paths in manobra's own types (Eigen), as the planners see them.
#pragma once

#include <Eigen/Core>
#include <vector>

namespace manobra::planning {

/// A vehicle pose: position in metres (map frame) and heading (yaw, radians, counter-clockwise
/// from +x). Roll and pitch are not planned.
struct Pose {
  Eigen::Vector3d position = Eigen::Vector3d::Zero();
  double yaw = 0.0;
};

/// An axis-aligned box in metres; valid when lo < hi on every axis.
struct Bounds {
  Eigen::Vector3d lo = Eigen::Vector3d::Zero();
  Eigen::Vector3d hi = Eigen::Vector3d::Zero();
  bool valid() const { return (lo.array() < hi.array()).all(); }
  bool contains(const Eigen::Vector3d& p) const {
    return (p.array() >= lo.array()).all() && (p.array() <= hi.array()).all();
  }
};

/// A path as a polyline of poses; consecutive poses are joined by straight segments.
using Path = std::vector<Pose>;

/// Euclidean length of the polyline (positions only).
double path_length(const Path& path);

/// The shortest signed angle from `from` to `to`, in (-pi, pi].
double angle_diff(double from, double to);

/// The point at fraction `t` in [0, 1] of the segment a→b (position linear, yaw along the shortest
/// turn).
Pose interpolate(const Pose& a, const Pose& b, double t);

}  // namespace manobra::planning
