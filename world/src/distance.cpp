// CollisionChecker's distances: the field's bound, the exact refinement where the field leaves
// more than a voxel open, and the shape's clearance as FCL measures it.
#include <fcl/narrowphase/distance.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "detail/checker_parts.h"
#include "detail/snapshot.h"
#include "manobra/world/collision.h"

namespace manobra::world {

using detail::kUnitsPerCell;

double CollisionChecker::distance_bound(const Point& p) const {
  const detail::Base& base = *snap_->base;
  int v = 0;
  double e = 0.0;
  if (!fast_lookup(p, v, e)) {
    if (base.policy == UnknownSpace::Occupied || !p.allFinite()) return 0.0;
    // Beside the grid under `unknown: free`: the distance to the grid's box bounds the distance
    // to anything in it from below.
    const detail::Grid& g = base.grid;
    const Eigen::Vector3d hi = g.origin + g.n.cast<double>() * g.res;
    const double gap = (g.origin - p).cwiseMax(p - hi).cwiseMax(0.0).norm();
    return std::min(gap, base.stats.max_distance);
  }
  // A saturated value is "at least this far" from the cell's centre: as much less at `p`.
  return std::max(0.0, (static_cast<double>(v) / kUnitsPerCell - e) * resolution());
}

double CollisionChecker::distance(const Point& p) const {
  const detail::Base& base = *snap_->base;
  const detail::Grid& g = base.grid;
  if (!p.allFinite()) return 0.0;
  const double range = static_cast<double>(base.clamp_units) / kUnitsPerCell;  // cells
  const Eigen::Vector3d f = (p - g.origin) * g.inv;
  // The dynamic obstacles as the boxes and spheres they are (the field holds every voxel they
  // touch, up to a voxel's diagonal nearer).
  double obstacles = std::numeric_limits<double>::infinity();
  for (const auto& e : snap_->obstacles)
    obstacles = std::min(obstacles, detail::obstacle_distance(e.obstacle, p) * g.inv);
  const bool inside = (f.array() >= 0.0).all() && (f.array() < g.n.cast<double>().array()).all();
  double lower = 0.0, reach = range;
  if (inside) {
    const int x = static_cast<int>(f.x()), y = static_cast<int>(f.y()), z = static_cast<int>(f.z());
    if (base.field->at(g, x, y, z) == 0) return 0.0;  // in an occupied voxel of the map
    if (obstacles <= 0.0) return 0.0;
    const detail::Bounds b =
        detail::stencil_bounds(g, *snap_->field, base.clamp_units, f.x(), f.y(), f.z());
    lower = std::max(0.0, b.lower);
    // Within a voxel of the range: the truth is at least that far.
    if (lower >= range - 1.0) return std::min(lower, range) * g.res;
    // The field's upper bound holds for the map alone when every obstacle is farther than it by
    // more than a voxel's diagonal (the most its voxels reach beyond it).
    if (obstacles > b.upper + detail::kSqrt3) {
      if (b.upper - lower <= 1.0) return lower * g.res;
      reach = std::min(reach, b.upper);
    }
  } else {
    if (base.policy == UnknownSpace::Occupied) return 0.0;
    const double gap = (-f).cwiseMax(f - g.n.cast<double>()).cwiseMax(0.0).norm();
    if (gap >= range) return range * g.res;  // the obstacles lie inside the grid
    lower = gap;
  }
  // Exact: the nearest surface voxel of the map within the reach, and the obstacles.
  reach = std::min(reach, obstacles);
  const double sq = detail::nearest_surface_sq(g, base.surface, f, reach + 1e-9, -1.0);
  if (sq < 0.0) return std::min(lower, range) * g.res;  // too wide a window: the field's bound
  const double exact = std::min({std::sqrt(sq), reach, obstacles, range});
  return std::max(lower, exact) * g.res;
}

double CollisionChecker::clearance_bound(const Pose& pose) const {
  return distance_bound(pose.position) - radius_;
}

double CollisionChecker::exact_clearance(const Pose& pose) const {
  const auto& s = *static_cast<const detail::FclShape*>(fcl_shape_.get());
  const detail::Base& base = *snap_->base;
  const Eigen::Matrix3d rot = (pose.orientation * s.local).normalized().toRotationMatrix();
  double best = std::numeric_limits<double>::infinity();
  if (base.policy == UnknownSpace::Occupied) {
    // Unknown space beyond the map's bounds: the gap from the shape's bounds to their faces.
    const Aabb box = detail::shape_aabb(shape_, rot, pose.position);
    best = std::min((box.min - base.grid.inner.min).minCoeff(),
                    (base.grid.inner.max - box.max).minCoeff());
  }
  fcl::Transform3d tf = fcl::Transform3d::Identity();
  tf.linear() = rot;
  tf.translation() = pose.position;
  fcl::CollisionObjectd object(s.geometry, tf);
  object.computeAABB();
  const auto measure = [&](const fcl::CollisionObjectd* other) {
    fcl::DistanceRequestd request;
    request.gjk_solver_type = fcl::GST_INDEP;  // FCL's own GJK: closer than libccd's
    fcl::DistanceResultd result;
    fcl::distance(&object, other, request, result);
    best = std::min(best, result.min_distance);
  };
  measure(base.tree->object());
  for (const auto& e : snap_->obstacles) measure(e.object.get());
  return best;
}

double CollisionChecker::clearance(const Pose& pose) const {
  if (!pose.position.allFinite()) return -radius_;
  const double range = snap_->base->stats.max_distance;
  const double d = distance(pose.position);
  const double bound = d - radius_;
  // A sphere's clearance is its centre's distance less its radius (distance() is within a
  // voxel); so is any shape's a voxel short of the field's range, beyond which nothing is known.
  // Elsewhere, FCL's.
  if ((shape_.type == ShapeType::Sphere && bound > 0.0) ||
      (d >= range - resolution() && bound >= 0.0))
    return bound;
  const double exact = exact_clearance(pose);
  if (exact_at(pose) == Validity::Free) return std::max({exact, bound, 0.0});
  return std::min(bound, 0.0);  // in collision: the bounding sphere's overlap, a signed depth
}

}  // namespace manobra::world
