// Pieces of the collision checker shared by its checks (collision.cpp) and its distances
// (distance.cpp): the FCL shape, the shape's bounds, the field's eight-centre bounds and the
// distance to a dynamic obstacle.
#pragma once

#include <fcl/geometry/shape/box.h>
#include <fcl/geometry/shape/capsule.h>
#include <fcl/geometry/shape/cylinder.h>
#include <fcl/geometry/shape/sphere.h>
#include <fcl/narrowphase/collision_object.h>

#include <Eigen/Geometry>
#include <cmath>
#include <memory>

#include "detail/snapshot.h"

namespace manobra::world::detail {

struct FclShape {
  std::shared_ptr<fcl::CollisionGeometryd> geometry;
  Eigen::Quaterniond local = Eigen::Quaterniond::Identity();  // shape axis in the body frame
};

inline FclShape make_shape(const Shape& s) {
  FclShape f;
  switch (s.type) {
    case ShapeType::Sphere:
      f.geometry = std::make_shared<fcl::Sphered>(s.radius);
      break;
    case ShapeType::Box:
      f.geometry = std::make_shared<fcl::Boxd>(s.size.x(), s.size.y(), s.size.z());
      break;
    case ShapeType::Cylinder:
      f.geometry = std::make_shared<fcl::Cylinderd>(s.radius, s.length);
      break;
    case ShapeType::Capsule:
      f.geometry = std::make_shared<fcl::Capsuled>(s.radius, s.length);
      break;
  }
  if ((s.type == ShapeType::Cylinder || s.type == ShapeType::Capsule) && !s.vertical)
    f.local = Eigen::Quaterniond(Eigen::AngleAxisd(M_PI / 2.0, Eigen::Vector3d::UnitY()));
  return f;
}

// Exact axis-aligned bounds of the shape at `pose` (always inside its bounding ball).
inline Aabb shape_aabb(const Shape& s, const Eigen::Matrix3d& rot, const Point& c) {
  Eigen::Vector3d e;
  if (s.type == ShapeType::Sphere) {
    e.setConstant(s.radius);
  } else if (s.type == ShapeType::Box) {
    e = rot.cwiseAbs() * (s.size / 2.0);
  } else {
    const Eigen::Vector3d u = rot.col(2);
    const double h = s.length / 2.0;
    for (int i = 0; i < 3; ++i) {
      const double across =
          s.type == ShapeType::Capsule ? 1.0 : std::sqrt(std::max(0.0, 1.0 - u[i] * u[i]));
      e[i] = std::abs(u[i]) * h + s.radius * across;
    }
  }
  return Aabb{c - e, c + e};
}

// Bounds of the distance (cells) from the position f (cells from the grid's origin) to the
// nearest occupied voxel box, from the field at the eight cell centres around it: the distance
// is 1-Lipschitz, so each centre q bounds it by D(q) -+ |f - q| (D(q) in [v / 8, (v + 1) / 8),
// no upper bound where v saturates). The centre on the far side from an obstacle often bounds
// it much better than the position's own cell.
struct Bounds {
  double lower = 0.0, upper = INFINITY;
};
inline Bounds stencil_bounds(const detail::Grid& g, const detail::Field& field, int clamp_units,
                             double fx, double fy, double fz) {
  Bounds b;
  const int x0 = static_cast<int>(std::floor(fx - 0.5));
  const int y0 = static_cast<int>(std::floor(fy - 0.5));
  const int z0 = static_cast<int>(std::floor(fz - 0.5));
  for (int k = 0; k < 8; ++k) {
    const int x = x0 + (k & 1), y = y0 + ((k >> 1) & 1), z = z0 + (k >> 2);
    if (x < 0 || y < 0 || z < 0 || x >= g.n.x() || y >= g.n.y() || z >= g.n.z()) continue;
    const int v = field.at(g, x, y, z);
    const double dx = fx - x - 0.5, dy = fy - y - 0.5, dz = fz - z - 0.5;
    const double off = std::sqrt(dx * dx + dy * dy + dz * dz);
    b.lower = std::max(b.lower, static_cast<double>(v) / kUnitsPerCell - off);
    if (v < clamp_units)
      b.upper = std::min(b.upper, static_cast<double>(v + 1) / kUnitsPerCell + off);
  }
  return b;
}

// Distance from `p` to a dynamic obstacle (0 inside it), in metres.
inline double obstacle_distance(const Obstacle& o, const Point& p) {
  if (o.kind == Obstacle::Kind::Sphere) return std::max(0.0, (p - o.center).norm() - o.radius);
  return ((p - o.center).cwiseAbs() - o.size / 2.0).cwiseMax(0.0).norm();
}

}  // namespace manobra::world::detail
