// The exact box- and capsule-against-voxel tests against FCL itself (fcl::collide of a Box or a
// Capsule with a Box voxel): on random poses and on poses bisected onto FCL's own contact
// boundary, they never call free what FCL calls in collision, and call in collision what FCL
// calls free only within the stated tolerance (FCL then finds the pair in collision once the
// voxel is grown by twice the tolerance).
#include "detail/shape_voxels.h"

#include <fcl/geometry/shape/box.h>
#include <fcl/geometry/shape/capsule.h>
#include <fcl/narrowphase/collision.h>
#include <gtest/gtest.h>
#include <manobra/world/world.h>

#include <random>

#include "slowdown.h"
#include "test_maps.h"

namespace manobra::world {
namespace {

using detail::kShapeTolerance;

double uniform(std::mt19937_64& rng, double lo = 0.0, double hi = 1.0) {
  return lo + (hi - lo) * static_cast<double>(rng() >> 11) * 0x1.0p-53;
}

Eigen::Matrix3d random_rotation(std::mt19937_64& rng, int kind) {
  if (kind == 0) return Eigen::Matrix3d::Identity();  // axis aligned: parallel edges
  if (kind == 1)
    return Eigen::AngleAxisd(uniform(rng, 0, 2 * M_PI), Eigen::Vector3d::UnitZ())
        .toRotationMatrix();
  const double u1 = uniform(rng), u2 = uniform(rng, 0, 2 * M_PI), u3 = uniform(rng, 0, 2 * M_PI);
  return Eigen::Quaterniond(std::sqrt(u1) * std::cos(u3), std::sqrt(1 - u1) * std::sin(u2),
                            std::sqrt(1 - u1) * std::cos(u2), std::sqrt(u1) * std::sin(u3))
      .toRotationMatrix();
}

// One shape (box or capsule) against one voxel, as FCL sees it and as the own test does.
struct Pair {
  bool capsule = false;
  Eigen::Vector3d size = Eigen::Vector3d::Ones();  // box
  double radius = 0.2, length = 0.5;               // capsule
  Eigen::Matrix3d rot = Eigen::Matrix3d::Identity();
  Eigen::Vector3d voxel = Eigen::Vector3d::Zero();  // the voxel's centre
  double res = 0.1;

