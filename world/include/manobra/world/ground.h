// A ground vehicle on the map: how high its centre rides over the floor, and whether the floor
// holds it up at a pose (no wheel over a hole, none off an edge).
//
// Thread-safety: free functions over a const CollisionChecker; safe from any thread at once.
#pragma once

#include <Eigen/Core>
#include <optional>
#include <vector>

#include "manobra/world/collision.h"
#include "manobra/world/vehicle.h"

namespace manobra::world {

/// The height of the vehicle's collision shape (its margin included) below its centre when it
/// stands upright at any yaw: the centre of a vehicle that touches the floor rides this high.
double half_height(const Shape& shape);

/// Points of the shape's footprint in the body frame's x-y plane (its centre first, then its
/// rim: eight points on a circle, or a box's corners and edge midpoints), at most 9.
std::vector<Eigen::Vector2d> footprint(const Shape& shape);

struct GroundContact {
  /// Every footprint point has floor (a cell of the map's grid that the checker calls occupied,
  /// the unknown-space policy applied) within support_reach() below the collision shape's
  /// lowest point. Outside the grid there is no floor.
  bool supported = false;
  /// The first footprint point (world frame, at the shape's lowest height) with no floor.
  Point unsupported = Point::Zero();
  /// Under the centre: the top of the nearest floor below the shape, if any within the map.
  std::optional<double> floor_top;
};

/// How far below the collision shape's lowest point the floor may lie and still hold the
/// vehicle: its safety margin plus one voxel.
double support_reach(const CollisionChecker& checker);

/// The floor under the vehicle at `pose` (only its yaw is used for the footprint). The columns
/// are sampled every half voxel over `support_reach()`, a step count known before the walk.
GroundContact ground_contact(const CollisionChecker& checker, const Pose& pose);

/// The centre height at which the vehicle stands on `floor_top`: half_height() of its
/// collision shape plus a quarter voxel.
double ride_height(const CollisionChecker& checker, double floor_top);

}  // namespace manobra::world
