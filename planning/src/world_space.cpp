#include "manobra/planning/world_space.h"

#include <algorithm>
#include <cmath>

#include "manobra/world/ground.h"

namespace manobra::planning {

// The one conversion between planning's poses and the world's (keep it the only one: the same
// arithmetic everywhere keeps traces reproducible).
world::Pose to_world(const YawPose& pose) {
  return world::Pose::from_yaw(pose.position, pose.yaw);
}

WorldSpace::WorldSpace(world::CollisionChecker checker, double resolution, Checking checking)
    : checker_(std::move(checker)),
      resolution_(resolution > 0.0 ? resolution : checker_.resolution() / 4.0),
      checking_(checking),
      bounding_radius_(checker_.shape().bounding_radius()),
      on_ground_(checker_.vehicle().kind == world::VehicleKind::Ground) {}

bool WorldSpace::pose_free(const YawPose& pose) const {
  const world::Pose p = to_world(pose);
  const auto v = checking_ == Checking::FclOnly ? checker_.check_exact(p) : checker_.check(p);
  return v == world::Validity::Free && supported(pose);
}

bool WorldSpace::supported(const YawPose& pose) const {
  return !on_ground_ || world::ground_contact(checker_, to_world(pose)).supported;
}

double WorldSpace::clearance(const YawPose& pose) const {
  // The field's distance at the position: the orientation (a quaternion from the yaw) is not
  // needed for the bounding sphere.
  return checker_.distance_bound(pose.position) - bounding_radius_;
}

double WorldSpace::measured_clearance(const YawPose& pose) const {
  return checker_.clearance(to_world(pose));
}

bool WorldSpace::segment_free(const YawPose& a, const YawPose& b) const {
  const world::Pose wa = to_world(a), wb = to_world(b);
  const auto r = checking_ == Checking::FclOnly ? checker_.check_segment_exact(wa, wb)
                                                : checker_.check_segment(wa, wb);
  if (r.validity != world::Validity::Free) return false;
  if (!on_ground_) return true;
  // The floor under it all along: every quarter voxel (a step count known before the walk).
  const auto n = step_count((b.position - a.position).norm(), checker_.resolution() / 4.0);
  if (!n) return false;
  const std::uint64_t steps = std::max<std::uint64_t>(*n, 1);
  for (std::uint64_t k = 0; k <= steps; ++k)
    if (!supported(interpolate(a, b, static_cast<double>(k) / static_cast<double>(steps))))
      return false;
  return true;
}

world::Aabb WorldSpace::bounds() const {
  return checker_.bounds();
}

bool path_free_exact(const world::CollisionChecker& checker, const Path& path, double step) {
  if (path.empty()) return true;
  for (std::size_t i = 0; i < path.size(); ++i) {
    if (checker.check_exact(to_world(path[i])) != world::Validity::Free) return false;
    if (i == 0) continue;
    const auto n = step_count((path[i].position - path[i - 1].position).norm(), step);
    if (!n) return false;
    for (std::uint64_t k = 1; k < *n; ++k) {
      const YawPose p = interpolate(path[i - 1], path[i], static_cast<double>(k) / *n);
      if (checker.check_exact(to_world(p)) != world::Validity::Free) return false;
    }
  }
  return true;
}

}  // namespace manobra::planning
