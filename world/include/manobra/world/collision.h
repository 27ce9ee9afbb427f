// Collision checking of a vehicle against a map and dynamic obstacles.
//
// Ground truth is FCL's exact shape-vs-octree test. The fast path is a compact, truncated
// Euclidean distance field over the map's voxels: clearly free and clearly occupied poses are
// answered from it; in the thin band between, an exact test of the shape's bounding and
// inscribed spheres against the surface voxels decides, and only what that leaves open goes to
// FCL (docs/world.md lists what decides what). A pose the fast path calls free is never one FCL
// calls in collision (tests/world/exactness_test.cpp).
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "manobra/world/map.h"
#include "manobra/world/types.h"
#include "manobra/world/vehicle.h"

namespace manobra::world {

enum class Validity { Free, Collision };

/// Counts of what a check did; owned by the caller (one per thread), never shared.
struct CheckCounters {
  std::uint64_t checks = 0;          ///< poses checked
  std::uint64_t fast_free = 0;       ///< answered free by the distance field
  std::uint64_t fast_collision = 0;  ///< answered in collision by the distance field
  std::uint64_t exact = 0;           ///< sent to FCL
  std::uint64_t voxel = 0;           ///< answered by the own shape-vs-surface-voxel test
};

struct SegmentResult {
  Validity validity = Validity::Free;
  double last_free = 1.0;  ///< fraction of the segment known free before the first collision
  std::uint64_t poses = 0;
};

/// The most band steps a segment check walks (10^8: 10 km at a band step of 0.1 mm); a longer
/// motion is refused before the walk, never called free.
constexpr std::uint64_t kMaxSegmentSteps = 100'000'000;

/// A dynamic obstacle: an axis-aligned box (centre, full size) or a sphere (centre, radius).
struct Obstacle {
  enum class Kind { Box, Sphere };
  Kind kind = Kind::Box;
  Point center = Point::Zero();
  Eigen::Vector3d size = Eigen::Vector3d::Ones();
  double radius = 0.5;

  static Obstacle box(const Point& c, const Eigen::Vector3d& s) { return {Kind::Box, c, s, 0.0}; }
  static Obstacle sphere(const Point& c, double r) {
    return {Kind::Sphere, c, Eigen::Vector3d::Zero(), r};
  }
};
using ObstacleId = std::uint64_t;

/// Memory and build figures of the distance field behind a checker.
struct FieldStats {
  Eigen::Vector3i cells = Eigen::Vector3i::Zero();
  std::uint64_t blocks = 0;         ///< 8x8x8 blocks in the grid
  std::uint64_t unique_blocks = 0;  ///< blocks with their own storage (uniform ones are shared)
  std::uint64_t field_bytes = 0;    ///< bytes of the field (distances, block tables, surface masks)
  std::uint64_t tree_bytes = 0;     ///< bytes of the FCL-side octree (OctoMap's estimate)
  double max_distance = 0.0;        ///< distances beyond this read as this
  double build_seconds = 0.0;
  /// Work of the obstacle updates that led to this snapshot, in all: field cells recomputed and
  /// cell-against-obstacle tests made. Each update costs about its own obstacle's footprint.
  std::uint64_t updated_cells = 0;
  std::uint64_t obstacle_tests = 0;
};

/// An immutable view of the world for one vehicle. Cheap to copy (one shared pointer).
/// Thread-safety: every member is const and may be called from any number of threads at once.
class CollisionChecker {
 public:
  struct Snapshot;
  CollisionChecker(std::shared_ptr<const Snapshot> snapshot, const Vehicle& vehicle);

  /// Is the vehicle free at `pose`? Distance field first, then the surface-voxel test, then FCL.
  Validity check(const Pose& pose, CheckCounters* counters = nullptr) const;
  /// FCL only (the ground truth the fast path is measured against).
  Validity check_exact(const Pose& pose, CheckCounters* counters = nullptr) const;
  /// Is the straight motion from `a` to `b` free (position linear, orientation slerp)? Advances
  /// by the field's clearance where it can; in the band it decides poses at least band_step()
  /// apart with the surface-voxel test (advancing by its clearance) or FCL. A motion that is not
  /// finite, or would take more than kMaxSegmentSteps band steps, is not walked: Collision.
  SegmentResult check_segment(const Pose& a, const Pose& b,
                              CheckCounters* counters = nullptr) const;
  /// The same with FCL at every band_step() along the whole motion (for comparison); the same
  /// bound.
  SegmentResult check_segment_exact(const Pose& a, const Pose& b,
                                    CheckCounters* counters = nullptr) const;

  /// Lower bound of the distance from `p` to the nearest obstacle (unknown space counts as an
  /// obstacle when the policy says so), at most field_stats().max_distance; 0 inside an obstacle.
  /// Within one voxel of the true distance (capped at that range): where the field's eight
  /// nearest values leave more open, the surface voxels and the obstacles decide exactly.
  double distance(const Point& p) const;
  /// The field's one-look-up lower bound of the same distance (within two voxels inside the
  /// grid; a voxel's diagonal more next to a dynamic obstacle): the planners' hot path.
  double distance_bound(const Point& p) const;
  /// The distance from the collision shape at `pose` to the nearest obstacle, as FCL measures
  /// it: a lower bound within one voxel of FCL's (or of the field's range less the bounding
  /// radius, where the field knows no more), never negative where FCL calls the pose free; in
  /// collision, the bounding sphere's overlap (at most 0).
  double clearance(const Pose& pose) const;
  /// distance_bound(pose.position) minus the shape's bounding radius (may be negative): a
  /// cheap lower bound of clearance() whatever the orientation.
  double clearance_bound(const Pose& pose) const;
  /// First voxel along the ray that is occupied for this checker (map, policy and obstacles).
  RayHit cast_ray(const Point& origin, const Eigen::Vector3d& direction, double max_range) const;
  /// Occupancy with the policy and the dynamic obstacles applied (never `unknown`).
  Occupancy occupancy(const Point& p) const;

  /// A checker for another vehicle over the same snapshot (the snapshot's unknown-space policy
  /// stays; a vehicle much larger than the field's range gets few fast answers).
  CollisionChecker for_vehicle(const Vehicle& vehicle) const {
    return CollisionChecker(snap_, vehicle);
  }

  const Vehicle& vehicle() const { return vehicle_; }
  const Shape& shape() const { return shape_; }
  UnknownSpace unknown_space() const;
  Aabb bounds() const;  ///< the grid the field covers (the map's bounds, voxel aligned)
  double resolution() const;
  double band_step() const { return band_step_; }
  FieldStats field_stats() const;
  std::size_t obstacle_count() const;

 private:
  bool fast_lookup(const Point& p, int& value) const;
  bool fast_lookup(const Point& p, int& value, double& offset) const;
  Validity exact_at(const Pose& pose) const;
  double exact_clearance(const Pose& pose) const;

  std::shared_ptr<const Snapshot> snap_;
  Vehicle vehicle_;
  Shape shape_;
  double radius_ = 0.0;   ///< bounding radius of shape_
  double free_at_ = 0.0;  ///< field values above this (+ 8 x offset) are clearly free
  double hit_at_ = 0.0;   ///< field values up to this (- 8 x offset) are clearly in collision
  double band_step_ = 0.0;
  std::shared_ptr<const void> fcl_shape_;  ///< fcl::CollisionGeometry, kept opaque
};

}  // namespace manobra::world
