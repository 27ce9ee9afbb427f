// Collision checking on small maps where the answers are known by construction.
#include <gtest/gtest.h>
#include <manobra/world/collision.h>

#include "test_maps.h"

namespace manobra::world {
namespace {

Vehicle sphere(double r, UnknownSpace unknown = UnknownSpace::occupied) {
  Vehicle v = Vehicle::defaults(VehicleKind::multirotor);
  v.shape = Shape::sphere(r);
  v.safetyMargin = 0.0;
  v.unknown = unknown;
  return v;
}

World make(Map map, const Vehicle& v) {
  auto w = World::create(std::make_shared<Map>(std::move(map)), v);
  EXPECT_TRUE(w) << w.error();
  return std::move(*w);
}

void expectBoth(const CollisionChecker& c, const Pose& p, Validity want) {
  EXPECT_EQ(c.check(p), want) << p.position.transpose();
  EXPECT_EQ(c.checkExact(p), want) << p.position.transpose();
}

TEST(Collision, SphereInARoomWithAPillar) {
  const World world = make(test::roomMap(), sphere(0.3));
  const CollisionChecker c = world.checker();
  expectBoth(c, Pose::at(1, 1, 1), Validity::free);
  expectBoth(c, Pose::at(3, 2, 1), Validity::collision);
  expectBoth(c, Pose::at(2.6, 2, 1), Validity::collision);
  expectBoth(c, Pose::at(2.45, 2, 1), Validity::free);
  expectBoth(c, Pose::at(0.4, 1, 1), Validity::collision);  // wall at 0.2
  CheckCounters n;
  c.check(Pose::at(1, 1, 1), &n);
  c.check(Pose::at(3, 2, 1), &n);
  c.check(Pose::at(2.45, 2, 1), &n);
  EXPECT_EQ(n.checks, 3U);
  EXPECT_EQ(n.fastFree, 1U);
  EXPECT_EQ(n.fastCollision, 1U);
  EXPECT_EQ(n.voxel, 1U);  // in the field's band, decided by the surface-voxel test
  EXPECT_EQ(n.exact, 0U);
}

TEST(Collision, OrientationMatters) {
  Vehicle v = sphere(0.1);
  v.shape = Shape::box(Eigen::Vector3d(1.0, 0.2, 0.2));
  const World world = make(test::roomMap(), v);
  const CollisionChecker c = world.checker();
  expectBoth(c, Pose::at(2.5, 2, 1, 0.0), Validity::collision);
  expectBoth(c, Pose::at(2.5, 2, 1, M_PI / 2), Validity::free);
  Vehicle cap = sphere(0.1);
  cap.shape = Shape::capsule(0.1, 0.6, false);  // along body x
  const CollisionChecker k = world.checker().forVehicle(cap);
  expectBoth(k, Pose::at(2.35, 2, 1, 0.0), Validity::free);
  expectBoth(k, Pose::at(2.45, 2, 1, 0.0), Validity::collision);
  expectBoth(k, Pose::at(2.45, 2, 1, M_PI / 2), Validity::free);
}

Map openBox() {
  Map m(0.1);
  // Free space around a 0.4 m hole nobody saw at (2, 1, 1).
  m.setBox(Aabb{Point(0, 0, 0), Point(1.8, 2, 2)}, Occupancy::free);
  m.setBox(Aabb{Point(2.2, 0, 0), Point(4, 2, 2)}, Occupancy::free);
  m.setBox(Aabb{Point(1.8, 0, 0), Point(2.2, 0.8, 2)}, Occupancy::free);
  m.setBox(Aabb{Point(1.8, 1.2, 0), Point(2.2, 2, 2)}, Occupancy::free);
  m.setBox(Aabb{Point(1.8, 0.8, 0), Point(2.2, 1.2, 0.8)}, Occupancy::free);
  m.setBox(Aabb{Point(1.8, 0.8, 1.2), Point(2.2, 1.2, 2)}, Occupancy::free);
  m.prune();
  return m;
}

TEST(Collision, UnknownSpacePolicyIsHonouredByBothPaths) {
  const World occupied = make(openBox(), sphere(0.3, UnknownSpace::occupied));
  const World free = make(openBox(), sphere(0.3, UnknownSpace::free));
  const CollisionChecker o = occupied.checker(), f = free.checker();
  expectBoth(o, Pose::at(1, 1, 1), Validity::free);
  expectBoth(o, Pose::at(1.6, 1, 1), Validity::collision);  // touches the unknown hole
  expectBoth(f, Pose::at(1.6, 1, 1), Validity::free);
  expectBoth(o, Pose::at(3.85, 1, 1), Validity::collision);  // pokes out of the known bounds
  expectBoth(f, Pose::at(3.85, 1, 1), Validity::free);
  expectBoth(o, Pose::at(10, 1, 1), Validity::collision);  // far outside the map
  expectBoth(f, Pose::at(10, 1, 1), Validity::free);
  EXPECT_EQ(o.occupancy(Point(2, 1, 1)), Occupancy::occupied);
  EXPECT_EQ(f.occupancy(Point(2, 1, 1)), Occupancy::free);
  EXPECT_TRUE(o.castRay(Point(0.5, 1, 1), Eigen::Vector3d::UnitX(), 0).hit);
  EXPECT_FALSE(f.castRay(Point(0.5, 1, 1), Eigen::Vector3d::UnitX(), 0).hit);
}

TEST(Collision, NonFinitePoseIsACollision) {
  const World world = make(test::roomMap(), sphere(0.3, UnknownSpace::free));
  const double nan = std::nan("");
  EXPECT_EQ(world.checker().check(Pose::at(nan, 1, 1)), Validity::collision);
  EXPECT_EQ(world.checker().checkExact(Pose::at(nan, 1, 1)), Validity::collision);
}

TEST(Collision, SegmentsAdvanceByClearance) {
  const World world = make(test::roomMap(), sphere(0.3));
  const CollisionChecker c = world.checker();
  CheckCounters n;
  const SegmentResult ok = c.checkSegment(Pose::at(1, 1, 1), Pose::at(5, 1, 1), &n);
  EXPECT_EQ(ok.validity, Validity::free);
  EXPECT_DOUBLE_EQ(ok.lastFree, 1.0);
  const SegmentResult exact = c.checkSegmentExact(Pose::at(1, 1, 1), Pose::at(5, 1, 1));
  EXPECT_EQ(exact.validity, Validity::free);
  EXPECT_LT(ok.poses * 4, exact.poses);
  const SegmentResult blocked = c.checkSegment(Pose::at(1, 2, 1), Pose::at(5, 2, 1));
  EXPECT_EQ(blocked.validity, Validity::collision);
  EXPECT_GT(blocked.lastFree, 0.3);
  EXPECT_LT(blocked.lastFree, (2.5 - 1.0) / 4.0 + 0.01);
  EXPECT_EQ(c.checkSegmentExact(Pose::at(1, 2, 1), Pose::at(5, 2, 1)).validity,
            Validity::collision);
  // A turn on the spot next to the pillar with a long box sweeps into it.
  Vehicle v = sphere(0.1);
  v.shape = Shape::box(Eigen::Vector3d(1.0, 0.2, 0.2));
  const CollisionChecker b = c.forVehicle(v);
  EXPECT_EQ(b.check(Pose::at(2.5, 2, 1, M_PI / 2)), Validity::free);
  EXPECT_EQ(b.check(Pose::at(2.5, 2, 1, M_PI)), Validity::collision);
  EXPECT_EQ(
      b.checkSegment(Pose::at(2.5, 2, 1, M_PI / 2), Pose::at(2.5, 2, 1, M_PI * 0.99)).validity,
      Validity::collision);
  // Zero-length segment is a pose check.
  EXPECT_EQ(c.checkSegment(Pose::at(1, 1, 1), Pose::at(1, 1, 1)).validity, Validity::free);
}

TEST(Collision, DistanceIsALowerBound) {
  const World world = make(test::roomMap(), sphere(0.3));
  const CollisionChecker c = world.checker();
  // Pillar face at x = 2.8; walls 0.2 thick.
  for (double x = 0.3; x < 2.8; x += 0.05) {
    const double truth = std::min({2.8 - x, x - 0.2, 1.3});
    const double d = c.distance(Point(x, 2, 1.5));
    EXPECT_LE(d, truth + 1e-9) << x;
    EXPECT_GE(d, std::min(truth, c.fieldStats().maxDistance) - 2.0 * std::sqrt(3.0) * 0.1 - 0.0125)
        << x;
  }
  EXPECT_EQ(c.distance(Point(3, 2, 1)), 0.0);
  EXPECT_NEAR(c.clearance(Pose::at(1, 1, 1)), c.distance(Point(1, 1, 1)) - 0.3, 1e-12);
  const RayHit hit = c.castRay(Point(1, 2, 1), Eigen::Vector3d::UnitX(), 10);
  ASSERT_TRUE(hit.hit);
  EXPECT_NEAR(hit.point.x(), 2.85, 1e-9);
  EXPECT_NEAR(hit.distance, 1.8, 1e-9);
}

TEST(Collision, FieldHoldsTheDistanceToTheNearestVoxelBox) {
  // Scattered voxels in free space: at every cell centre the field's distance is the exact
  // distance to the nearest occupied voxel's box, rounded down to 1/8 voxel.
  const double res = 0.1;
  Map m(res);
  m.setBox(Aabb{Point(0, 0, 0), Point(1.6, 1.6, 1.6)}, Occupancy::free);
  std::vector<Eigen::Vector3i> occupied;
  std::uint64_t state = 7;
  for (int i = 0; i < 25; ++i) {
    Eigen::Vector3i k;
    for (int a = 0; a < 3; ++a) {
      state = state * 6364136223846793005ULL + 1442695040888963407ULL;
      k[a] = static_cast<int>((state >> 33) % 16);
    }
    occupied.push_back(k);
    m.setVoxel((k.cast<double>().array() + 0.5) * res, Occupancy::occupied);
  }
  const World world = make(std::move(m), sphere(0.2, UnknownSpace::free));
  const CollisionChecker c = world.checker();
  int compared = 0;
  for (int z = 0; z < 16; ++z)
    for (int y = 0; y < 16; ++y)
      for (int x = 0; x < 16; ++x) {
        const Eigen::Vector3d p = (Eigen::Vector3d(x, y, z).array() + 0.5) * res;
        double truth = INFINITY;
        for (const auto& k : occupied) {
          const Eigen::Vector3d gap =
              ((p - (k.cast<double>().array() + 0.5).matrix() * res).cwiseAbs().array() - res / 2)
                  .max(0.0);
          truth = std::min(truth, gap.norm());
        }
        if (truth > c.fieldStats().maxDistance - res) continue;
        const double d = c.distance(Point(p));
        EXPECT_LE(d, truth + 1e-9) << p.transpose();
        EXPECT_GT(d, truth - res / 8 - 1e-9) << p.transpose();
        ++compared;
      }
  EXPECT_GT(compared, 3000);
}

TEST(Collision, FieldStatsAreReported) {
  const World world = make(test::roomMap(), sphere(0.3));
  const FieldStats s = world.checker().fieldStats();
  EXPECT_EQ(s.cells, Eigen::Vector3i(62, 42, 32));
  EXPECT_GT(s.blocks, 0U);
  EXPECT_LE(s.uniqueBlocks, s.blocks);
  EXPECT_GT(s.fieldBytes, 0U);
  EXPECT_GE(s.maxDistance, 2.0);
}

TEST(Collision, EmptyMapIsAnError) {
  auto w = World::create(std::make_shared<Map>(0.1), sphere(0.3));
  ASSERT_FALSE(w);
  EXPECT_EQ(w.error(), "the map is empty");
  EXPECT_FALSE(World::create(nullptr, sphere(0.3)));
}

}  // namespace
}  // namespace manobra::world
