// Collision checking on small maps where the answers are known by construction.
#include <gtest/gtest.h>
#include <manobra/world/world.h>

#include <limits>

#include "test_maps.h"

namespace manobra::world {
namespace {

using test::sphere;

World make(Map map, const Vehicle& v) {
  auto w = World::create(std::make_shared<Map>(std::move(map)), v);
  EXPECT_TRUE(w) << w.error();
  return std::move(*w);
}

void expect_both(const CollisionChecker& c, const Pose& p, Validity want) {
  EXPECT_EQ(c.check(p), want) << p.position.transpose();
  EXPECT_EQ(c.check_exact(p), want) << p.position.transpose();
}

TEST(Collision, SphereInARoomWithAPillar) {
  const World world = make(test::room_map(), sphere(0.3));
  const CollisionChecker c = world.checker();
  expect_both(c, Pose::at(1, 1, 1), Validity::Free);
  expect_both(c, Pose::at(3, 2, 1), Validity::Collision);
  expect_both(c, Pose::at(2.6, 2, 1), Validity::Collision);
  expect_both(c, Pose::at(2.45, 2, 1), Validity::Free);
  expect_both(c, Pose::at(0.4, 1, 1), Validity::Collision);  // wall at 0.2
  CheckCounters n;
  c.check(Pose::at(1, 1, 1), &n);
  c.check(Pose::at(3, 2, 1), &n);
  c.check(Pose::at(2.45, 2, 1), &n);
  EXPECT_EQ(n.checks, 3U);
  EXPECT_EQ(n.fast_free, 1U);
  EXPECT_EQ(n.fast_collision, 1U);
  EXPECT_EQ(n.voxel, 1U);  // in the field's band, decided by the surface-voxel test
  EXPECT_EQ(n.exact, 0U);
}

TEST(Collision, OrientationMatters) {
  Vehicle v = sphere(0.1);
  v.shape = Shape::box(Eigen::Vector3d(1.0, 0.2, 0.2));
  const World world = make(test::room_map(), v);
  const CollisionChecker c = world.checker();
  expect_both(c, Pose::at(2.5, 2, 1, 0.0), Validity::Collision);
  expect_both(c, Pose::at(2.5, 2, 1, M_PI / 2), Validity::Free);
  Vehicle cap = sphere(0.1);
  cap.shape = Shape::capsule(0.1, 0.6, false);  // along body x
  const CollisionChecker k = world.checker().for_vehicle(cap);
  expect_both(k, Pose::at(2.35, 2, 1, 0.0), Validity::Free);
  expect_both(k, Pose::at(2.45, 2, 1, 0.0), Validity::Collision);
  expect_both(k, Pose::at(2.45, 2, 1, M_PI / 2), Validity::Free);
}

Map open_box() {
  Map m(0.1);
  // Free space around a 0.4 m hole nobody saw at (2, 1, 1).
  m.set_box(Aabb{Point(0, 0, 0), Point(1.8, 2, 2)}, Occupancy::Free);
  m.set_box(Aabb{Point(2.2, 0, 0), Point(4, 2, 2)}, Occupancy::Free);
  m.set_box(Aabb{Point(1.8, 0, 0), Point(2.2, 0.8, 2)}, Occupancy::Free);
  m.set_box(Aabb{Point(1.8, 1.2, 0), Point(2.2, 2, 2)}, Occupancy::Free);
  m.set_box(Aabb{Point(1.8, 0.8, 0), Point(2.2, 1.2, 0.8)}, Occupancy::Free);
  m.set_box(Aabb{Point(1.8, 0.8, 1.2), Point(2.2, 1.2, 2)}, Occupancy::Free);
  m.prune();
  return m;
}

TEST(Collision, UnknownSpacePolicyIsHonouredByBothPaths) {
  const World occupied = make(open_box(), sphere(0.3, UnknownSpace::Occupied));
  const World free = make(open_box(), sphere(0.3, UnknownSpace::Free));
  const CollisionChecker o = occupied.checker(), f = free.checker();
  expect_both(o, Pose::at(1, 1, 1), Validity::Free);
  expect_both(o, Pose::at(1.6, 1, 1), Validity::Collision);  // touches the unknown hole
  expect_both(f, Pose::at(1.6, 1, 1), Validity::Free);
  expect_both(o, Pose::at(3.85, 1, 1), Validity::Collision);  // pokes out of the known bounds
  expect_both(f, Pose::at(3.85, 1, 1), Validity::Free);
  expect_both(o, Pose::at(10, 1, 1), Validity::Collision);  // far outside the map
  expect_both(f, Pose::at(10, 1, 1), Validity::Free);
  EXPECT_EQ(o.occupancy(Point(2, 1, 1)), Occupancy::Occupied);
  EXPECT_EQ(f.occupancy(Point(2, 1, 1)), Occupancy::Free);
  EXPECT_TRUE(o.cast_ray(Point(0.5, 1, 1), Eigen::Vector3d::UnitX(), 0).hit);
  EXPECT_FALSE(f.cast_ray(Point(0.5, 1, 1), Eigen::Vector3d::UnitX(), 0).hit);
}

TEST(Collision, NonFinitePoseIsACollision) {
  const World world = make(test::room_map(), sphere(0.3, UnknownSpace::Free));
  const double nan = std::nan("");
  EXPECT_EQ(world.checker().check(Pose::at(nan, 1, 1)), Validity::Collision);
  EXPECT_EQ(world.checker().check_exact(Pose::at(nan, 1, 1)), Validity::Collision);
}

TEST(Collision, SegmentsAdvanceByClearance) {
  const World world = make(test::room_map(), sphere(0.3));
  const CollisionChecker c = world.checker();
  CheckCounters n;
  const SegmentResult ok = c.check_segment(Pose::at(1, 1, 1), Pose::at(5, 1, 1), &n);
  EXPECT_EQ(ok.validity, Validity::Free);
  EXPECT_DOUBLE_EQ(ok.last_free, 1.0);
  const SegmentResult exact = c.check_segment_exact(Pose::at(1, 1, 1), Pose::at(5, 1, 1));
  EXPECT_EQ(exact.validity, Validity::Free);
  EXPECT_LT(ok.poses * 4, exact.poses);
  const SegmentResult blocked = c.check_segment(Pose::at(1, 2, 1), Pose::at(5, 2, 1));
  EXPECT_EQ(blocked.validity, Validity::Collision);
  EXPECT_GT(blocked.last_free, 0.3);
  EXPECT_LT(blocked.last_free, (2.5 - 1.0) / 4.0 + 0.01);
  EXPECT_EQ(c.check_segment_exact(Pose::at(1, 2, 1), Pose::at(5, 2, 1)).validity,
            Validity::Collision);
  // A turn on the spot next to the pillar with a long box sweeps into it.
  Vehicle v = sphere(0.1);
  v.shape = Shape::box(Eigen::Vector3d(1.0, 0.2, 0.2));
  const CollisionChecker b = c.for_vehicle(v);
  EXPECT_EQ(b.check(Pose::at(2.5, 2, 1, M_PI / 2)), Validity::Free);
  EXPECT_EQ(b.check(Pose::at(2.5, 2, 1, M_PI)), Validity::Collision);
  EXPECT_EQ(
      b.check_segment(Pose::at(2.5, 2, 1, M_PI / 2), Pose::at(2.5, 2, 1, M_PI * 0.99)).validity,
      Validity::Collision);
  // Zero-length segment is a pose check.
  EXPECT_EQ(c.check_segment(Pose::at(1, 1, 1), Pose::at(1, 1, 1)).validity, Validity::Free);
}

TEST(Collision, SegmentsTooLongOrNotFiniteEndAtOnceAndAreNeverFree) {
  // A length above ~1.3e154 overflows the norm to infinity: the walk's t never moved and the
  // check spun forever. Both checks end at once, and neither calls such a segment free.
  const World world = make(test::room_map(), sphere(0.3, UnknownSpace::Free));
  const CollisionChecker c = world.checker();
  // 1e100 is finite: t crept up by 1e-102 a pose, for ever.
  for (const double far : {1e100, 1e155, 1e300, std::numeric_limits<double>::infinity(),
                           std::numeric_limits<double>::quiet_NaN()}) {
    const SegmentResult fast = c.check_segment(Pose::at(1, 1, 1), Pose::at(far, 1, 1));
    EXPECT_EQ(fast.validity, Validity::Collision) << far;
    EXPECT_LE(fast.poses, 1u) << far;
    const SegmentResult exact = c.check_segment_exact(Pose::at(1, 1, 1), Pose::at(1, 1, -far));
    EXPECT_EQ(exact.validity, Validity::Collision) << far;
    EXPECT_LE(exact.poses, 1u) << far;
  }
  // Long but finite, through free unknown space beside the map: a bounded walk to the end.
  const SegmentResult longer = c.check_segment(Pose::at(-100, -100, 50), Pose::at(-100, -100, 1e4));
  EXPECT_EQ(longer.validity, Validity::Free);
  EXPECT_LE(longer.poses, static_cast<std::uint64_t>(2 * 1e4 / (c.resolution() / 4.0)) + 2);
}

TEST(Collision, DistanceIsALowerBound) {
  const World world = make(test::room_map(), sphere(0.3));
  const CollisionChecker c = world.checker();
  // Pillar face at x = 2.8; walls 0.2 thick.
  for (double x = 0.3; x < 2.8; x += 0.05) {
    const double truth = std::min({2.8 - x, x - 0.2, 1.3});
    const double d = c.distance(Point(x, 2, 1.5));
    EXPECT_LE(d, truth + 1e-9) << x;
    EXPECT_GE(d,
              std::min(truth, c.field_stats().max_distance) - 2.0 * std::sqrt(3.0) * 0.1 - 0.0125)
        << x;
  }
  EXPECT_EQ(c.distance(Point(3, 2, 1)), 0.0);
  EXPECT_NEAR(c.clearance(Pose::at(1, 1, 1)), c.distance(Point(1, 1, 1)) - 0.3, 1e-12);
  const RayHit hit = c.cast_ray(Point(1, 2, 1), Eigen::Vector3d::UnitX(), 10);
  ASSERT_TRUE(hit.hit);
  EXPECT_NEAR(hit.point.x(), 2.85, 1e-9);
  EXPECT_NEAR(hit.distance, 1.8, 1e-9);
}

TEST(Collision, FieldHoldsTheDistanceToTheNearestVoxelBox) {
  // Scattered voxels in free space: at every cell centre the field's distance is the exact
  // distance to the nearest occupied voxel's box, rounded down to 1/8 voxel.
  const double res = 0.1;
  Map m(res);
  m.set_box(Aabb{Point(0, 0, 0), Point(1.6, 1.6, 1.6)}, Occupancy::Free);
  std::vector<Eigen::Vector3i> occupied;
  std::uint64_t state = 7;
  for (int i = 0; i < 25; ++i) {
    Eigen::Vector3i k;
    for (int a = 0; a < 3; ++a) {
      state = state * 6364136223846793005ULL + 1442695040888963407ULL;
      k[a] = static_cast<int>((state >> 33) % 16);
    }
    occupied.push_back(k);
    m.set_voxel((k.cast<double>().array() + 0.5) * res, Occupancy::Occupied);
  }
  const World world = make(std::move(m), sphere(0.2, UnknownSpace::Free));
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
        if (truth > c.field_stats().max_distance - res) continue;
        const double d = c.distance(Point(p));
        EXPECT_LE(d, truth + 1e-9) << p.transpose();
        EXPECT_GT(d, truth - res / 8 - 1e-9) << p.transpose();
        ++compared;
      }
  EXPECT_GT(compared, 3000);
}

TEST(Collision, FieldStatsAreReported) {
  const World world = make(test::room_map(), sphere(0.3));
  const FieldStats s = world.checker().field_stats();
  EXPECT_EQ(s.cells, Eigen::Vector3i(62, 42, 32));
  EXPECT_GT(s.blocks, 0U);
  EXPECT_LE(s.unique_blocks, s.blocks);
  EXPECT_GT(s.field_bytes, 0U);
  EXPECT_GE(s.max_distance, 2.0);
}

TEST(Collision, EmptyMapIsAnError) {
  auto w = World::create(std::make_shared<Map>(0.1), sphere(0.3));
  ASSERT_FALSE(w);
  EXPECT_EQ(w.error(), "the map is empty");
  EXPECT_FALSE(World::create(nullptr, sphere(0.3)));
}

TEST(Collision, AFieldTooLargeForItsMemoryBoundIsRefusedBeforeItIsBuilt) {
  // Two voxels 1 600 cells apart on the diagonal: a dense field over their bounds would take
  // some 9 GB. Refused at once, with the figure and what to do.
  Map two(0.1);
  two.set_box(Aabb{Point(0.01, 0.01, 0.01), Point(0.09, 0.09, 0.09)}, Occupancy::Occupied);
  two.set_box(Aabb{Point(160.01, 160.01, 160.01), Point(160.09, 160.09, 160.09)},
              Occupancy::Occupied);
  auto w = World::create(std::make_shared<Map>(std::move(two)), sphere(0.3));
  ASSERT_FALSE(w);
  EXPECT_NE(w.error().find("1603x1603x1603 cells at 0.1 m) would need 8662 MiB, more than the "
                           "1024 MiB allowed: cut the map"),
            std::string::npos)
      << w.error();

  // On both sides of the bound: the room's own figure is allowed, one byte less is not.
  const World room = make(test::room_map(), sphere(0.3));
  const auto& s = room.checker().field_stats();
  const auto cells = static_cast<std::uint64_t>(s.cells.x()) * s.cells.y() * s.cells.z();
  WorldOptions options;
  options.max_field_bytes = field_build_bytes(cells, s.blocks);
  EXPECT_TRUE(World::create(std::make_shared<Map>(test::room_map()), sphere(0.3), options));
  options.max_field_bytes -= 1;
  auto refused = World::create(std::make_shared<Map>(test::room_map()), sphere(0.3), options);
  ASSERT_FALSE(refused);
  EXPECT_NE(refused.error().find("would need"), std::string::npos);
}

}  // namespace
}  // namespace manobra::world
