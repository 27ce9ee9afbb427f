// Exact tests of a box and a capsule against axis-aligned boxes (voxels, dynamic box
// obstacles) and spheres, and the walk that applies them to the surface voxels a shape's bounds
// overlap: what keeps boxes and capsules out of FCL where the answer is clear.
#pragma once

#include <Eigen/Core>
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <utility>

#include "manobra/world/collision.h"

namespace manobra::world::detail {

/// Relative tolerance of the exact tests: a gap of up to this times (1 + the largest coordinate
/// of the pose + the shape's bounding radius) counts as touching, so that rounding (here or in
/// FCL, which computes the voxels' boxes its own way) never makes a touching pair free.
constexpr double kShapeTolerance = 1e-9;
/// The most cells of a shape's bounds the walk visits; a larger shape (in voxels) goes to FCL.
constexpr std::int64_t kMaxShapeCells = 32768;

/// An oriented box (centre c, axes the columns of rot, half extents a) prepared for separating
/// axis tests against axis-aligned boxes of half extents h: the 15 candidate axes (the world's
/// three, the box's three, their nine cross products) and, for each, the sum of both boxes'
/// projected radii plus the tolerance.
struct BoxAxes {
  std::array<Eigen::Vector3d, 15> axis;
  std::array<double, 15> reach{};
  int count = 0;

  BoxAxes(const Eigen::Matrix3d& rot, const Eigen::Vector3d& a, const Eigen::Vector3d& h,
          double tol) {
    const auto add = [&](const Eigen::Vector3d& l) {
      const double n = l.norm();
      if (!(n > 1e-12)) return;  // parallel edges: the face axes already cover that direction
      axis[static_cast<std::size_t>(count)] = l;
      reach[static_cast<std::size_t>(count)] =
          (rot.transpose() * l).cwiseAbs().dot(a) + l.cwiseAbs().dot(h) + tol * n;
      ++count;
    };
    for (int j = 0; j < 3; ++j) add(Eigen::Vector3d::Unit(j));
    for (int i = 0; i < 3; ++i) add(rot.col(i));
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) add(rot.col(i).cross(Eigen::Vector3d::Unit(j)));
  }
  /// Does the box, centred `t` from the axis-aligned box's centre, meet it (touching counts)?
  bool meets(const Eigen::Vector3d& t) const {
    for (int k = 0; k < count; ++k)
      if (std::abs(t.dot(axis[static_cast<std::size_t>(k)])) > reach[static_cast<std::size_t>(k)])
        return false;
    return true;
  }
};

/// Squared distance from the point p to the axis-aligned box [lo, hi] (0 inside).
inline double point_box_sq(const Eigen::Vector3d& p, const Eigen::Vector3d& lo,
                           const Eigen::Vector3d& hi) {
  return (lo - p).cwiseMax(p - hi).cwiseMax(0.0).squaredNorm();
}

/// Squared distance from the segment [p, p + d] to the axis-aligned box [lo, hi], exact up to
/// rounding: the squared distance along the segment is convex and piecewise quadratic, its
/// pieces split where the segment crosses the box's face planes; each piece's minimum is taken
/// in closed form.
inline double segment_box_sq(const Eigen::Vector3d& p, const Eigen::Vector3d& d,
                             const Eigen::Vector3d& lo, const Eigen::Vector3d& hi) {
  std::array<double, 8> ts{};
  int n = 0;
  ts[static_cast<std::size_t>(n++)] = 0.0;
  ts[static_cast<std::size_t>(n++)] = 1.0;
  for (int i = 0; i < 3; ++i) {
    if (d[i] == 0.0) continue;
    for (const double plane : {lo[i], hi[i]}) {
      const double t = (plane - p[i]) / d[i];
      if (t > 0.0 && t < 1.0) ts[static_cast<std::size_t>(n++)] = t;
    }
  }
  for (int k = 1; k < n; ++k)  // at most eight: insertion sort
    for (int j = k; j > 0 && ts[static_cast<std::size_t>(j)] < ts[static_cast<std::size_t>(j - 1)];
         --j)
      std::swap(ts[static_cast<std::size_t>(j)], ts[static_cast<std::size_t>(j - 1)]);
  const auto at = [&](double t) { return point_box_sq(p + d * t, lo, hi); };
  double best = std::min(at(0.0), at(1.0));
  for (int k = 0; k + 1 < n; ++k) {
    const double ta = ts[static_cast<std::size_t>(k)], tb = ts[static_cast<std::size_t>(k + 1)];
    if (!(tb > ta)) continue;
    // Within the piece each axis is below, inside or above the box throughout.
    const Eigen::Vector3d mid = p + d * ((ta + tb) / 2.0);
    double qa = 0.0, qb = 0.0;  // the piece's squared distance: qa t^2 + qb t + const
    for (int i = 0; i < 3; ++i) {
      double plane = 0.0;
      if (mid[i] < lo[i])
        plane = lo[i];
      else if (mid[i] > hi[i])
        plane = hi[i];
      else
        continue;
      qa += d[i] * d[i];
      qb += 2.0 * (p[i] - plane) * d[i];
    }
    if (qa > 0.0) best = std::min(best, at(std::clamp(-qb / (2.0 * qa), ta, tb)));
  }
  return best;
}

/// Squared distance from the point q to the segment [p, p + d].
inline double point_segment_sq(const Eigen::Vector3d& q, const Eigen::Vector3d& p,
                               const Eigen::Vector3d& d) {
  const double dd = d.squaredNorm();
  const double t = dd > 0.0 ? std::clamp((q - p).dot(d) / dd, 0.0, 1.0) : 0.0;
  return (p + d * t - q).squaredNorm();
}

/// Squared distance from the point q to the oriented box (centre c, axes rot, half extents a).
inline double point_obb_sq(const Eigen::Vector3d& q, const Eigen::Vector3d& c,
                           const Eigen::Matrix3d& rot, const Eigen::Vector3d& a) {
  const Eigen::Vector3d local = rot.transpose() * (q - c);
  return (local.cwiseAbs() - a).cwiseMax(0.0).squaredNorm();
}

enum class ShapeAnswer { Free, Collision, Undecided };

/// The shape (box or capsule; `rot` its axes in the world, the shape's own axis the third) at
/// `position` against the snapshot's surface voxels and dynamic obstacles, exactly up to the
/// tolerance. The position must not lie in an occupied voxel (the field answers that first): a
/// shape that meets the occupied voxels then meets a surface voxel. Undecided for any other
/// shape, or when the shape's bounds cover more than kMaxShapeCells cells. Unknown space beyond
/// the map's bounds is the caller's.
ShapeAnswer shape_voxels(const CollisionChecker::Snapshot& s, const Shape& shape,
                         const Eigen::Matrix3d& rot, const Point& position);

}  // namespace manobra::world::detail
