// Dynamic obstacles: poses become blocked and free again; readers keep consistent snapshots.
#include <gtest/gtest.h>
#include <manobra/world/world.h>

#include <atomic>
#include <chrono>
#include <thread>

#include "test_maps.h"

namespace manobra::world {
namespace {

Vehicle drone() {
  Vehicle v = Vehicle::defaults(VehicleKind::Multirotor);
  v.shape.radius = 0.25;
  v.safety_margin = 0.05;
  return v;
}

World make_world() {
  auto w = World::create(std::make_shared<Map>(test::room_map()), drone());
  EXPECT_TRUE(w) << w.error();
  return std::move(*w);
}

TEST(Dynamic, PosesBesideABoxAreDecidedByTheBoxNotItsVoxels) {
  // A box with its faces on voxel faces: the field holds every voxel it touches, a voxel beyond
  // each face. A sphere's pose clear of the box by FCL is free by the fast checks too, and a
  // segment through such poses with it.
  World world = make_world();
  const Point centre(1.5, 1.0, 1.0);
  const Eigen::Vector3d half(0.2, 0.2, 0.2);
  ASSERT_TRUE(world.add_obstacle(Obstacle::box(centre, 2.0 * half)));
  const CollisionChecker c = world.checker();
  const double r = c.shape().bounding_radius();
  int free = 0;
  for (double dx = -0.6; dx <= 0.6; dx += 0.013) {
    for (double dy = -0.6; dy <= 0.6; dy += 0.017) {
      const Point p = centre + Eigen::Vector3d(dx, dy, 0.07);
      const double gap = (Eigen::Vector3d(dx, dy, 0.07).cwiseAbs() - half).cwiseMax(0.0).norm();
      if (gap < r + 1e-3 || gap > r + 0.15) continue;
      const Pose q = Pose::at(p.x(), p.y(), p.z());
      if (c.check_exact(q) != Validity::Free) continue;  // the room's wall
      EXPECT_EQ(c.check(q), Validity::Free) << p.transpose();
      EXPECT_EQ(c.check_segment(q, q).validity, Validity::Free) << p.transpose();
      ++free;
    }
  }
  EXPECT_GT(free, 100);
}

TEST(Dynamic, BoxBlocksThenFreesAPose) {
  World world = make_world();
  const Pose p = Pose::at(1.5, 1.0, 1.0);
  const CollisionChecker before = world.checker();
  ASSERT_EQ(before.check(p), Validity::Free);
  auto id = world.add_obstacle(Obstacle::box(Point(1.5, 1.0, 1.0), Eigen::Vector3d(0.4, 0.4, 0.4)));
  ASSERT_TRUE(id) << id.error();
  const CollisionChecker during = world.checker();
  EXPECT_EQ(during.check(p), Validity::Collision);
  EXPECT_EQ(during.check_exact(p), Validity::Collision);
  // 0.06 m above the box's top (z = 1.2): free, decided by FCL in the band.
  EXPECT_EQ(during.check_exact(Pose::at(1.5, 1.0, 1.56)), Validity::Free);
  EXPECT_EQ(during.check(Pose::at(1.5, 1.0, 1.56)), Validity::Free);
  EXPECT_EQ(during.check_segment(Pose::at(0.7, 1, 1), Pose::at(2.3, 1, 1)).validity,
            Validity::Collision);
  EXPECT_EQ(during.distance(Point(1.5, 1, 1)), 0.0);
  EXPECT_EQ(before.check(p), Validity::Free);  // an old snapshot does not change
  ASSERT_TRUE(world.remove_obstacle(*id));
  const CollisionChecker after = world.checker();
  EXPECT_EQ(after.check(p), Validity::Free);
  EXPECT_EQ(after.check_segment(Pose::at(0.7, 1, 1), Pose::at(2.3, 1, 1)).validity, Validity::Free);
  EXPECT_EQ(after.obstacle_count(), 0U);
}

TEST(Dynamic, RemovingRestoresTheFieldExactly) {
  World world = make_world();
  const CollisionChecker original = world.checker();
  auto a = world.add_obstacle(Obstacle::sphere(Point(4.5, 2.0, 1.4), 0.5));
  auto b = world.add_obstacle(Obstacle::box(Point(1.2, 3.0, 1.0), Eigen::Vector3d(0.8, 0.6, 1.5)));
  ASSERT_TRUE(a && b);
  const CollisionChecker both = world.checker();
  ASSERT_TRUE(world.remove_obstacle(*a));
  ASSERT_TRUE(world.remove_obstacle(*b));
  const CollisionChecker restored = world.checker();
  int changed = 0;
  for (double x = 0.05; x < 6; x += 0.1)
    for (double y = 0.05; y < 4; y += 0.1)
      for (double z = 0.05; z < 3; z += 0.1) {
        const Point p(x, y, z);
        ASSERT_EQ(restored.distance_bound(p), original.distance_bound(p)) << p.transpose();
        ASSERT_EQ(restored.distance(p), original.distance(p)) << p.transpose();
        EXPECT_LE(both.distance_bound(p), original.distance_bound(p));
        if (both.distance_bound(p) < original.distance_bound(p)) ++changed;
        // Near the sphere neither distance overstates the distance to it.
        const double to_sphere = std::max(0.0, (p - Point(4.5, 2.0, 1.4)).norm() - 0.5);
        EXPECT_LE(both.distance_bound(p), to_sphere + 1e-9);
        EXPECT_LE(both.distance(p), to_sphere + 1e-9);
      }
  EXPECT_GT(changed, 100);
}

TEST(Dynamic, Errors) {
  World world = make_world();
  EXPECT_NE(world.add_obstacle(Obstacle::box(Point(10, 1, 1), Eigen::Vector3d::Ones()))
                .error()
                .find("leaves the map"),
            std::string::npos);
  EXPECT_FALSE(world.add_obstacle(Obstacle::box(Point(1, 1, 1), Eigen::Vector3d(0, 1, 1))));
  EXPECT_FALSE(world.add_obstacle(Obstacle::sphere(Point(1, 1, 1), -1)));
  EXPECT_FALSE(world.add_obstacle(Obstacle::sphere(Point(std::nan(""), 1, 1), 0.2)));
  EXPECT_EQ(world.remove_obstacle(99).error(), "no obstacle with id 99");
}

TEST(Dynamic, ReadersOnOtherThreadsSeeConsistentSnapshots) {
  World world = make_world();
  const Pose p = Pose::at(4.5, 1.0, 1.5);
  std::atomic<bool> stop{false};
  std::atomic<int> inconsistent{0}, seen_blocked{0}, seen_clear{0};
  std::vector<std::thread> readers;
  for (int t = 0; t < 2; ++t)
    readers.emplace_back([&] {
      while (!stop.load()) {
        const CollisionChecker c = world.checker();
        const bool blocked = c.obstacle_count() > 0;
        ++(blocked ? seen_blocked : seen_clear);
        if ((c.check(p) == Validity::Collision) != blocked) ++inconsistent;
        if ((c.check_segment(Pose::at(4.5, 0.6, 1.5), Pose::at(4.5, 3.4, 1.5)).validity ==
             Validity::Collision) != blocked)
          ++inconsistent;
      }
    });
  // Each state stays until a reader has seen it (a guard against hanging, not a timing claim),
  // so the readers are checked in both: with the obstacle and without it.
  const auto until_seen = [&](std::atomic<int>& counter) {
    const int before = counter.load();
    const auto give_up = std::chrono::steady_clock::now() + std::chrono::seconds(60);
    while (counter.load() <= before + 2 && std::chrono::steady_clock::now() < give_up)
      std::this_thread::yield();
  };
  int rounds = 0;
  for (int i = 0; i < 40; ++i, ++rounds) {
    auto id = world.add_obstacle(Obstacle::sphere(p.position, 0.3));
    ASSERT_TRUE(id);
    until_seen(seen_blocked);
    ASSERT_TRUE(world.remove_obstacle(*id));
    until_seen(seen_clear);
  }
  stop = true;
  for (auto& r : readers) r.join();
  EXPECT_EQ(inconsistent.load(), 0);
  EXPECT_GE(seen_blocked.load(), 3 * rounds);
  EXPECT_GE(seen_clear.load(), 3 * rounds);
}

}  // namespace
}  // namespace manobra::world
