// first_occupied_below, the column walk of a picture's top view, answers as occupancy() does
// step by step: on the shipped maps under both unknown-space policies, with dynamic obstacles,
// and for columns that start above, end below or lie outside the grid.
#include <gtest/gtest.h>
#include <manobra/world/world.h>

#include <cmath>
#include <memory>
#include <random>

#include "slowdown.h"
#include "test_maps.h"

namespace manobra::world {
namespace {

/// The reference: every step looked up on its own.
long step_by_step(const CollisionChecker& c, double x, double y, double top, long steps) {
  for (long k = 0; k < steps; ++k) {
    const Point p(x, y, top - (static_cast<double>(k) + 0.5) * c.resolution());
    if (c.occupancy(p) == Occupancy::Occupied) return k;
  }
  return -1;
}

void expect_agreement(const CollisionChecker& c, std::uint64_t seed, int columns) {
  std::mt19937_64 rng(seed);
  const Aabb b = c.bounds();
  const Eigen::Vector3d size = b.size();
  std::uniform_real_distribution<double> u(-0.1, 1.1);  // a tenth beyond every side
  std::uniform_int_distribution<long> extra(0, 8);
  int found = 0;
  for (int n = 0; n < columns; ++n) {
    const double x = b.min.x() + u(rng) * size.x(), y = b.min.y() + u(rng) * size.y();
    const double top = b.min.z() + u(rng) * size.z();
    const long steps =
        static_cast<long>(std::ceil((top - b.min.z()) / c.resolution())) + extra(rng) - 4;
    const long expected = step_by_step(c, x, y, top, steps);
    ASSERT_EQ(c.first_occupied_below(x, y, top, steps), expected)
        << "column " << n << " at (" << x << ", " << y << ") from z " << top << ", " << steps
        << " steps";
    found += expected >= 0;
  }
  EXPECT_GT(found, columns / 10);  // the columns met the map, not only free space
}

TEST(Column, AgreesWithOccupancyStepByStepOnTheShippedMaps) {
  const int columns = manobra::test::kAddressSanitizer ? 1500 : 6000;
  std::uint64_t seed = 1;
  for (const auto& file : test::shipped_maps()) {
    auto map = Map::load(file.string());
    ASSERT_TRUE(map) << map.error().text();
    auto shared = std::make_shared<Map>(std::move(*map));
    for (const UnknownSpace policy : {UnknownSpace::Occupied, UnknownSpace::Free}) {
      Vehicle v = Vehicle::defaults(VehicleKind::Multirotor);
      v.unknown = policy;
      auto world = World::create(shared, v);
      ASSERT_TRUE(world) << file << ": " << world.error();
      SCOPED_TRACE(file.filename().string());
      expect_agreement(world->checker(), seed++, columns);
    }
  }
}

TEST(Column, SeesDynamicObstacles) {
  Vehicle v = test::sphere(0.2, UnknownSpace::Free);
  auto world = World::create(std::make_shared<Map>(test::room_map(0.1)), v);
  ASSERT_TRUE(world) << world.error();
  const CollisionChecker before = world->checker();
  ASSERT_TRUE(
      world->add_obstacle(Obstacle::box(Point(4.5, 1, 1.0), Eigen::Vector3d(0.6, 0.6, 0.4))));
  ASSERT_TRUE(world->add_obstacle(Obstacle::sphere(Point(1.5, 1.5, 2.0), 0.3)));
  const CollisionChecker after = world->checker();
  // Above the box, the walk stops on its top (z 1.2) in the new snapshot, and goes on to the
  // floor in the old one.
  const double top = 2.6;
  const long steps = 26;
  const long on_box = after.first_occupied_below(4.5, 1, top, steps);
  EXPECT_EQ(on_box, step_by_step(after, 4.5, 1, top, steps));
  EXPECT_NEAR(top - (on_box + 0.5) * 0.1, 1.2, 0.1);  // its top, to a voxel
  EXPECT_GT(before.first_occupied_below(4.5, 1, top, steps), on_box);
  expect_agreement(after, 99, manobra::test::kAddressSanitizer ? 1000 : 4000);
}

}  // namespace
}  // namespace manobra::world
