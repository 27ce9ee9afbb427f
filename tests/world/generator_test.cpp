// Generators: same seed gives the same bytes; the named points lie in free space.
#include <gtest/gtest.h>
#include <manobra/world/collision.h>
#include <manobra/world/generate.h>

namespace manobra::world {
namespace {

class Generator : public ::testing::TestWithParam<MapKind> {};

GeneratorOptions small(MapKind kind, std::uint64_t seed) {
  GeneratorOptions o;
  o.seed = seed;
  o.resolution = 0.4;
  if (kind == MapKind::maze) o.size = Eigen::Vector3d(20, 20, 4);
  if (kind == MapKind::urban) o.size = Eigen::Vector3d(80, 80, 30);
  return o;
}

TEST_P(Generator, SameSeedSameBytes) {
  auto a = generateMap(GetParam(), small(GetParam(), 42));
  auto b = generateMap(GetParam(), small(GetParam(), 42));
  ASSERT_TRUE(a && b);
  const std::string bytes = a->map.toBytes(MapFormat::binary);
  EXPECT_EQ(bytes, b->map.toBytes(MapFormat::binary));
  ASSERT_EQ(a->points.size(), b->points.size());
  for (std::size_t i = 0; i < a->points.size(); ++i)
    EXPECT_EQ(a->points[i].point, b->points[i].point);
  auto c = generateMap(GetParam(), small(GetParam(), 43));
  ASSERT_TRUE(c);
  EXPECT_NE(bytes, c->map.toBytes(MapFormat::binary));
}

TEST_P(Generator, KnowsFreeOccupiedAndUnknownAndPointsAreFree) {
  auto g = generateMap(GetParam(), small(GetParam(), 7));
  ASSERT_TRUE(g);
  const MapStats s = g->map.stats();
  EXPECT_GT(s.occupiedLeaves, 100U);
  EXPECT_GT(s.freeLeaves, 100U);
  EXPECT_NE(g->map.occupancy(g->points.front().point), Occupancy::occupied);
  auto world = World::create(std::make_shared<Map>(std::move(g->map)),
                             Vehicle::defaults(VehicleKind::multirotor));
  ASSERT_TRUE(world) << world.error();
  const CollisionChecker checker = world->checker();
  const Vehicle small = [] {
    Vehicle v = Vehicle::defaults(VehicleKind::multirotor);
    v.shape.radius = 0.2, v.safetyMargin = 0.0;
    return v;
  }();
  const CollisionChecker probe = checker.forVehicle(small);
  ASSERT_FALSE(g->points.empty());
  EXPECT_EQ(g->points.front().name, "home");
  for (const auto& p : g->points)
    EXPECT_EQ(probe.check(Pose{p.point, {}}), Validity::free) << p.name;
}

INSTANTIATE_TEST_SUITE_P(Kinds, Generator,
                         ::testing::Values(MapKind::tunnel, MapKind::warehouse, MapKind::forest,
                                           MapKind::urban, MapKind::cave, MapKind::maze),
                         [](const auto& info) { return std::string(toString(info.param)); });

TEST(GeneratorOptions, BadOptionsAreErrors) {
  GeneratorOptions o;
  o.resolution = 0.01;
  EXPECT_FALSE(generateMap(MapKind::tunnel, o));
  o.resolution = 0.2;
  o.size = Eigen::Vector3d(5, 50, 10);
  auto r = generateMap(MapKind::tunnel, o);
  ASSERT_FALSE(r);
  EXPECT_NE(r.error().find("outside"), std::string::npos);
  o.size = Eigen::Vector3d(1000, 1000, 100);
  o.resolution = 0.05;
  EXPECT_NE(generateMap(MapKind::forest, o).error().find("too many"), std::string::npos);
  EXPECT_EQ(parseMapKind("tunnel"), MapKind::tunnel);
  EXPECT_FALSE(parseMapKind("volcano"));
}

}  // namespace
}  // namespace manobra::world
