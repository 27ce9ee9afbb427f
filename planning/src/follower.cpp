#include "manobra/planning/follower.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace manobra::planning {

tl::expected<PathFollower, std::string> PathFollower::make(Path path, double speed,
                                                           MotionLimits limits) {
  if (path.empty()) return tl::unexpected(std::string("the path is empty"));
  if (!std::isfinite(speed) || speed <= 0.0) {
    return tl::unexpected("speed must be a positive number of m/s, got " + std::to_string(speed));
  }
  if (!std::isfinite(limits.max_speed) || limits.max_speed <= 0.0) {
    return tl::unexpected(std::string("the vehicle's maximum speed must be positive"));
  }
  if (!std::isfinite(limits.max_climb_rate) || limits.max_climb_rate < 0.0 ||
      !std::isfinite(limits.max_dive_rate) || limits.max_dive_rate < 0.0 ||
      !std::isfinite(limits.max_yaw_rate) || limits.max_yaw_rate < 0.0) {
    return tl::unexpected(
        std::string("climb, dive and yaw rates must be zero (unlimited) or positive"));
  }
  for (const YawPose& p : path) {
    if (!p.position.allFinite() || !std::isfinite(p.yaw)) {
      return tl::unexpected(std::string("the path has a non-finite pose"));
    }
  }
  return PathFollower(std::move(path), speed, limits);
}

PathFollower::PathFollower(Path path, double speed, MotionLimits limits)
    : path_(std::move(path)), speed_(std::min(speed, limits.max_speed)), limits_(limits) {
  length_ = path_length(path_);
  pose_ = path_.front();
}

double PathFollower::segment_time(std::size_t i) const {
  const YawPose& a = path_[i];
  const YawPose& b = path_[i + 1];
  const Eigen::Vector3d d = b.position - a.position;
  double t = d.norm() / speed_;
  // Up at the climb rate, down at the dive rate.
  const double vertical = d.z() >= 0.0 ? limits_.max_climb_rate : limits_.max_dive_rate;
  if (vertical > 0.0) t = std::max(t, std::abs(d.z()) / vertical);
  if (limits_.max_yaw_rate > 0.0) {
    t = std::max(t, std::abs(angle_diff(a.yaw, b.yaw)) / limits_.max_yaw_rate);
  }
  return t;
}

void PathFollower::advance(double seconds) {
  double left = std::max(0.0, seconds);
  while (!arrived() && left > 0.0) {
    const double total = segment_time(segment_);
    const double remaining = total * (1.0 - along_);
    const double seg_len = (path_[segment_ + 1].position - path_[segment_].position).norm();
    if (total <= 0.0 || remaining <= left) {
      left -= std::max(0.0, remaining);
      travelled_ += seg_len * (1.0 - along_);
      ++segment_;
      along_ = 0.0;
      pose_ = path_[segment_];
      continue;
    }
    const double df = left / total;
    along_ += df;
    travelled_ += seg_len * df;
    left = 0.0;
    pose_ = interpolate(path_[segment_], path_[segment_ + 1], along_);
  }
  if (arrived()) travelled_ = length_;
}

double PathFollower::duration() const {
  double t = 0.0;
  for (std::size_t i = 0; i + 1 < path_.size(); ++i) t += segment_time(i);
  return t;
}

double PathFollower::progress() const {
  if (length_ <= 0.0) return arrived() ? 1.0 : 0.0;
  return std::clamp(travelled_ / length_, 0.0, 1.0);
}

Path PathFollower::remaining() const {
  Path out;
  out.push_back(pose_);
  for (std::size_t i = segment_ + 1; i < path_.size(); ++i) out.push_back(path_[i]);
  return out;
}

}  // namespace manobra::planning
