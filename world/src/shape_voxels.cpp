// The exact box- and capsule-against-voxel walk over the surface voxels a shape's bounds
// overlap (detail/shape_voxels.h).
#include "detail/shape_voxels.h"

#include <bit>

#include "detail/snapshot.h"

namespace manobra::world::detail {
namespace {

// Calls hit(x, y, z) for the surface voxels among the cells [c0, c1] (inclusive), a row of a
// block (eight bits of its layer word) at a time; true at the first hit.
template <class F>
bool any_surface_cell(const Grid& g, const std::uint64_t* surface, const Eigen::Vector3i& c0,
                      const Eigen::Vector3i& c1, F&& hit) {
  for (int z = c0.z(); z <= c1.z(); ++z) {
    const int bz = z >> kBlockBits, lz = z & (kBlockSide - 1);
    for (int y = c0.y(); y <= c1.y(); ++y) {
      const int by = y >> kBlockBits, ly = y & (kBlockSide - 1);
      for (int bx = c0.x() >> kBlockBits; bx <= c1.x() >> kBlockBits; ++bx) {
        const std::uint64_t word =
            surface[static_cast<std::size_t>(g.block_index(bx, by, bz)) * kBlockSide +
                    static_cast<std::size_t>(lz)];
        const int xa = std::max(c0.x() - bx * kBlockSide, 0);
        const int xb = std::min(c1.x() - bx * kBlockSide, kBlockSide - 1);
        std::uint32_t row = static_cast<std::uint32_t>(word >> (kBlockSide * ly)) & 0xFFu &
                            ((2u << xb) - (1u << xa));
        while (row != 0) {
          const int x = bx * kBlockSide + std::countr_zero(row);
          row &= row - 1;
          if (hit(x, y, z)) return true;
        }
      }
    }
  }
  return false;
}

}  // namespace

ShapeAnswer shape_voxels(const CollisionChecker::Snapshot& s, const Shape& shape,
                         const Eigen::Matrix3d& rot, const Point& c) {
  const bool box = shape.type == ShapeType::Box;
  if ((!box && shape.type != ShapeType::Capsule) || !c.allFinite() || !rot.allFinite())
    return ShapeAnswer::Undecided;
  const Grid& g = s.base->grid;
  const double tol = kShapeTolerance * (1.0 + c.cwiseAbs().maxCoeff() + shape.bounding_radius());
  const Eigen::Vector3d half = shape.size / 2.0;
  const Eigen::Vector3d u = rot.col(2) * shape.length;  // the capsule's segment [p, p + u]
  const Point p = c - u / 2.0;
  const Eigen::Vector3d extent =
      (box ? Eigen::Vector3d(rot.cwiseAbs() * half)
           : Eigen::Vector3d(u.cwiseAbs() / 2.0 + Eigen::Vector3d::Constant(shape.radius)))
          .array() +
      tol;
  // The cells the bounds overlap, touching included, without the grid's padding (free when
  // unknown space is; the caller refuses a shape reaching it when unknown space is occupied).
  Eigen::Vector3i c0, c1;
  std::int64_t cells = 1;
  for (int a = 0; a < 3; ++a) {
    const double lo = std::floor((c[a] - extent[a] - g.origin[a]) * g.inv);
    const double hi = std::floor((c[a] + extent[a] - g.origin[a]) * g.inv);
    c0[a] = static_cast<int>(std::clamp(lo, 1.0, static_cast<double>(g.n[a] - 1)));
    c1[a] = static_cast<int>(std::clamp(hi, 0.0, static_cast<double>(g.n[a] - 2)));
    if (c0[a] > c1[a]) cells = 0;
    if (cells > 0) cells *= c1[a] - c0[a] + 1;
    if (cells > kMaxShapeCells) return ShapeAnswer::Undecided;
  }
  const Eigen::Vector3d cube = Eigen::Vector3d::Constant(g.res / 2.0);
  const double reach_sq = (shape.radius + tol) * (shape.radius + tol);
  if (cells > 0) {
    bool hit = false;
    if (box) {
      const BoxAxes axes(rot, half, cube, tol);
      hit = any_surface_cell(g, s.base->surface, c0, c1, [&](int x, int y, int z) {
        return axes.meets(c - g.center(x, y, z));
      });
    } else {
      hit = any_surface_cell(g, s.base->surface, c0, c1, [&](int x, int y, int z) {
        const Point m = g.center(x, y, z);
        return segment_box_sq(p, u, m - cube, m + cube) <= reach_sq;
      });
    }
    if (hit) return ShapeAnswer::Collision;
  }
  for (const auto& e : s.obstacles) {
    const Obstacle& o = e.obstacle;
    bool hit = false;
    if (o.kind == Obstacle::Kind::Box && box) {
      hit = BoxAxes(rot, half, o.size / 2.0, tol).meets(c - o.center);
    } else if (o.kind == Obstacle::Kind::Box) {
      hit = segment_box_sq(p, u, o.center - o.size / 2.0, o.center + o.size / 2.0) <= reach_sq;
    } else if (box) {
      hit = point_obb_sq(o.center, c, rot, half) <= (o.radius + tol) * (o.radius + tol);
    } else {
      const double r = shape.radius + o.radius + tol;
      hit = point_segment_sq(o.center, p, u) <= r * r;
    }
    if (hit) return ShapeAnswer::Collision;
  }
  return ShapeAnswer::Free;
}

}  // namespace manobra::world::detail
