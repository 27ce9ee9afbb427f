// What the planners ask about space. The world binding implements it over the map and the vehicle;
// tests implement it analytically.
//
// Thread-safety contract: every method is const and may be called from any thread, concurrently
// with other calls (planning runs on worker threads while transitions query the same space).
#pragma once

#include "manobra/planning/geometry.h"

namespace manobra::planning {

/// How the planners' motion checker decides a motion over a space.
enum class MotionChecking {
  /// Certified free by clearance balls (see docs/planning.md): continuous, and it jumps by the
  /// clearance where there is room.
  Clearance,
  /// pose_free() at every resolution() along the motion, in OMPL's DiscreteMotionValidator
  /// order (the end first, then by bisection): what a checker with exact poses and no distances
  /// (FCL alone) does.
  Sampled,
};

class SpaceQuery {
 public:
  virtual ~SpaceQuery() = default;

  virtual MotionChecking motion_checking() const { return MotionChecking::Clearance; }

  /// Whether the vehicle at this pose touches no obstacle.
  virtual bool pose_free(const YawPose& pose) const = 0;

  /// A lower bound on the distance from the vehicle's bounding sphere at this pose to the nearest
  /// obstacle, in metres; zero or negative when that sphere touches one. May be capped at a
  /// maximum the implementation documents. Because it bounds the bounding sphere, every pose whose
  /// position lies within this distance is free, whatever its yaw.
  virtual double clearance(const YawPose& pose) const = 0;

  /// The clearance as reported (traces, batch, bench, transitions): the distance from the
  /// vehicle's own shape at this pose to the nearest obstacle, a lower bound within the
  /// implementation's precision (a voxel for the world), never negative for a free pose and never
  /// below clearance(). The default is clearance().
  virtual double measured_clearance(const YawPose& pose) const { return clearance(pose); }

  /// The shortest piece (m) a motion check subdivides a motion into. Motions are certified free
  /// by clearance balls (see docs/planning.md); a motion passing closer than about this to an
  /// obstacle is refused rather than risked.
  virtual double resolution() const = 0;

  /// Whether the straight motion a→b (position linear, yaw along the shortest turn) keeps the
  /// bounding sphere clear. The default certifies it by clearance balls; implementations may
  /// answer faster but never less safely.
  virtual bool segment_free(const YawPose& a, const YawPose& b) const;

  /// A ground vehicle: it plans at its start's height (x, y and yaw; see plan()) and every pose
  /// it takes must stand on the floor (supported(), part of pose_free() and of every motion).
  virtual bool on_ground() const { return false; }
  /// Whether the floor holds the vehicle up at this pose; always, but for a ground vehicle.
  virtual bool supported(const YawPose& /*pose*/) const { return true; }
};

/// Minimum measured clearance along a polyline, sampled every `step` metres and at every vertex:
/// clearance() bounds every sample, and measured_clearance() is asked, nearest bound first, until
/// no bound left lies below the least measured.
double min_clearance(const SpaceQuery& query, const Path& path, double step = 0.05);

/// Whether every segment of the polyline is free.
bool path_free(const SpaceQuery& query, const Path& path);

}  // namespace manobra::planning
