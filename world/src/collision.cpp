// CollisionChecker: the distance-field fast path, the FCL band and segment marching.
#include "manobra/world/collision.h"

#include <fcl/narrowphase/collision.h>

#include <algorithm>
#include <cmath>

#include "detail/checker_parts.h"
#include "detail/shape_voxels.h"
#include "detail/snapshot.h"

namespace manobra::world {
namespace {

using detail::Bounds;
using detail::FclShape;
using detail::kUnitsPerCell;
using detail::obstacle_distance;
using detail::shape_aabb;
using detail::stencil_bounds;

// Positions closer than this (in cells) to the shape's bounding or inscribed sphere go to FCL:
// the own test and FCL's may round differently there.
constexpr double kTie = 1e-6;
// The farthest a position lies from its cell's centre, in field units.
constexpr double kHalfDiagonalUnits = 1.7320508075688772 / 2.0 * kUnitsPerCell;
// How far beyond the bounding sphere (cells) a segment's band test looks, to advance further.
constexpr double kSegmentReach = 2.0;

enum class Band { Free, Collision, Undecided };

// The own band test: the exact distance from the position to the nearest occupied point (the
// map's surface voxels, which carry the unknown-space policy, and the dynamic obstacles as the
// boxes and spheres they are), against the shape's bounding sphere (nothing that close: free at
// any orientation) and inscribed sphere (something inside it: collision). `clear_cells`
// receives a lower bound of that distance minus the bounding radius, in cells, when the answer
// is free (at most `extra_cells`).
Band surface_test(const CollisionChecker::Snapshot& s, const Point& p, double outer_cells,
                  double inner_cells, double extra_cells, double& clear_cells) {
  const detail::Grid& g = s.base->grid;
  const Eigen::Vector3d f = (p - g.origin) * g.inv;
  const double outer = outer_cells + kTie, inner = inner_cells - kTie;
  const double reach = outer + extra_cells;
  const double stop = inner > 0.0 ? inner * inner : 0.0;
  double best = detail::nearest_surface_sq(g, s.base->surface, f, reach, stop);
  if (best < 0.0) return Band::Undecided;
  for (const auto& e : s.obstacles) {
    if (best < stop) break;
    const double d = obstacle_distance(e.obstacle, p) * g.inv;
    best = std::min(best, d * d);
  }
  if (best < stop) return Band::Collision;
  if (best > outer * outer) {
    clear_cells = std::sqrt(std::min(best, reach * reach)) - outer;
    return Band::Free;
  }
  return Band::Undecided;
}

// The field that may claim a collision at `p`: the map's alone near a dynamic obstacle (within
// `reach`, m). The field holds every voxel an obstacle touches, up to a voxel's diagonal beyond
// it, so near one a collision is left to the band test, which takes the obstacles as they are.
const detail::Field& hit_field(const CollisionChecker::Snapshot& s, const Point& p, double reach) {
  for (const auto& e : s.obstacles)
    if (obstacle_distance(e.obstacle, p) < reach) return *s.base->field;
  return *s.field;
}

// The value of `f` at the cell holding `p` (inside the grid).
int cell_value(const CollisionChecker::Snapshot& s, const detail::Field& f, const Point& p) {
  const detail::Grid& g = s.base->grid;
  const Eigen::Vector3d c = (p - g.origin) * g.inv;
  return f.at(g, static_cast<int>(c.x()), static_cast<int>(c.y()), static_cast<int>(c.z()));
}

Pose interpolate(const Pose& a, const Pose& b, double t) {
  return Pose{a.position + (b.position - a.position) * t, a.orientation.slerp(t, b.orientation)};
}

// What the bounding and inscribed spheres leave open, for a box or a capsule: the exact shape
// against the surface voxels; for a cylinder, free if its bounding box is free, collision if
// the box inscribed in it (square section) is in collision. Undecided for a sphere, a shape too
// large for the walk, or a cylinder between its two boxes.
detail::ShapeAnswer shape_answer(const CollisionChecker::Snapshot& snap, const Shape& shape,
                                 const FclShape& fcl, const Pose& pose) {
  using detail::ShapeAnswer;
  if (shape.type == ShapeType::Sphere) return ShapeAnswer::Undecided;
  const detail::Base& base = *snap.base;
  const Eigen::Matrix3d rot = (pose.orientation * fcl.local).normalized().toRotationMatrix();
  const Point& p = pose.position;
  if (base.policy == UnknownSpace::Occupied && !base.grid.inner.contains(shape_aabb(shape, rot, p)))
    return ShapeAnswer::Collision;  // unknown space beyond the map's bounds, as FCL's check
  if (shape.type != ShapeType::Cylinder) return detail::shape_voxels(snap, shape, rot, p);
  const double r = shape.radius, l = shape.length;
  if (detail::shape_voxels(snap, Shape::box(Eigen::Vector3d(2 * r, 2 * r, l)), rot, p) ==
      ShapeAnswer::Free)
    return ShapeAnswer::Free;
  if (detail::shape_voxels(snap, Shape::box(Eigen::Vector3d(M_SQRT2 * r, M_SQRT2 * r, l)), rot,
                           p) == ShapeAnswer::Collision)
    return ShapeAnswer::Collision;
  return ShapeAnswer::Undecided;
}

// The last steps of a pose check: the exact shape test (counted as an own voxel answer), else
// `exact()` (FCL).
template <class Exact>
Validity shape_or_exact(const CollisionChecker::Snapshot& snap, const Shape& shape,
                        const FclShape& fcl, const Pose& pose, CheckCounters* c, Exact&& exact) {
  const detail::ShapeAnswer a = shape_answer(snap, shape, fcl, pose);
  if (a != detail::ShapeAnswer::Undecided) {
    if (c != nullptr) ++c->voxel;
    return a == detail::ShapeAnswer::Free ? Validity::Free : Validity::Collision;
  }
  if (c != nullptr) ++c->exact;
  return exact();
}

}  // namespace

CollisionChecker::CollisionChecker(std::shared_ptr<const Snapshot> snapshot, const Vehicle& vehicle)
    : snap_(std::move(snapshot)), vehicle_(vehicle), shape_(vehicle.collision_shape()) {
  const detail::Base& base = *snap_->base;
  radius_ = shape_.bounding_radius();
  // Thresholds in field units (1/8 cell) for a position at its cell's centre; a position e
  // cells from the centre shifts both by 8 e (see check()).
  // Free: the nearest occupied voxel's box is at least v / 8 - e cells away (the field holds
  // the distance from the cell's centre to it, rounded down; distance is 1-Lipschitz).
  free_at_ = radius_ * base.grid.inv * kUnitsPerCell + 1e-6;
  // Collision: an occupied voxel's box comes within (v + 1) / 8 + e cells, inside the shape's
  // inscribed ball, so the shape contains a point of that voxel.
  hit_at_ = shape_.inscribed_radius() * base.grid.inv * kUnitsPerCell - 1.0 - 1e-6;
  band_step_ = base.grid.res / 4.0;
  fcl_shape_ = std::make_shared<FclShape>(detail::make_shape(shape_));
}

UnknownSpace CollisionChecker::unknown_space() const {
  return snap_->base->policy;
}
Aabb CollisionChecker::bounds() const {
  return snap_->base->grid.inner;
}
double CollisionChecker::resolution() const {
  return snap_->base->grid.res;
}
FieldStats CollisionChecker::field_stats() const {
  FieldStats s = snap_->base->stats;
  s.updated_cells = snap_->updated_cells;
  s.obstacle_tests = snap_->obstacle_tests;
  return s;
}
std::size_t CollisionChecker::obstacle_count() const {
  return snap_->obstacles.size();
}

namespace {

/// `p` in the grid's cells (fractional), false outside the grid.
bool in_cells(const detail::Grid& g, const Point& p, double& fx, double& fy, double& fz) {
  fx = (p.x() - g.origin.x()) * g.inv;
  fy = (p.y() - g.origin.y()) * g.inv;
  fz = (p.z() - g.origin.z()) * g.inv;
  return fx >= 0.0 && fy >= 0.0 && fz >= 0.0 && fx < g.n.x() && fy < g.n.y() && fz < g.n.z();
}

}  // namespace

bool CollisionChecker::fast_lookup(const Point& p, int& value, double& offset) const {
  const detail::Grid& g = snap_->base->grid;
  double fx = 0, fy = 0, fz = 0;
  if (!in_cells(g, p, fx, fy, fz)) return false;
  const int x = static_cast<int>(fx), y = static_cast<int>(fy), z = static_cast<int>(fz);
  value = snap_->field->at(g, x, y, z);
  const double dx = fx - x - 0.5, dy = fy - y - 0.5, dz = fz - z - 0.5;
  offset = std::sqrt(dx * dx + dy * dy + dz * dz);  // |p - cell centre| in cells
  return true;
}

bool CollisionChecker::fast_lookup(const Point& p, int& value) const {
  // As above, without the offset's square root: occupancy() asks this for every pixel of a
  // picture's top view.
  const detail::Grid& g = snap_->base->grid;
  double fx = 0, fy = 0, fz = 0;
  if (!in_cells(g, p, fx, fy, fz)) return false;
  value = snap_->field->at(g, static_cast<int>(fx), static_cast<int>(fy), static_cast<int>(fz));
  return true;
}

Validity CollisionChecker::exact_at(const Pose& pose) const {
  const auto& s = *static_cast<const FclShape*>(fcl_shape_.get());
  const detail::Base& base = *snap_->base;
  const Eigen::Matrix3d rot = (pose.orientation * s.local).normalized().toRotationMatrix();
  if (base.policy == UnknownSpace::Occupied &&
      !base.grid.inner.contains(shape_aabb(shape_, rot, pose.position)))
    return Validity::Collision;  // unknown space beyond the map's bounds
  fcl::Transform3d tf = fcl::Transform3d::Identity();
  tf.linear() = rot;
  tf.translation() = pose.position;
  fcl::CollisionObjectd object(s.geometry, tf);
  object.computeAABB();
  fcl::CollisionRequestd request;
  fcl::CollisionResultd result;
  fcl::collide(&object, base.tree->object(), request, result);
  if (result.isCollision()) return Validity::Collision;
  for (const auto& e : snap_->obstacles) {
    result.clear();
    fcl::collide(&object, e.object.get(), request, result);
    if (result.isCollision()) return Validity::Collision;
  }
  return Validity::Free;
}

Validity CollisionChecker::check(const Pose& pose, CheckCounters* c) const {
  if (c != nullptr) ++c->checks;
  const detail::Grid& g = snap_->base->grid;
  const detail::Field& field = *snap_->field;
  const Point& p = pose.position;
  const double fx = (p.x() - g.origin.x()) * g.inv;
  const double fy = (p.y() - g.origin.y()) * g.inv;
  const double fz = (p.z() - g.origin.z()) * g.inv;
  if (!(fx >= 0.0 && fy >= 0.0 && fz >= 0.0 && fx < g.n.x() && fy < g.n.y() && fz < g.n.z())) {
    if (snap_->base->policy == UnknownSpace::Occupied || !p.allFinite()) {
      if (c != nullptr) ++c->fast_collision;
      return Validity::Collision;
    }
    return shape_or_exact(*snap_, shape_, *static_cast<const FclShape*>(fcl_shape_.get()), pose, c,
                          [&] { return exact_at(pose); });
  }
  const int x = static_cast<int>(fx), y = static_cast<int>(fy), z = static_cast<int>(fz);
  const auto bi = static_cast<std::size_t>(
      g.block_index(x >> detail::kBlockBits, y >> detail::kBlockBits, z >> detail::kBlockBits));
  // Every cell of the block's quarter is far enough, wherever the position lies in its cell: no
  // need to touch the block's own bytes (the minima, 8 bytes a block, stay in cache).
  if (field.low[detail::Field::low_index(bi, x, y, z)] > free_at_ + kHalfDiagonalUnits) {
    if (c != nullptr) ++c->fast_free;
    return Validity::Free;
  }
  const int v = field.data[bi][detail::Grid::cell_in_block(x, y, z)];
  const double dx = fx - x - 0.5, dy = fy - y - 0.5, dz = fz - z - 0.5;
  const double e = std::sqrt(dx * dx + dy * dy + dz * dz);  // |p - cell centre| in cells
  if (v > free_at_ + e * kUnitsPerCell) {
    if (c != nullptr) ++c->fast_free;
    return Validity::Free;
  }
  const detail::Field& hits = hit_field(*snap_, p, shape_.inscribed_radius() + 2.0 * g.res);
  const int vh = &hits == &field ? v : hits.at(g, x, y, z);
  // A saturated value is "at least this far", never a distance: it proves no collision.
  if (vh == 0 || (vh < snap_->base->clamp_units && vh <= hit_at_ - e * kUnitsPerCell)) {
    if (c != nullptr) ++c->fast_collision;
    return Validity::Collision;
  }
  const double outer = radius_ * g.inv, inner = shape_.inscribed_radius() * g.inv;
  const Bounds near = stencil_bounds(g, field, snap_->base->clamp_units, fx, fy, fz);
  if (near.lower > outer + kTie) {
    if (c != nullptr) ++c->fast_free;
    return Validity::Free;
  }
  const double upper = &hits == &field
                           ? near.upper
                           : stencil_bounds(g, hits, snap_->base->clamp_units, fx, fy, fz).upper;
  if (upper < inner - kTie) {
    if (c != nullptr) ++c->fast_collision;
    return Validity::Collision;
  }
  double clear = 0.0;
  const Band band = surface_test(*snap_, p, outer, inner, 0.0, clear);
  if (band != Band::Undecided) {
    if (c != nullptr) ++c->voxel;
    return band == Band::Free ? Validity::Free : Validity::Collision;
  }
  return shape_or_exact(*snap_, shape_, *static_cast<const FclShape*>(fcl_shape_.get()), pose, c,
                        [&] { return exact_at(pose); });
}

Validity CollisionChecker::check_exact(const Pose& pose, CheckCounters* c) const {
  if (c != nullptr) ++c->checks, ++c->exact;
  if (!pose.position.allFinite()) return Validity::Collision;
  return exact_at(pose);
}

SegmentResult CollisionChecker::check_segment(const Pose& a, const Pose& b,
                                              CheckCounters* c) const {
  SegmentResult r;
  const double length = (b.position - a.position).norm();
  const double turn = a.orientation.angularDistance(b.orientation);
  const double sweep = length + turn * radius_;  // farthest any point of the shape moves
  const double unit = resolution() / kUnitsPerCell;
  // Never certified free: a segment with a non-finite end or sweep (a length beyond ~1.3e154
  // overflows the norm), one of more than kMaxSegmentSteps band steps, or one that would take
  // more poses than the count computed here. Every step advances at least band_step_, so
  // ceil(sweep / band_step_) + 1 poses cover the segment; twice that, plus two, leaves room for
  // rounding and is reached only if t stops moving.
  const double steps = std::ceil(sweep / band_step_);
  if (!(steps <= static_cast<double>(kMaxSegmentSteps)) || !a.position.allFinite() ||
      !b.position.allFinite())
    return SegmentResult{Validity::Collision, 0.0, 0};
  const double max_poses = 2.0 * steps + 2.0;
  const double obstacle_reach = shape_.inscribed_radius() + 2.0 * resolution();
  // A saturated value is "at least this far", never a distance: it proves no collision.
  const auto claims_hit = [this](int value, double offset) {
    return value == 0 ||
           (value < snap_->base->clamp_units && value <= hit_at_ - offset * kUnitsPerCell);
  };
  double t = 0.0;
  double last_free = 0.0;
  while (true) {
    if (static_cast<double>(r.poses) >= max_poses)
      return SegmentResult{Validity::Collision, last_free, r.poses};
    const Pose p = interpolate(a, b, t);
    ++r.poses;
    if (c != nullptr) ++c->checks;
    int v = 0;
    double e = 0.0;
    double advance = band_step_;
    bool exact = false;
    if (!fast_lookup(p.position, v, e)) {
      if (snap_->base->policy == UnknownSpace::Occupied || !p.position.allFinite()) {
        if (c != nullptr) ++c->fast_collision;
        return SegmentResult{Validity::Collision, last_free, r.poses};
      }
      exact = true;
    } else if (const detail::Field& hits = hit_field(*snap_, p.position, obstacle_reach);
               claims_hit(&hits == snap_->field.get() ? v : cell_value(*snap_, hits, p.position),
                          e)) {
      if (c != nullptr) ++c->fast_collision;
      return SegmentResult{Validity::Collision, last_free, r.poses};
    } else {
      // Slack: how far every point of the shape may move and stay clear of obstacles.
      const double slack = (v - free_at_ - e * kUnitsPerCell) * unit;
      const detail::Grid& g = snap_->base->grid;
      const double outer = radius_ * g.inv, inner = shape_.inscribed_radius() * g.inv;
      const Eigen::Vector3d f = (p.position - g.origin) * g.inv;
      Bounds near;
      if (!(slack > 0.0 && slack >= band_step_))
        near = stencil_bounds(g, *snap_->field, snap_->base->clamp_units, f.x(), f.y(), f.z());
      const double near_slack = (near.lower - outer - kTie) * g.res;
      if (slack > 0.0 && slack >= band_step_) {
        advance = slack;
        if (c != nullptr) ++c->fast_free;
      } else if (near_slack >= band_step_) {
        advance = near_slack;
        if (c != nullptr) ++c->fast_free;
      } else if ((&hits == snap_->field.get()
                      ? near.upper
                      : stencil_bounds(g, hits, snap_->base->clamp_units, f.x(), f.y(), f.z())
                            .upper) < inner - kTie) {
        if (c != nullptr) ++c->fast_collision;
        return SegmentResult{Validity::Collision, last_free, r.poses};
      } else {
        double clear = 0.0;
        const Band band = surface_test(*snap_, p.position, outer, inner, kSegmentReach, clear);
        if (band == Band::Collision) {
          if (c != nullptr) ++c->voxel;
          return SegmentResult{Validity::Collision, last_free, r.poses};
        }
        if (band == Band::Free) {
          if (c != nullptr) ++c->voxel;
          advance = std::max(band_step_, clear * resolution());
        } else {
          exact = true;
        }
      }
    }
    if (exact && shape_or_exact(*snap_, shape_, *static_cast<const FclShape*>(fcl_shape_.get()), p,
                                c, [&] { return exact_at(p); }) == Validity::Collision)
      return SegmentResult{Validity::Collision, last_free, r.poses};
    last_free = t;
    if (t >= 1.0 || sweep <= 0.0) break;
    t = std::min(1.0, t + advance / sweep);
  }
  r.last_free = 1.0;
  return r;
}

SegmentResult CollisionChecker::check_segment_exact(const Pose& a, const Pose& b,
                                                    CheckCounters* c) const {
  SegmentResult r;
  const double sweep =
      (b.position - a.position).norm() + a.orientation.angularDistance(b.orientation) * radius_;
  // The step count, computed before the walk: a non-finite sweep, or one of more than
  // kMaxSegmentSteps, is never walked, nor called free.
  if (!(std::ceil(sweep / band_step_) <= static_cast<double>(kMaxSegmentSteps)))
    return SegmentResult{Validity::Collision, 0.0, 0};
  const auto steps = static_cast<std::uint64_t>(std::ceil(sweep / band_step_));
  double last_free = 0.0;
  for (std::uint64_t i = 0; i <= steps; ++i) {
    const double t = steps == 0 ? 1.0 : static_cast<double>(i) / static_cast<double>(steps);
    ++r.poses;
    if (check_exact(interpolate(a, b, t), c) == Validity::Collision)
      return SegmentResult{Validity::Collision, last_free, r.poses};
    last_free = t;
  }
  r.last_free = 1.0;
  return r;
}

Occupancy CollisionChecker::occupancy(const Point& p) const {
  int v = 0;
  if (!fast_lookup(p, v))
    return snap_->base->policy == UnknownSpace::Occupied ? Occupancy::Occupied : Occupancy::Free;
  return v == 0 ? Occupancy::Occupied : Occupancy::Free;
}

RayHit CollisionChecker::cast_ray(const Point& origin, const Eigen::Vector3d& direction,
                                  double max_range) const {
  RayHit hit;
  const detail::Grid& g = snap_->base->grid;
  const bool outside_blocks = snap_->base->policy == UnknownSpace::Occupied;
  const double norm = direction.norm();
  if (!(norm > 0.0) || !origin.allFinite() || !direction.allFinite()) return hit;
  const Eigen::Vector3d d = direction / norm;
  const Eigen::Vector3d hi = g.origin + g.n.cast<double>() * g.res;
  double range = max_range > 0.0 ? max_range : (hi - g.origin).norm() + (origin - g.origin).norm();
  // Clip the ray to the grid.
  double t0 = 0.0, t1 = range;
  for (int i = 0; i < 3; ++i) {
    if (std::abs(d[i]) < 1e-15) {
      if (origin[i] < g.origin[i] || origin[i] >= hi[i]) t1 = -1.0;
      continue;
    }
    double ta = (g.origin[i] - origin[i]) / d[i], tb = (hi[i] - origin[i]) / d[i];
    if (ta > tb) std::swap(ta, tb);
    t0 = std::max(t0, ta);
    t1 = std::min(t1, tb);
  }
  if (t0 > 0.0 && outside_blocks) return RayHit{true, origin, 0.0};
  if (t1 < t0) {
    hit.point = origin + d * range;
    hit.distance = range;
    return hit;
  }
  // Amanatides-Woo voxel walk from the entry point.
  const Point start = origin + d * (t0 + 1e-9);
  Eigen::Vector3i cell = ((start - g.origin) * g.inv).array().floor().cast<int>();
  cell = cell.cwiseMax(0).cwiseMin(g.n - Eigen::Vector3i::Ones());
  Eigen::Vector3i step;
  Eigen::Vector3d t_next, t_delta;
  for (int i = 0; i < 3; ++i) {
    step[i] = d[i] > 0 ? 1 : -1;
    t_delta[i] = std::abs(d[i]) < 1e-15 ? INFINITY : g.res / std::abs(d[i]);
    const double boundary = g.origin[i] + (cell[i] + (d[i] > 0 ? 1 : 0)) * g.res;
    t_next[i] = std::abs(d[i]) < 1e-15 ? INFINITY : (boundary - origin[i]) / d[i];
  }
  double t = t0;
  while (t <= t1) {
    if (snap_->field->at(g, cell.x(), cell.y(), cell.z()) == 0) {
      hit.hit = true;
      hit.point = g.center(cell.x(), cell.y(), cell.z());
      hit.distance = t;
      return hit;
    }
    int axis = 0;
    t_next.minCoeff(&axis);
    t = t_next[axis];
    t_next[axis] += t_delta[axis];
    cell[axis] += step[axis];
    if (cell[axis] < 0 || cell[axis] >= g.n[axis]) break;
  }
  hit.point = origin + d * range;
  hit.distance = range;
  return hit;
}

}  // namespace manobra::world
