// A simulated vehicle following a path: it advances along the polyline at the commanded speed,
// slowed where needed so that it never exceeds its climb rate or yaw rate.
//
// Thread-safety: none; one owner (the action that flies the path) uses it from one thread.
#pragma once

#include <cstddef>
#include <string>
#include <tl/expected.hpp>

#include "manobra/planning/geometry.h"

namespace manobra::planning {

struct MotionLimits {
  double max_speed = 1.0;       ///< m/s, > 0
  double max_climb_rate = 0.0;  ///< m/s of vertical speed upwards; 0: unlimited
  double max_yaw_rate = 0.0;    ///< rad/s; 0: unlimited (turns in place take no time)
  double max_dive_rate = 0.0;   ///< m/s of vertical speed downwards; 0: unlimited
};

class PathFollower {
 public:
  /// Errors: an empty path, speed ≤ 0 or a non-finite value, negative limits.
  static tl::expected<PathFollower, std::string> make(Path path, double speed, MotionLimits limits);

  /// Moves for `seconds` of mission time (≥ 0) along the path; stops at its end.
  void advance(double seconds);

  const YawPose& pose() const { return pose_; }
  bool arrived() const { return segment_ + 1 >= path_.size(); }
  double travelled() const { return travelled_; }  ///< m along the path
  double length() const { return length_; }
  /// travelled / length, 1 for a path of length 0.
  double progress() const;
  /// Mission seconds the whole path takes from its start (the limits' slowdowns included).
  double duration() const;
  /// The commanded speed after clamping to the vehicle's maximum.
  double speed() const { return speed_; }
  /// The current pose followed by the vertices still ahead.
  Path remaining() const;
  const Path& path() const { return path_; }

 private:
  PathFollower(Path path, double speed, MotionLimits limits);
  /// Time needed to traverse segment i entirely.
  double segment_time(std::size_t i) const;

  Path path_;
  double speed_;
  MotionLimits limits_;
  double length_ = 0.0;
  std::size_t segment_ = 0;  ///< index of the segment start vertex
  double along_ = 0.0;       ///< fraction of the current segment done, [0, 1)
  double travelled_ = 0.0;
  YawPose pose_;
};

}  // namespace manobra::planning
