// distance() against fcl::distance: a true lower bound, within two voxels inside the grid, on
// random (off-centre) points in and beside maps at 1 cm to 20 cm, the field's saturation band
// included, with and without dynamic obstacles.
#include <fcl/geometry/shape/box.h>
#include <fcl/geometry/shape/sphere.h>
#include <fcl/narrowphase/distance.h>
#include <gtest/gtest.h>
#include <manobra/world/world.h>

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

// FCL's distance from `p` to the nearest solid (a sphere of 1 µm, its radius added back).
double fcl_distance(const std::vector<Solid>& solids, const Point& p) {
  constexpr double kDot = 1e-6;
  fcl::Transform3d at = fcl::Transform3d::Identity();
  at.translation() = p;
  fcl::CollisionObjectd dot(std::make_shared<fcl::Sphered>(kDot), at);
  double best = INFINITY;
  for (const auto& s : solids) {
    fcl::Transform3d tf = fcl::Transform3d::Identity();
    tf.translation() = s.center;
    fcl::CollisionObjectd object(s.geometry, tf);
    fcl::DistanceRequestd request;
    fcl::DistanceResultd result;
    fcl::distance(&dot, &object, request, result);
    best = std::min(best, std::max(0.0, result.min_distance + kDot));
  }
  return best;
}

class Distance : public ::testing::TestWithParam<std::tuple<double, bool>> {};

TEST_P(Distance, IsALowerBoundOfFclsDistance) {
  const auto& [res, with_obstacles] = GetParam();
  Vehicle v = Vehicle::defaults(VehicleKind::Multirotor);
  v.unknown = UnknownSpace::Free;
  auto world = World::create(std::make_shared<Map>(test::blocks_map(res)), v);
  ASSERT_TRUE(world) << world.error();
  // The three blocks of test::blocks_map().
  std::vector<Solid> solids{box(Point(0.6, 0.6, 0.0), Point(0.8, 0.8, 1.2)),
                            box(Point(0.0, 1.2, 0.4), Point(0.4, 1.6, 0.6)),
                            box(Point(1.2, 0.0, 0.8), Point(1.6, 0.6, 1.2))};
  if (with_obstacles) {
    ASSERT_TRUE(world->add_obstacle(Obstacle::sphere(Point(1.25, 1.25, 0.3), 0.13)));
    ASSERT_TRUE(world->add_obstacle(
        Obstacle::box(Point(0.31, 0.27, 1.0), Eigen::Vector3d(0.17, 0.23, 0.11))));
    solids.push_back({std::make_shared<fcl::Sphered>(0.13), Point(1.25, 1.25, 0.3)});
    solids.push_back(box(Point(0.31 - 0.085, 0.27 - 0.115, 1.0 - 0.055),
                         Point(0.31 + 0.085, 0.27 + 0.115, 1.0 + 0.055)));
  }
  const CollisionChecker c = world->checker();
  const double range = c.field_stats().max_distance;
  const Aabb grid = c.bounds();
  std::mt19937_64 rng(17);
  int band = 0, beside = 0;
  for (int i = 0; i < 4000; ++i) {
    const Point p = Point(-0.3, -0.3, -0.3) +
                    Eigen::Vector3d(2.2, 2.2, 1.8)
                        .cwiseProduct(Eigen::Vector3d(uniform(rng), uniform(rng), uniform(rng)));
    const double truth = fcl_distance(solids, p);
    const double d = c.distance(p);
    ASSERT_LE(d, truth + 1e-6) << p.transpose() << " at " << res;
    // Inside the grid: the own cell's value less the offset from its centre (1/8 voxel of
    // rounding plus at most twice the half diagonal below the truth), and the obstacles'
    // conservative rasterisation (every voxel they touch) up to a voxel's diagonal more.
    const double slack = (with_obstacles ? 2.0 + std::sqrt(3.0) : 2.0) * res;
    if (grid.contains(p)) {
      ASSERT_GE(d, std::min(truth, range) - slack) << p.transpose() << " at " << res;
    }
    if (std::abs(truth - range) < 2 * res) ++band;
    if (!grid.contains(p)) ++beside;
  }
  if (range < 1.0) {  // the coarse maps' range exceeds the map
    EXPECT_GT(band, 40) << "points in the field's saturation band";
  }
  EXPECT_GT(beside, 400);
}

INSTANTIATE_TEST_SUITE_P(
    Resolutions, Distance,
    ::testing::Combine(::testing::Values(0.01, 0.02, 0.1, 0.2), ::testing::Bool()),
    [](const auto& info) {
      return std::to_string(static_cast<int>(std::lround(std::get<0>(info.param) * 1000))) + "mm" +
             (std::get<1>(info.param) ? "_obstacles" : "");
    });

}  // namespace
}  // namespace manobra::world
