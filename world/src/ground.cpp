// Ground contact: the floor under a ground vehicle's footprint.
#include "manobra/world/ground.h"

#include <cmath>
#include <numbers>

namespace manobra::world {

double half_height(const Shape& shape) {
  switch (shape.type) {
    case ShapeType::Sphere:
      return shape.radius;
    case ShapeType::Box:
      return shape.size.z() / 2.0;
    case ShapeType::Cylinder:
      return shape.vertical ? shape.length / 2.0 : shape.radius;
    case ShapeType::Capsule:
      return shape.vertical ? shape.length / 2.0 + shape.radius : shape.radius;
  }
  return shape.bounding_radius();
}

std::vector<Eigen::Vector2d> footprint(const Shape& shape) {
  std::vector<Eigen::Vector2d> points{Eigen::Vector2d::Zero()};
  Eigen::Vector2d half = Eigen::Vector2d::Constant(shape.radius);
  bool round = true;
  if (shape.type == ShapeType::Box) {
    half = shape.size.head<2>() / 2.0;
    round = false;
  } else if ((shape.type == ShapeType::Cylinder || shape.type == ShapeType::Capsule) &&
             !shape.vertical) {
    // Lying along the body x axis: its straight part is a rectangle from above.
    half = Eigen::Vector2d(shape.length / 2.0, shape.radius);
    round = false;
  }
  if (round) {
    for (int k = 0; k < 8; ++k) {
      const double a = k * std::numbers::pi / 4.0;
      points.emplace_back(half.x() * std::cos(a), half.y() * std::sin(a));
    }
    return points;
  }
  for (const double sx : {-1.0, 0.0, 1.0})
    for (const double sy : {-1.0, 0.0, 1.0})
      if (sx != 0.0 || sy != 0.0) points.emplace_back(sx * half.x(), sy * half.y());
  return points;
}

double support_reach(const CollisionChecker& checker) {
  return checker.vehicle().safety_margin + checker.resolution();
}

double ride_height(const CollisionChecker& checker, double floor_top) {
  return floor_top + half_height(checker.shape()) + checker.resolution() / 4.0;
}

GroundContact ground_contact(const CollisionChecker& checker, const Pose& pose) {
  GroundContact out;
  const double res = checker.resolution();
  const double lowest = pose.position.z() - half_height(checker.shape());
  const double reach = support_reach(checker);
  // Samples every half voxel from the shape's lowest point down to `reach` below it.
  const int samples = static_cast<int>(std::ceil(reach / (res / 2.0))) + 1;
  const double yaw = pose.yaw();
  const double c = std::cos(yaw), s = std::sin(yaw);
  const Aabb grid = checker.bounds();
  const auto floor_under = [&](const Eigen::Vector2d& body) {
    const Point at(pose.position.x() + c * body.x() - s * body.y(),
                   pose.position.y() + s * body.x() + c * body.y(), lowest);
    for (int k = 0; k < samples; ++k) {
      const Point q(at.x(), at.y(), lowest - std::min(reach, k * res / 2.0));
      // Outside the map there is no floor, whatever the unknown-space policy says of it.
      if (!grid.contains(q)) continue;
      if (checker.occupancy(q) == Occupancy::Occupied) return true;
    }
    return false;
  };
  out.supported = true;
  for (const Eigen::Vector2d& body : footprint(checker.vehicle().shape)) {
    if (floor_under(body)) continue;
    out.supported = false;
    out.unsupported = Point(pose.position.x() + c * body.x() - s * body.y(),
                            pose.position.y() + s * body.x() + c * body.y(), lowest);
    break;
  }
  // The floor under the centre: the first occupied cell below the lowest point, cell by cell
  // down to the bottom of the map's grid (a step count of the grid's height in cells).
  const Aabb& b = grid;
  const double top = std::min(lowest, b.max.z());
  if (top > b.min.z() && b.contains(Point(pose.position.x(), pose.position.y(), b.min.z()))) {
    const auto cells = static_cast<int>(std::ceil((top - b.min.z()) / res));
    const double base = std::floor((top - b.min.z()) / res);
    for (int k = 0; k <= cells; ++k) {
      const double cell_bottom = b.min.z() + (base - k) * res;
      if (cell_bottom < b.min.z() - 1e-9) break;
      const Point q(pose.position.x(), pose.position.y(), cell_bottom + res / 2.0);
      if (checker.occupancy(q) == Occupancy::Occupied) {
        out.floor_top = cell_bottom + res;
        break;
      }
    }
  }
  return out;
}

}  // namespace manobra::world
