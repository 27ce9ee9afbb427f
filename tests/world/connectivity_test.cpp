// Free-space connectivity on maps built in code: sealed rooms, a door, no room at all.
#include <gtest/gtest.h>
#include <manobra/world/connectivity.h>
#include <manobra/world/world.h>

#include "test_maps.h"

namespace manobra::world {
namespace {

using test::sphere;

/// Two 3 x 4 x 3 m rooms side by side, split by a 0.2 m wall at x = 3 with, when `door` > 0, a
/// door of that width (and 2 m high) in it; free inside, walls occupied.
Map two_rooms(double door) {
  Map map(0.1);
  map.set_box(Aabb{Point(0, 0, 0), Point(6.2, 4, 3)}, Occupancy::Occupied);
  map.set_box(Aabb{Point(0.1, 0.1, 0.1), Point(2.9, 3.9, 2.9)}, Occupancy::Free);
  map.set_box(Aabb{Point(3.3, 0.1, 0.1), Point(6.1, 3.9, 2.9)}, Occupancy::Free);
  if (door > 0)
    map.set_box(Aabb{Point(2.9, 2 - door / 2, 0.1), Point(3.3, 2 + door / 2, 2.1)},
                Occupancy::Free);
  map.prune();
  return map;
}

Connectivity of(Map map, const Vehicle& v, std::uint64_t max_points = kMaxConnectivityPoints) {
  auto shared = std::make_shared<Map>(std::move(map));
  auto w = World::create(shared, v);
  EXPECT_TRUE(w) << w.error();
  return free_connectivity(w->checker(), max_points);
}

TEST(Connectivity, SealedRoomsAreTwoComponents) {
  const Connectivity c = of(two_rooms(0), sphere(0.3));
  EXPECT_EQ(c.components, 2u);
  EXPECT_TRUE(c.fine);
  EXPECT_DOUBLE_EQ(c.step, 0.1);
  EXPECT_EQ(c.checked, std::uint64_t(c.points.x()) * c.points.y() * c.points.z());
  // Each room leaves (2.8 - 0.6) m of centres per side in x: the largest is one room's.
  EXPECT_LT(c.largest_extent.size().x(), 2.8);
  EXPECT_GT(c.largest, 0u);
  EXPECT_LT(c.largest, c.free);
}

TEST(Connectivity, ADoorWiderThanTheVehicleJoinsThem) {
  const Connectivity c = of(two_rooms(1.0), sphere(0.3));
  EXPECT_EQ(c.components, 1u);
  EXPECT_EQ(c.largest, c.free);
  EXPECT_GT(c.largest_extent.size().x(), 5.0);
}

TEST(Connectivity, ADoorNarrowerThanTheVehicleDoesNot) {
  // 0.4 m of door for a 0.6 m wide vehicle: the rooms stay apart.
  const Connectivity c = of(two_rooms(0.4), sphere(0.3));
  EXPECT_EQ(c.components, 2u);
}

TEST(Connectivity, AVehicleThatFitsNowhereHasNoComponent) {
  const Connectivity c = of(two_rooms(1.0), sphere(2.0));
  EXPECT_EQ(c.free, 0u);
  EXPECT_EQ(c.components, 0u);
  EXPECT_EQ(c.largest, 0u);
  EXPECT_TRUE(c.largest_extent.empty());
}

TEST(Connectivity, TheCapMakesTheLatticeCoarserBeforeTheWalk) {
  const Connectivity fine = of(two_rooms(1.0), sphere(0.3));
  const Connectivity coarse = of(two_rooms(1.0), sphere(0.3), fine.checked / 100);
  EXPECT_LE(coarse.checked, fine.checked / 100);
  EXPECT_GT(coarse.step, 0.1);
  EXPECT_NEAR(coarse.step / 0.1, std::round(coarse.step / 0.1), 1e-9);  // whole voxels
  EXPECT_FALSE(coarse.fine);  // 0.3 m radius, step above it
  EXPECT_GE(coarse.components, 1u);
}

}  // namespace
}  // namespace manobra::world
