// The world as the planners see it: a SpaceQuery over one snapshot of a world::CollisionChecker
// (the map, the vehicle's collision shape and the dynamic obstacles at the time it was taken).
//
// Thread-safety: as world::CollisionChecker, every member may be called from any thread at once.
#pragma once

#include "manobra/planning/space_query.h"
#include "manobra/world/collision.h"

namespace manobra::planning {

/// How poses and motions are decided. FclOnly is the reference the fast path is measured and
/// verified against: every pose by FCL's exact check, every motion by FCL at every resolution()
/// along it (the planners' motion checker and segment_free alike). Clearance comes from the
/// distance field in both: its one-look-up bound for objectives and motion certificates, the
/// measured one (world::CollisionChecker::clearance) for reports.
enum class Checking { Field, FclOnly };

class WorldSpace final : public SpaceQuery {
 public:
  /// `resolution` 0 chooses a quarter of the map's voxel size.
  explicit WorldSpace(world::CollisionChecker checker, double resolution = 0.0,
                      Checking checking = Checking::Field);

  /// Distance field first, then the exact voxel test and FCL for what is left
  /// (world::CollisionChecker::check); FclOnly: FCL alone (check_exact). A ground vehicle must
  /// also stand on the floor there (supported()).
  bool pose_free(const YawPose& pose) const override;
  /// The field's distance bound minus the collision shape's bounding radius.
  double clearance(const YawPose& pose) const override;
  /// world::CollisionChecker::clearance: FCL's distance from the shape, within a voxel.
  double measured_clearance(const YawPose& pose) const override;
  double resolution() const override { return resolution_; }
  /// The world's own segment check (exact in the band); FclOnly: check_segment_exact.
  bool segment_free(const YawPose& a, const YawPose& b) const override;
  /// Field: clearance balls; FclOnly: FCL at every resolution() along the motion.
  MotionChecking motion_checking() const override {
    return checking_ == Checking::FclOnly ? MotionChecking::Sampled : MotionChecking::Clearance;
  }
  Checking checking() const { return checking_; }
  /// The vehicle's kind is ground (world::VehicleKind::Ground).
  bool on_ground() const override { return on_ground_; }
  /// world::ground_contact: floor under every footprint point (ground vehicles only).
  bool supported(const YawPose& pose) const override;

  const world::CollisionChecker& checker() const { return checker_; }
  /// The region planners may use: the field's grid.
  world::Aabb bounds() const;

 private:
  world::CollisionChecker checker_;
  double resolution_;
  Checking checking_;
  double bounding_radius_;
  bool on_ground_;
};

/// planning's pose as the world's (rotation about +z by the yaw); the only such conversion.
world::Pose to_world(const YawPose& pose);

/// Re-checks a path with FCL only (no distance field), every `step` metres and at each vertex:
/// the ground-truth test of a flown or planned path.
bool path_free_exact(const world::CollisionChecker& checker, const Path& path, double step);

}  // namespace manobra::planning
