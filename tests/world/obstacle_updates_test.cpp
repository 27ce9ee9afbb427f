// Obstacle updates are incremental: each costs its own obstacle's footprint, whatever came
// before, and the field they leave is the one a whole-grid recompute gives.
#include <gtest/gtest.h>
#include <manobra/world/world.h>

#include <random>

#include "test_maps.h"

namespace manobra::world {
namespace {

double uniform(std::mt19937_64& rng) {
  return static_cast<double>(rng() >> 11) * 0x1.0p-53;
}

std::shared_ptr<const Map> warehouse() {
  static const std::shared_ptr<const Map> map = [] {
    auto m = Map::load(test::source_dir() / "maps" / "warehouse.bt");
    EXPECT_TRUE(m) << m.error().text();
    return std::make_shared<const Map>(std::move(*m));
  }();
  return map;
}

World make_world() {
  auto w = World::create(warehouse(), Vehicle::defaults(VehicleKind::Multirotor));
  EXPECT_TRUE(w) << w.error();
  return std::move(*w);
}

// Boxes of one size at seeded places well inside the bounds.
std::vector<Obstacle> boxes(const Aabb& b, int count, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::vector<Obstacle> out;
  const Eigen::Vector3d size(0.4, 0.6, 0.5);
  const Eigen::Vector3d lo = b.min.array() + 1.0, span = b.size().array() - 2.0;
  for (int i = 0; i < count; ++i)
    out.push_back(Obstacle::box(
        lo + span.cwiseProduct(Eigen::Vector3d(uniform(rng), uniform(rng), uniform(rng))), size));
  return out;
}

TEST(ObstacleUpdates, WorkDoesNotGrowWithTheObstaclesBefore) {
  World world = make_world();
  const auto list = boxes(world.checker().bounds(), 120, 3);
  std::vector<FieldStats> after;
  for (const auto& o : list) {
    ASSERT_TRUE(world.add_obstacle(o));
    after.push_back(world.checker().field_stats());
  }
  const FieldStats& first = after[59];
  const FieldStats& all = after.back();
  ASSERT_GT(first.updated_cells, 0U);
  // The second sixty cost what the first sixty did (same sizes, other places), within the
  // variation of how much of each window the bounds cut off.
  const auto second_cells = all.updated_cells - first.updated_cells;
  const auto second_tests = all.obstacle_tests - first.obstacle_tests;
  EXPECT_LT(static_cast<double>(second_cells), 1.3 * static_cast<double>(first.updated_cells));
  EXPECT_LT(static_cast<double>(second_tests), 1.3 * static_cast<double>(first.obstacle_tests));
  // At most one obstacle test per recomputed cell: never one per earlier obstacle.
  EXPECT_LE(all.obstacle_tests, all.updated_cells);
  // Removal costs the same footprint.
  auto id = world.add_obstacle(list.front());
  ASSERT_TRUE(id);
  const FieldStats before_remove = world.checker().field_stats();
  ASSERT_TRUE(world.remove_obstacle(*id));
  const FieldStats removed = world.checker().field_stats();
  EXPECT_LE(removed.obstacle_tests - before_remove.obstacle_tests,
            removed.updated_cells - before_remove.updated_cells);
}

TEST(ObstacleUpdates, IncrementalFieldEqualsAWholeGridRecompute) {
  World world = make_world();
  const Aabb b = world.checker().bounds();
  auto list = boxes(b, 60, 5);
  list.push_back(Obstacle::sphere(b.center(), 0.7));
  std::vector<ObstacleId> ids;
  for (const auto& o : list) {
    auto id = world.add_obstacle(o);
    ASSERT_TRUE(id);
    ids.push_back(*id);
  }
  for (std::size_t i = 0; i < ids.size(); i += 3) ASSERT_TRUE(world.remove_obstacle(ids[i]));
  // Two overlapping boxes in one place, one of them removed: the other still holds its cells.
  ASSERT_TRUE(world.add_obstacle(list[1]));
  const CollisionChecker incremental = world.checker();
  // A box over nearly the whole bounds recomputes the whole grid, adding and removing it.
  const Eigen::Vector3d inset = Eigen::Vector3d::Constant(0.05);
  auto all = world.add_obstacle(Obstacle::box(b.center(), b.size() - 2.0 * inset));
  ASSERT_TRUE(all) << all.error();
  ASSERT_TRUE(world.remove_obstacle(*all));
  const CollisionChecker whole = world.checker();
  ASSERT_GE(whole.field_stats().updated_cells - incremental.field_stats().updated_cells,
            2U * static_cast<std::uint64_t>(whole.field_stats().cells.prod()) * 9 / 10);
  std::mt19937_64 rng(11);
  const Vehicle v = Vehicle::defaults(VehicleKind::Multirotor);
  int near = 0;
  for (int i = 0; i < 200000; ++i) {
    const Point p =
        b.min + b.size().cwiseProduct(Eigen::Vector3d(uniform(rng), uniform(rng), uniform(rng)));
    ASSERT_EQ(incremental.distance(p), whole.distance(p)) << p.transpose();
    const Pose pose = Pose::from_yaw(p, uniform(rng) * 6.28);
    ASSERT_EQ(incremental.check(pose), whole.check(pose)) << p.transpose();
    if (incremental.distance(p) < v.collision_shape().bounding_radius()) ++near;
  }
  EXPECT_GT(near, 20000);  // the comparison reaches the obstacles' neighbourhoods
}

}  // namespace
}  // namespace manobra::world
