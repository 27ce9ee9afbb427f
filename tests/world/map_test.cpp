// Loading the shipped and the shared maps; saving and reading back; queries.
#include <gtest/gtest.h>
#include <manobra/world/leaves.h>
#include <manobra/world/map.h>

#include "temp_dir.h"
#include "test_maps.h"

namespace manobra::world {
namespace {

void expect_sane(const Map& map, const std::string& name) {
  const MapStats s = map.stats();
  EXPECT_GT(s.resolution, 0.0) << name;
  EXPECT_FALSE(s.bounds.empty()) << name;
  EXPECT_GT(s.occupied_leaves, 0U) << name;
  EXPECT_GT(s.nodes, s.occupied_leaves) << name;
  EXPECT_GT(s.memory_bytes, 0U) << name;
  EXPECT_LE(s.unknown_voxels, s.total_voxels) << name;
}

TEST(Map, LoadsEveryShippedMap) {
  const auto maps = test::shipped_maps();
  ASSERT_GE(maps.size(), 5U);
  for (const auto& path : maps) {
    auto map = Map::load(path);
    ASSERT_TRUE(map) << map.error().text();
    expect_sane(*map, path.string());
    EXPECT_LT(std::filesystem::file_size(path), 5U * 1024 * 1024) << path;
  }
}

class SharedMap : public ::testing::TestWithParam<std::string> {};

TEST_P(SharedMap, Loads) {
  const auto path = test::shared_maps_dir() / (GetParam() + ".bt");
  if (!std::filesystem::exists(path)) GTEST_SKIP() << "shared map not present: " << path;
  auto map = Map::load(path);
  ASSERT_TRUE(map) << map.error().text();
  expect_sane(*map, GetParam());
  // Reading back what we write gives the same tree.
  const std::string bytes = map->to_bytes(MapFormat::Binary);
  auto again = Map::from_bytes(bytes, "again");
  ASSERT_TRUE(again) << again.error().text();
  EXPECT_EQ(again->to_bytes(MapFormat::Binary), bytes);
}

INSTANTIATE_TEST_SUITE_P(Real, SharedMap, ::testing::ValuesIn(test::shared_map_names()));

TEST(Map, Geb079MatchesItsSource) {
  const auto path = test::shared_maps_dir() / "geb079.bt";
  if (!std::filesystem::exists(path)) GTEST_SKIP() << "shared map not present: " << path;
  auto map = Map::load(path);
  ASSERT_TRUE(map);
  EXPECT_NEAR(map->resolution(), 0.08, 1e-9);
  const Eigen::Vector3d size = map->bounds().size();
  EXPECT_NEAR(size.x(), 39.0, 1.0);
  EXPECT_NEAR(size.y(), 15.0, 1.0);
}

TEST(Map, RoundTripsBothFormats) {
  const Map room = test::room_map();
  const manobra::test::TempDir dir("map");
  for (const char* ext : {".bt", ".ot"}) {
    const auto path = dir / (std::string("room") + ext);
    ASSERT_TRUE(room.save(path));
    auto back = Map::load(path);
    ASSERT_TRUE(back) << back.error().text();
    EXPECT_EQ(back->to_bytes(MapFormat::Binary), room.to_bytes(MapFormat::Binary)) << ext;
  }
  EXPECT_FALSE(room.save("/nonexistent/dir/x.bt"));
}

TEST(Map, StatsAndOccupancy) {
  const Map room = test::room_map();
  const MapStats s = room.stats();
  EXPECT_NEAR(s.bounds.min.x(), 0.0, 1e-9);
  EXPECT_NEAR(s.bounds.max.x(), 6.0, 1e-9);
  EXPECT_NEAR(s.bounds.max.z(), 3.0, 1e-9);
  EXPECT_EQ(s.unknown_voxels, 0U);
  EXPECT_EQ(s.total_voxels, 60U * 40U * 30U);
  EXPECT_EQ(room.occupancy(Point(1, 1, 1)), Occupancy::Free);
  EXPECT_EQ(room.occupancy(Point(3, 2, 1)), Occupancy::Occupied);
  EXPECT_EQ(room.occupancy(Point(0.05, 1, 1)), Occupancy::Occupied);
  EXPECT_EQ(room.occupancy(Point(-1, 1, 1)), Occupancy::Unknown);
}

TEST(Map, CastRayStopsAtThePillarAndHonoursUnknown) {
  const Map room = test::room_map();
  const RayHit hit =
      room.cast_ray(Point(1, 2, 1), Eigen::Vector3d::UnitX(), 10.0, UnknownSpace::Occupied);
  ASSERT_TRUE(hit.hit);
  // OctoMap keeps voxel coordinates in float: exact to about 1e-7 m here, whatever the compiler.
  constexpr double kFloat = 1e-6;
  EXPECT_NEAR(hit.point.x(), 2.85, kFloat);
  EXPECT_NEAR(hit.distance, 1.85, kFloat);
  Map open(0.1);
  open.set_box(Aabb{Point(0, 0, 0), Point(2, 1, 1)}, Occupancy::Free);
  open.prune();
  const RayHit into_unknown =
      open.cast_ray(Point(0.5, 0.5, 0.5), Eigen::Vector3d::UnitX(), 5.0, UnknownSpace::Occupied);
  EXPECT_TRUE(into_unknown.hit);
  EXPECT_NEAR(into_unknown.point.x(), 2.05, kFloat);
  EXPECT_FALSE(
      open.cast_ray(Point(0.5, 0.5, 0.5), Eigen::Vector3d::UnitX(), 5.0, UnknownSpace::Free).hit);
  EXPECT_FALSE(
      open.cast_ray(Point(0.5, 0.5, 0.5), Eigen::Vector3d::Zero(), 5.0, UnknownSpace::Free).hit);
}

TEST(Map, OccupiedCubesCoverTheOccupiedLeavesAtEveryDepth) {
  const Map room = test::room_map();
  const MapStats s = room.stats();
  const auto full = occupied_cubes(room, s.depth);
  ASSERT_EQ(full.size(), s.occupied_leaves);
  double volume = 0;
  for (const Cube& c : full) {
    EXPECT_EQ(room.occupancy(c.centre), Occupancy::Occupied);
    EXPECT_GE(c.size, s.resolution - 1e-9);
    volume += c.size * c.size * c.size;
  }
  // Coarser: fewer, bigger cubes that still cover every occupied voxel.
  const auto coarse = occupied_cubes(room, s.depth - 3);
  EXPECT_LT(coarse.size(), full.size());
  double coarse_volume = 0;
  for (const Cube& c : coarse) {
    EXPECT_GE(c.size, 8 * s.resolution - 1e-9);
    coarse_volume += c.size * c.size * c.size;
  }
  EXPECT_GE(coarse_volume, volume);
  EXPECT_EQ(occupied_cubes(room, 0).size(), occupied_cubes(room, 1).size());  // clamped
  EXPECT_EQ(occupied_cubes(room, 99).size(), full.size());
}

}  // namespace
}  // namespace manobra::world
