// An analytic space for planning tests: spherical obstacles, a spherical vehicle. Exact answers,
// so a test can re-check any path independently of the planner's own checks.
#pragma once

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "manobra/planning/space_query.h"

namespace manobra::planning::testing {

struct Sphere {
  Eigen::Vector3d centre;
  double radius;
};

class SpheresSpace final : public SpaceQuery {
 public:
  SpheresSpace(std::vector<Sphere> obstacles, double vehicle_radius, double resolution = 0.001)
      : obstacles_(std::move(obstacles)), vehicle_(vehicle_radius), resolution_(resolution) {}

  bool pose_free(const YawPose& p) const override { return distance(p.position) > 0.0; }
  double clearance(const YawPose& p) const override { return distance(p.position); }
  double resolution() const override { return resolution_; }

  /// Signed distance from the vehicle's surface to the nearest obstacle surface.
  double distance(const Eigen::Vector3d& x) const {
    double best = std::numeric_limits<double>::infinity();
    for (const Sphere& s : obstacles_) best = std::min(best, (x - s.centre).norm() - s.radius);
    return best - vehicle_;
  }

 private:
  std::vector<Sphere> obstacles_;
  double vehicle_;
  double resolution_;
};

/// Re-checks a path by brute force at 1 cm, independently of every jump the planner made.
inline bool path_free_fine(const SpheresSpace& space, const Path& path) {
  for (std::size_t i = 1; i < path.size(); ++i) {
    const double len = (path[i].position - path[i - 1].position).norm();
    const int n = std::max(1, static_cast<int>(std::ceil(len / 0.01)));
    for (int k = 0; k <= n; ++k) {
      if (!space.pose_free(interpolate(path[i - 1], path[i], static_cast<double>(k) / n))) {
        return false;
      }
    }
  }
  return !path.empty();
}

/// A wall of spheres across x = 0 with one gap near y = 3: the straight line from (-4,0,0) to
/// (4,0,0) is blocked.
inline std::vector<Sphere> wall_with_gap() {
  std::vector<Sphere> out;
  for (double y = -5.0; y <= 5.01; y += 0.5) {
    for (double z = -2.0; z <= 2.01; z += 0.5) {
      if (std::abs(y - 3.0) < 0.9) continue;
      out.push_back({{0.0, y, z}, 0.4});
    }
  }
  return out;
}

inline world::Aabb box(double half_x, double half_y, double half_z) {
  return world::Aabb{{-half_x, -half_y, -half_z}, {half_x, half_y, half_z}};
}

}  // namespace manobra::planning::testing
