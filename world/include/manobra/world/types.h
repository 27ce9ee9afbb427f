// manobra's spatial vocabulary: points, poses and boxes in a map's frame (metres, radians).
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cmath>

namespace manobra::world {

using Point = Eigen::Vector3d;

/// A rigid pose: position and full orientation. Vehicles that only yaw use from_yaw().
struct Pose {
  Point position = Point::Zero();
  Eigen::Quaterniond orientation = Eigen::Quaterniond::Identity();

  static Pose from_yaw(const Point& p, double yaw) {
    return Pose{p, Eigen::Quaterniond(Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()))};
  }
  static Pose at(double x, double y, double z, double yaw = 0.0) {
    return from_yaw(Point(x, y, z), yaw);
  }
  /// Heading about +z of the body x axis.
  double yaw() const {
    const Eigen::Vector3d x = orientation * Eigen::Vector3d::UnitX();
    return std::atan2(x.y(), x.x());
  }
};

/// Axis-aligned box; empty when any min component exceeds the max one.
struct Aabb {
  Point min = Point::Constant(1.0);
  Point max = Point::Constant(-1.0);

  static Aabb from_center_size(const Point& c, const Eigen::Vector3d& size) {
    return Aabb{c - size / 2.0, c + size / 2.0};
  }
  bool empty() const { return (min.array() > max.array()).any(); }
  Eigen::Vector3d size() const {
    return empty() ? Eigen::Vector3d::Zero() : Eigen::Vector3d(max - min);
  }
  Point center() const { return (min + max) / 2.0; }
  bool contains(const Point& p) const {
    return (p.array() >= min.array()).all() && (p.array() <= max.array()).all();
  }
  bool contains(const Aabb& b) const { return !b.empty() && contains(b.min) && contains(b.max); }
  bool intersects(const Aabb& b) const {
    return !empty() && !b.empty() && (min.array() <= b.max.array()).all() &&
           (b.min.array() <= max.array()).all();
  }
};

/// What a map knows about one place.
enum class Occupancy { Free, Occupied, Unknown };

/// How space the map knows nothing about is treated by collision checks.
/// Real sensor maps should use `occupied` (the default): unknown may hide a wall.
enum class UnknownSpace { Occupied, Free };

}  // namespace manobra::world
