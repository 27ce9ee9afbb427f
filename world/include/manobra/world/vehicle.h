// The vehicle as collision checking and planning see it: a shape, limits and a safety margin.
#pragma once

#include <Eigen/Core>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <tl/expected.hpp>

#include "manobra/support/located.h"
#include "manobra/world/types.h"

namespace manobra::world {

enum class VehicleKind { Multirotor, Auv, FixedWing, Ground };
enum class ShapeType { Sphere, Box, Cylinder, Capsule };

/// A collision shape in the body frame, centred on the vehicle's position. Cylinders and
/// capsules lie along the body x axis (forward) unless `vertical` is set (body z).
struct Shape {
  ShapeType type = ShapeType::Sphere;
  double radius = 0.5;                                    ///< sphere, cylinder, capsule
  double length = 0.0;                                    ///< cylinder, capsule (segment part)
  Eigen::Vector3d size = Eigen::Vector3d::Constant(1.0);  ///< box: full extents x, y, z
  bool vertical = false;

  static Shape sphere(double r) {
    return Shape{ShapeType::Sphere, r, 0.0, Eigen::Vector3d::Zero(), false};
  }
  static Shape box(const Eigen::Vector3d& size) {
    return Shape{ShapeType::Box, 0.0, 0.0, size, false};
  }
  static Shape cylinder(double r, double length, bool vertical = false) {
    return Shape{ShapeType::Cylinder, r, length, Eigen::Vector3d::Zero(), vertical};
  }
  static Shape capsule(double r, double length, bool vertical = false) {
    return Shape{ShapeType::Capsule, r, length, Eigen::Vector3d::Zero(), vertical};
  }

  /// Radius of the smallest ball about the centre that holds the shape at any orientation.
  double bounding_radius() const;
  /// Radius of the largest ball about the centre that the shape contains.
  double inscribed_radius() const;
  /// The shape grown by `margin` on every side (a superset of the Minkowski sum with a ball).
  Shape inflated(double margin) const;
};

struct Vehicle {
  std::string name;
  VehicleKind kind = VehicleKind::Multirotor;
  Shape shape;
  double max_speed = 2.0;        ///< m/s
  double climb_rate = 1.0;       ///< m/s upwards
  double dive_rate = 1.0;        ///< m/s downwards
  double min_turn_radius = 0.0;  ///< m; 0 turns on the spot
  double safety_margin = 0.1;    ///< m added around the shape for every check
  UnknownSpace unknown = UnknownSpace::Occupied;

  /// The shape collision checks use: `shape` inflated by `safety_margin`.
  Shape collision_shape() const { return shape.inflated(safety_margin); }
  /// Documented defaults per kind (docs/world.md).
  static Vehicle defaults(VehicleKind kind);
};

std::string_view to_string(VehicleKind kind);
std::string_view to_string(ShapeType type);
std::optional<VehicleKind> parse_vehicle_kind(std::string_view text);
/// `text` as a vehicle kind (its defaults) or else as a vehicle file (load_vehicle).
tl::expected<Vehicle, support::LocatedErrors> kind_or_file(std::string_view text);

/// A vehicle file problem at file:line:col (1-based; 0 when the position is unknown).
/// Reads a vehicle file (YAML; format in docs/world.md). Keys not given keep the kind's defaults.
/// Every error of the file, located (support::format_errors prints them).
tl::expected<Vehicle, support::LocatedErrors> load_vehicle(const std::filesystem::path& file);
tl::expected<Vehicle, support::LocatedErrors> parse_vehicle(std::string_view text,
                                                            const std::string& name);

}  // namespace manobra::world