  double tolerance(const Eigen::Vector3d& c) const {
    const double bound = capsule ? radius + length / 2 : size.norm() / 2;
    return kShapeTolerance * (1.0 + c.cwiseAbs().maxCoeff() + bound);
  }
  bool fcl(const Eigen::Vector3d& c, double grow = 0.0) const {
    std::shared_ptr<fcl::CollisionGeometryd> shape;
    if (capsule)
      shape = std::make_shared<fcl::Capsuled>(radius, length);
    else
      shape = std::make_shared<fcl::Boxd>(size.x(), size.y(), size.z());
    fcl::Transform3d tf = fcl::Transform3d::Identity();
    tf.linear() = rot;
    tf.translation() = c;
    fcl::CollisionObjectd a(shape, tf);
    fcl::Transform3d vt = fcl::Transform3d::Identity();
    vt.translation() = voxel;
    const double side = res + 2 * grow;
    fcl::CollisionObjectd b(std::make_shared<fcl::Boxd>(side, side, side), vt);
    fcl::CollisionRequestd request;
    fcl::CollisionResultd result;
    fcl::collide(&a, &b, request, result);
    return result.isCollision();
  }
  // Squared distance from the capsule's segment to the voxel, by golden-section search.
  double gap_sq(const Eigen::Vector3d& c) const {
    const Eigen::Vector3d u = rot.col(2) * length, p = c - u / 2;
    const Eigen::Vector3d h = Eigen::Vector3d::Constant(res / 2);
    const auto f = [&](double t) { return detail::point_box_sq(p + u * t, voxel - h, voxel + h); };
    double a = 0.0, b = 1.0;
    const double g = (std::sqrt(5.0) - 1) / 2;
    for (int k = 0; k < 200; ++k) {
      const double x = b - g * (b - a), y = a + g * (b - a);
      (f(x) < f(y) ? b : a) = f(x) < f(y) ? y : x;
    }
    return std::min({f(a), f(b), f(0.0), f(1.0)});
  }
  bool own(const Eigen::Vector3d& c) const {
    const double tol = tolerance(c);
    const Eigen::Vector3d h = Eigen::Vector3d::Constant(res / 2);
    if (!capsule) return detail::BoxAxes(rot, size / 2, h, tol).meets(c - voxel);
    const Eigen::Vector3d u = rot.col(2) * length;
    const double r = radius + tol;
    return detail::segment_box_sq(c - u / 2, u, voxel - h, voxel + h) <= r * r;
  }
};

Pair random_pair(std::mt19937_64& rng, bool capsule, int i) {
  Pair p;
  p.capsule = capsule;
  p.res = std::array<double, 4>{0.005, 0.05, 0.1, 0.2}[static_cast<std::size_t>(i % 4)];
  p.size = Eigen::Vector3d(uniform(rng, 0.05, 1.5), uniform(rng, 0.05, 1.5), uniform(rng, 0.05, 1));
  p.radius = uniform(rng, 0.02, 0.6);
  p.length = i % 7 == 0 ? 0.0 : uniform(rng, 0.0, 1.2);
  p.rot = random_rotation(rng, i % 5 == 0 ? 0 : i % 5 == 1 ? 1 : 2);
  // Voxels near the origin and far from it (rounding grows with the coordinates).
  const double far = i % 3 == 0 ? 150.0 : 0.0;
  p.voxel = Eigen::Vector3d(uniform(rng, -1, 1), uniform(rng, -1, 1), uniform(rng, -1, 1)) * far;
  return p;
}

struct Counts {
  int collisions = 0, frees = 0, own_only = 0;
};

void compare(const Pair& p, const Eigen::Vector3d& c, Counts& n) {
  const bool truth = p.fcl(c), own = p.own(c);
  if (truth && !own) {
    ADD_FAILURE() << (p.capsule ? "capsule" : "box") << " called free, FCL says collision at "
                  << (c - p.voxel).transpose() << " from the voxel (res " << p.res << ")";
  } else if (own && !truth) {
    ++n.own_only;
    // A box: FCL's box-box test is exact separating axes too, so FCL must find the pair in
    // collision once the voxel grows by twice the tolerance. A capsule: FCL's libccd GJK itself
    // misses contacts by up to ~1e-7 here, so the gap is measured independently (a
    // golden-section search of the convex distance along the segment) against the tolerance.
    if (p.capsule) {
      EXPECT_LE(std::sqrt(p.gap_sq(c)) - p.radius, 2 * p.tolerance(c))
          << "capsule called in collision beyond the tolerance at " << (c - p.voxel).transpose();
    } else {
      EXPECT_TRUE(p.fcl(c, 2 * p.tolerance(c)))
          << "box called in collision beyond the tolerance at " << (c - p.voxel).transpose();
    }
  }
  ++(truth ? n.collisions : n.frees);
}

// Random centres around the voxel, within reach of both outcomes.
void random_poses(bool capsule, int count, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  Counts n;
  for (int i = 0; i < count; ++i) {
    const Pair p = random_pair(rng, capsule, i);
    const double reach = (capsule ? p.radius + p.length / 2 : p.size.norm() / 2) + p.res;
    const Eigen::Vector3d c =
        p.voxel +
        Eigen::Vector3d(uniform(rng, -1, 1), uniform(rng, -1, 1), uniform(rng, -1, 1)) * reach;
    compare(p, c, n);
  }
  EXPECT_GT(n.collisions, count / 10);
  EXPECT_GT(n.frees, count / 10);
  EXPECT_LE(n.own_only, count / 1000);
  ::testing::Test::RecordProperty("own_only", n.own_only);
}

// Centres bisected onto FCL's contact boundary along a random direction (collision is an
// interval of the distance along a ray from the voxel's centre, both shapes being convex), then
// offset by a few multiples of the rounding and of the tolerance, both ways.
void touching_poses(bool capsule, int count, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  Counts n;
  for (int i = 0; i < count; ++i) {
    const Pair p = random_pair(rng, capsule, i);
    Eigen::Vector3d dir;
    if (i % 4 == 0)
      dir = Eigen::Vector3d::Unit(i / 4 % 3);  // face-on
    else
      dir = Eigen::Vector3d(uniform(rng, -1, 1), uniform(rng, -1, 1), uniform(rng, -1, 1));
    dir.normalize();
    double in = 0.0, out = (capsule ? p.radius + p.length : p.size.norm()) + p.res;
    for (int k = 0; k < 64; ++k) {
      const double mid = (in + out) / 2;
      (p.fcl(p.voxel + dir * mid) ? in : out) = mid;
    }
    const double tol = p.tolerance(p.voxel + dir * out);
    for (const double off : {-1e-12, -1e-14, 0.0, 1e-14, 1e-12, 0.5, 2.0}) {
      const double step = std::abs(off) < 0.1 ? off : off * tol;
      compare(p, p.voxel + dir * (in + step), n);
      compare(p, p.voxel + dir * (out + step), n);
    }
  }
  EXPECT_GT(n.collisions, count);
  EXPECT_GT(n.frees, count);
  ::testing::Test::RecordProperty("own_only", n.own_only);
}

const int kScale = manobra::test::kAddressSanitizer ? 5 : 1;

TEST(ShapeVoxels, BoxAgreesWithFclOnRandomPoses) {
  random_poses(false, 200000 / kScale, 1);
}
TEST(ShapeVoxels, CapsuleAgreesWithFclOnRandomPoses) {
  random_poses(true, 200000 / kScale, 2);
}
TEST(ShapeVoxels, BoxAgreesWithFclWhereItTouches) {
  touching_poses(false, 4000 / kScale, 3);
}
TEST(ShapeVoxels, CapsuleAgreesWithFclWhereItTouches) {
  touching_poses(true, 4000 / kScale, 4);
}

TEST(ShapeVoxels, SegmentBoxDistanceIsExact) {
  const Eigen::Vector3d lo(0, 0, 0), hi(1, 1, 1);
  // Parallel to a face, above it; crossing an edge's extension; a point; through the box.
  EXPECT_DOUBLE_EQ(detail::segment_box_sq({-1, 0.5, 2}, {3, 0, 0}, lo, hi), 1.0);
  EXPECT_DOUBLE_EQ(detail::segment_box_sq({2, -1, 0.5}, {0, 4, 0}, lo, hi), 1.0);
  EXPECT_DOUBLE_EQ(detail::segment_box_sq({3, 3, 0.5}, {-1, 1, 0}, lo, hi), 8.0);
  EXPECT_NEAR(detail::segment_box_sq({2, 0, 0.5}, {0, 2, 0}, lo, hi), 1.0, 1e-15);
  EXPECT_NEAR(detail::segment_box_sq({3, 1, 0.5}, {-1, 1, 0}, lo, hi), 2.0, 1e-15);
  EXPECT_DOUBLE_EQ(detail::segment_box_sq({3, 2, 2}, {0, 0, 0}, lo, hi), 6.0);
  EXPECT_DOUBLE_EQ(detail::segment_box_sq({-1, -1, -1}, {3, 3, 3}, lo, hi), 0.0);
  // A diagonal that passes an edge at distance 1/sqrt(2) from it.
  EXPECT_NEAR(detail::segment_box_sq({1.5, 2.5, 0.5}, {1, -1, 0}, lo, hi) -
                  detail::segment_box_sq({2.0, 2.0, 0.5}, {0, 0, 0}, lo, hi),
              0.0, 1e-15);
}

// In the checker: a box, a capsule and a cylinder in a room with a pillar, a box obstacle and a
// sphere obstacle, on poses within reach of them; every answer of the exact shape test is FCL's
// (up to the tolerance), and it, not FCL, decides boxes and capsules.
TEST(ShapeVoxels, CheckerDecidesBoxesAndCapsulesWithoutFcl) {
  const std::array<Shape, 3> shapes{Shape::box(Eigen::Vector3d(0.9, 0.4, 0.3)),
                                    Shape::capsule(0.15, 0.6), Shape::cylinder(0.2, 0.5, true)};
  for (std::size_t k = 0; k < shapes.size(); ++k) {
    Vehicle v = test::sphere(0.1);
    v.shape = shapes[k];
    v.safety_margin = 0.05;
    auto w = World::create(std::make_shared<Map>(test::room_map(0.1)), v);
    ASSERT_TRUE(w) << w.error();
    ASSERT_TRUE(
        w->add_obstacle(Obstacle::box(Point(1.5, 1.0, 1.0), Eigen::Vector3d(0.4, 0.3, 0.5))));
    ASSERT_TRUE(w->add_obstacle(Obstacle::sphere(Point(4.5, 2.5, 1.5), 0.3)));
    const CollisionChecker c = w->checker();
    std::mt19937_64 rng(10 + k);
    CheckCounters n;
    int disagree = 0, voxel_free = 0, voxel_hit = 0;
    const std::array<Point, 3> near{Point(3.0, 2.0, 1.5), Point(1.5, 1.0, 1.0),
                                    Point(4.5, 2.5, 1.5)};
    for (int i = 0; i < 6000 / kScale; ++i) {
      const Point at =
          near[static_cast<std::size_t>(i % 3)] +
          Eigen::Vector3d(uniform(rng, -1, 1), uniform(rng, -1, 1), uniform(rng, -1, 1));
      const Pose p{at, Eigen::Quaterniond(random_rotation(rng, 1 + i % 2))};
      CheckCounters one;
      const Validity fast = c.check(p, &one);
      const Validity truth = c.check_exact(p);
      if (one.voxel > 0) ++(fast == Validity::Free ? voxel_free : voxel_hit);
      EXPECT_FALSE(fast == Validity::Free && truth == Validity::Collision) << at.transpose();
      // (The field holds obstacles as every voxel they touch: only the shape test is exact.)
      disagree += one.voxel > 0 && fast == Validity::Collision && truth == Validity::Free;
      n.exact += one.exact;
    }
    EXPECT_LE(disagree, 2) << "shape " << k;
    EXPECT_GT(voxel_free, 100) << "shape " << k;
    if (k < 2) {
      EXPECT_GT(voxel_hit, 100) << "shape " << k;
      EXPECT_EQ(n.exact, 0U) << "shape " << k;
    } else {
      EXPECT_GT(n.exact, 0U) << "the cylinder's undecided poses go to FCL";
    }
  }
}

// A shape whose bounds cover more than kMaxShapeCells cells goes to FCL, with the same answer.
TEST(ShapeVoxels, LargeShapeGoesToFcl) {
  Map m(0.1);
  m.set_box(Aabb{Point(0, 0, 0), Point(8, 8, 8)}, Occupancy::Free);
  m.set_box(Aabb{Point(4.0, 4.0, 4.0), Point(4.1, 4.1, 4.1)}, Occupancy::Occupied);
  Vehicle v = test::sphere(0.1);
  v.shape = Shape::box(Eigen::Vector3d(3.5, 3.5, 2.7));  // bounds of 44 x 44 x 27 cells
  v.safety_margin = 0.0;
  v.unknown = UnknownSpace::Free;
  auto w = World::create(std::make_shared<Map>(std::move(m)), v);
  ASSERT_TRUE(w) << w.error();
  const CollisionChecker c = w->checker();
  for (const double dx : {1.6, 2.0, 2.4}) {  // between the inscribed and the bounding sphere
    const Pose p = Pose::at(4.05 + dx, 4.05, 4.05, 0.3);
    CheckCounters n;
    EXPECT_EQ(c.check(p, &n), c.check_exact(p)) << dx;
    EXPECT_EQ(n.exact, 1U) << dx;
  }
}

}  // namespace
}  // namespace manobra::world
