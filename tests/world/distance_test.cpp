// distance() and clearance() against fcl::distance: true lower bounds within one voxel, on
// random (off-centre) points and poses in and beside maps at 5 mm to 20 cm, the field's
// saturation band included, with and without dynamic obstacles; a pose FCL calls free never has
// a negative clearance.
#include <fcl/geometry/shape/box.h>
#include <fcl/geometry/shape/capsule.h>
#include <fcl/geometry/shape/cylinder.h>
#include <fcl/geometry/shape/sphere.h>
#include <fcl/narrowphase/distance.h>
#include <fmt/format.h>
#include <fmt/ranges.h>
#include <gtest/gtest.h>
#include <manobra/world/world.h>

#include <optional>
#include <random>

#include "test_maps.h"

namespace manobra::world {
namespace {

double uniform(std::mt19937_64& rng) {
  return static_cast<double>(rng() >> 11) * 0x1.0p-53;
}

struct Solid {
  std::shared_ptr<fcl::CollisionGeometryd> geometry;
  Point center;
};

Solid box(const Point& lo, const Point& hi) {
  const Eigen::Vector3d s = hi - lo;
  return {std::make_shared<fcl::Boxd>(s.x(), s.y(), s.z()), (lo + hi) / 2.0};
}

// FCL's distance from `body` to the nearest solid (0 touching).
double fcl_nearest(const std::vector<Solid>& solids, const fcl::CollisionObjectd& body) {
  double best = INFINITY;
  for (const auto& s : solids) {
    fcl::Transform3d tf = fcl::Transform3d::Identity();
    tf.translation() = s.center;
    fcl::CollisionObjectd object(s.geometry, tf);
    fcl::DistanceRequestd request;
    request.gjk_solver_type = fcl::GST_INDEP;  // FCL's own GJK: closer than libccd's
    fcl::DistanceResultd result;
    fcl::distance(&body, &object, request, result);
    best = std::min(best, std::max(0.0, result.min_distance));
  }
  return best;
}

// FCL's distance from `p` to the nearest solid (a sphere of 1 µm, its radius added back).
double fcl_distance(const std::vector<Solid>& solids, const Point& p) {
  constexpr double kDot = 1e-6;
  fcl::Transform3d at = fcl::Transform3d::Identity();
  at.translation() = p;
  const fcl::CollisionObjectd dot(std::make_shared<fcl::Sphered>(kDot), at);
  const double d = fcl_nearest(solids, dot);
  return d > 0.0 ? d + kDot : 0.0;
}

// FCL's distance from the vehicle's collision shape at `pose` to the nearest solid (0 touching).
double fcl_clearance(const std::vector<Solid>& solids, const Shape& shape, const Pose& pose) {
  std::shared_ptr<fcl::CollisionGeometryd> g;
  Eigen::Quaterniond local = Eigen::Quaterniond::Identity();
  switch (shape.type) {
    case ShapeType::Sphere:
      g = std::make_shared<fcl::Sphered>(shape.radius);
      break;
    case ShapeType::Box:
      g = std::make_shared<fcl::Boxd>(shape.size.x(), shape.size.y(), shape.size.z());
      break;
    case ShapeType::Cylinder:
      g = std::make_shared<fcl::Cylinderd>(shape.radius, shape.length);
      break;
    case ShapeType::Capsule:
      g = std::make_shared<fcl::Capsuled>(shape.radius, shape.length);
      break;
  }
  if (shape.type == ShapeType::Cylinder || shape.type == ShapeType::Capsule) {
    if (!shape.vertical) local = Eigen::AngleAxisd(M_PI / 2.0, Eigen::Vector3d::UnitY());
  }
  fcl::Transform3d at = fcl::Transform3d::Identity();
  at.linear() = (pose.orientation * local).toRotationMatrix();
  at.translation() = pose.position;
  const fcl::CollisionObjectd body(g, at);
  return fcl_nearest(solids, body);
}

struct Blocks {
  std::optional<World> world;
  std::vector<Solid> solids;
};

// test::blocks_map() at `res` for a multirotor under `unknown: free`, its blocks (and obstacles)
// as FCL solids.
Blocks blocks_world(double res, bool with_obstacles) {
  Blocks b;
  Vehicle vehicle = Vehicle::defaults(VehicleKind::Multirotor);
  vehicle.unknown = UnknownSpace::Free;
  auto world = World::create(std::make_shared<Map>(test::blocks_map(res)), vehicle);
  if (!world) {
    ADD_FAILURE() << world.error();
    return b;
  }
  b.solids = {box(Point(0.6, 0.6, 0.0), Point(0.8, 0.8, 1.2)),
              box(Point(0.0, 1.2, 0.4), Point(0.4, 1.6, 0.6)),
              box(Point(1.2, 0.0, 0.8), Point(1.6, 0.6, 1.2))};
  if (with_obstacles) {
    EXPECT_TRUE(world->add_obstacle(Obstacle::sphere(Point(1.25, 1.25, 0.3), 0.13)));
    EXPECT_TRUE(world->add_obstacle(
        Obstacle::box(Point(0.31, 0.27, 1.0), Eigen::Vector3d(0.17, 0.23, 0.11))));
    b.solids.push_back({std::make_shared<fcl::Sphered>(0.13), Point(1.25, 1.25, 0.3)});
    b.solids.push_back(box(Point(0.31 - 0.085, 0.27 - 0.115, 1.0 - 0.055),
                           Point(0.31 + 0.085, 0.27 + 0.115, 1.0 + 0.055)));
  }
  b.world.emplace(std::move(*world));
  return b;
}

Point random_point(std::mt19937_64& rng) {
  return Point(-0.3, -0.3, -0.3) +
         Eigen::Vector3d(2.2, 2.2, 1.8)
             .cwiseProduct(Eigen::Vector3d(uniform(rng), uniform(rng), uniform(rng)));
}

class Distance : public ::testing::TestWithParam<std::tuple<double, bool>> {};

TEST_P(Distance, IsALowerBoundWithinOneVoxelOfFclsDistance) {
  const auto& [res, with_obstacles] = GetParam();
  Blocks b = blocks_world(res, with_obstacles);
  ASSERT_TRUE(b.world);
  const CollisionChecker c = b.world->checker();
  const double range = c.field_stats().max_distance;
  std::mt19937_64 rng(17);
  int band = 0, beside = 0;
  for (int i = 0; i < 4000; ++i) {
    const Point p = random_point(rng);
    const double truth = fcl_distance(b.solids, p);
    const double d = c.distance(p);
    ASSERT_LE(d, truth + 1e-6) << p.transpose() << " at " << res;
    ASSERT_GE(d, std::min(truth, range) - res) << p.transpose() << " at " << res;
    if (std::abs(truth - range) < 2 * res) ++band;
    if (!c.bounds().contains(p)) ++beside;
  }
  if (range < 1.0) {  // the coarse maps' range exceeds the map
    EXPECT_GT(band, 40) << "points in the field's saturation band";
  }
  EXPECT_GT(beside, 400);
}

// Every shape of the vehicle kinds, at random poses and yaws: clearance() is a lower bound of
// FCL's distance from the shape, within one voxel of it (to the field's range) and never
// negative where FCL calls the pose free; at most 0 where it does not.
TEST_P(Distance, ClearanceIsFclsShapeDistanceWithinOneVoxel) {
  const auto& [res, with_obstacles] = GetParam();
  Blocks b = blocks_world(res, with_obstacles);
  ASSERT_TRUE(b.world);
  for (const VehicleKind kind :
       {VehicleKind::Multirotor, VehicleKind::FixedWing, VehicleKind::Ground, VehicleKind::Auv}) {
    Vehicle v = Vehicle::defaults(kind);
    v.unknown = UnknownSpace::Free;
    v.safety_margin = 0.0;
    v.shape = v.shape.type == ShapeType::Box
                  ? Shape{ShapeType::Box, 0.0, 0.0, Eigen::Vector3d(0.3, 0.5, 0.1), false}
                  : Shape{v.shape.type, v.shape.radius / 3.0, v.shape.length / 3.0, v.shape.size,
                          v.shape.vertical};
    const CollisionChecker c = b.world->checker().for_vehicle(v);
    const double range = c.field_stats().max_distance - c.shape().bounding_radius();
    std::mt19937_64 rng(23);
    int free = 0;
    for (int i = 0; i < 300; ++i) {
      const Pose pose = Pose::from_yaw(random_point(rng), 2.0 * M_PI * uniform(rng));
      const double truth = fcl_clearance(b.solids, c.shape(), pose);
      const double got = c.clearance(pose);
      const std::string at = fmt::format("{} at ({}) yaw {} at {} m", to_string(c.shape().type),
                                         fmt::join(pose.position, ", "), pose.yaw(), res);
      // FCL's GJK distances between round shapes and boxes agree to about 1e-6 m.
      ASSERT_LE(got, truth + 1e-5) << at;
      if (c.check_exact(pose) == Validity::Collision) {
        ASSERT_LE(got, 0.0) << at;
        continue;
      }
      ASSERT_GE(got, 0.0) << at;
      if (truth < range) {
        ASSERT_GE(got, truth - res) << at;
      }
      ++free;
    }
    EXPECT_GT(free, 50);
  }
}

INSTANTIATE_TEST_SUITE_P(
    Resolutions, Distance,
    ::testing::Combine(::testing::Values(0.005, 0.02, 0.1, 0.2), ::testing::Bool()),
    [](const auto& info) {
      return std::to_string(static_cast<int>(std::lround(std::get<0>(info.param) * 1000))) + "mm" +
             (std::get<1>(info.param) ? "_obstacles" : "");
    });

}  // namespace
}  // namespace manobra::world
