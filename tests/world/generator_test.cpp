// Generators: same seed gives the same bytes; the named points lie in free space.
#include <gtest/gtest.h>
#include <manobra/world/generate.h>
#include <manobra/world/world.h>

#include <array>

namespace manobra::world {
namespace {

class Generator : public ::testing::TestWithParam<MapKind> {};

GeneratorOptions small(MapKind kind, std::uint64_t seed) {
  GeneratorOptions o;
  o.seed = seed;
  o.resolution = 0.4;
  if (kind == MapKind::Maze) o.size = Eigen::Vector3d(20, 20, 4);
  if (kind == MapKind::Urban) o.size = Eigen::Vector3d(80, 80, 30);
  return o;
}

TEST_P(Generator, SameSeedSameBytes) {
  auto a = generate_map(GetParam(), small(GetParam(), 42));
  auto b = generate_map(GetParam(), small(GetParam(), 42));
  ASSERT_TRUE(a && b);
  const std::string bytes = a->map.to_bytes(MapFormat::Binary);
  EXPECT_EQ(bytes, b->map.to_bytes(MapFormat::Binary));
  ASSERT_EQ(a->points.size(), b->points.size());
  for (std::size_t i = 0; i < a->points.size(); ++i)
    EXPECT_EQ(a->points[i].point, b->points[i].point);
  auto c = generate_map(GetParam(), small(GetParam(), 43));
  ASSERT_TRUE(c);
  EXPECT_NE(bytes, c->map.to_bytes(MapFormat::Binary));
}

TEST_P(Generator, KnowsFreeOccupiedAndUnknownAndPointsAreFree) {
  auto g = generate_map(GetParam(), small(GetParam(), 7));
  ASSERT_TRUE(g);
  const MapStats s = g->map.stats();
  EXPECT_GT(s.occupied_leaves, 100U);
  EXPECT_GT(s.free_leaves, 100U);
  EXPECT_LE(s.unknown_voxels, s.total_voxels);
  EXPECT_NE(g->map.occupancy(g->points.front().point), Occupancy::Occupied);
  // Every kind of space is told apart: a sample over the bounds finds free and occupied voxels
  // (and as many unknown ones as the map's statistics count), and beyond the bounds is unknown.
  const Aabb b = g->map.bounds();
  const double step = g->map.resolution();
  const Eigen::Vector3d extent = b.max - b.min;
  const auto cells = (extent / step).array().round().cast<long>();
  std::array<std::uint64_t, 3> count{};
  for (long i = 0; i < cells.x(); ++i)
    for (long j = 0; j < cells.y(); ++j)
      for (long k = 0; k < cells.z(); ++k) {
        const Point p = b.min + step * Eigen::Vector3d(i + 0.5, j + 0.5, k + 0.5);
        ++count[static_cast<std::size_t>(g->map.occupancy(p))];
      }
  EXPECT_GT(count[static_cast<std::size_t>(Occupancy::Free)], 0U);
  EXPECT_GT(count[static_cast<std::size_t>(Occupancy::Occupied)], 0U);
  EXPECT_EQ(count[static_cast<std::size_t>(Occupancy::Unknown)], s.unknown_voxels);
  EXPECT_EQ(g->map.occupancy(b.max + Eigen::Vector3d::Constant(1.0)), Occupancy::Unknown);
  EXPECT_EQ(g->map.occupancy(b.min - Eigen::Vector3d::Constant(1.0)), Occupancy::Unknown);
  auto world = World::create(std::make_shared<Map>(std::move(g->map)),
                             Vehicle::defaults(VehicleKind::Multirotor));
  ASSERT_TRUE(world) << world.error();
  const CollisionChecker checker = world->checker();
  const Vehicle small = [] {
    Vehicle v = Vehicle::defaults(VehicleKind::Multirotor);
    v.shape.radius = 0.2, v.safety_margin = 0.0;
    return v;
  }();
  const CollisionChecker probe = checker.for_vehicle(small);
  ASSERT_FALSE(g->points.empty());
  EXPECT_EQ(g->points.front().name, "home");
  for (const auto& p : g->points)
    EXPECT_EQ(probe.check(Pose{p.point, {}}), Validity::Free) << p.name;
}

INSTANTIATE_TEST_SUITE_P(Kinds, Generator,
                         ::testing::Values(MapKind::Tunnel, MapKind::Warehouse, MapKind::Forest,
                                           MapKind::Urban, MapKind::Cave, MapKind::Maze),
                         [](const auto& info) { return std::string(to_string(info.param)); });

TEST(GeneratorOptions, BadOptionsAreErrors) {
  GeneratorOptions o;
  o.resolution = 0.01;
  EXPECT_FALSE(generate_map(MapKind::Tunnel, o));
  o.resolution = 0.2;
  o.size = Eigen::Vector3d(5, 50, 10);
  auto r = generate_map(MapKind::Tunnel, o);
  ASSERT_FALSE(r);
  EXPECT_NE(r.error().find("outside"), std::string::npos);
  o.size = Eigen::Vector3d(1000, 1000, 100);
  o.resolution = 0.05;
  EXPECT_NE(generate_map(MapKind::Forest, o).error().find("too many"), std::string::npos);
  EXPECT_EQ(parse_map_kind("tunnel"), MapKind::Tunnel);
  EXPECT_FALSE(parse_map_kind("volcano"));
}

}  // namespace
}  // namespace manobra::world
