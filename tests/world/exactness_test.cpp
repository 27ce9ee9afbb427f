// The fast path never calls a pose free that FCL calls in collision: random and surface-hugging
// poses on every shipped and shared map, for each collision shape, under both unknown policies;
// short motions from free poses against FCL sampled four times finer than the band step.
#include <gtest/gtest.h>
#include <manobra/world/collision.h>

#include <random>

#include "test_maps.h"

namespace manobra::world {
namespace {

constexpr int kPoses = 100000;  // per map and shape, split over the two unknown-space policies

std::vector<Vehicle> vehicles() {
  std::vector<Vehicle> out;
  const auto make = [&](const Shape& s) {
    Vehicle v = Vehicle::defaults(VehicleKind::multirotor);
    v.shape = s;
    v.safetyMargin = 0.05;
    out.push_back(v);
  };
  make(Shape::sphere(0.3));
  make(Shape::box(Eigen::Vector3d(0.7, 0.5, 0.3)));
  make(Shape::cylinder(0.25, 0.6, false));
  make(Shape::capsule(0.2, 0.5, false));
  return out;
}

double uniform(std::mt19937_64& rng) {
  return static_cast<double>(rng() >> 11) * 0x1.0p-53;
}

Eigen::Quaterniond randomOrientation(std::mt19937_64& rng, bool full) {
  if (!full)
    return Eigen::Quaterniond(Eigen::AngleAxisd(uniform(rng) * 2 * M_PI, Eigen::Vector3d::UnitZ()));
  // Shoemake's uniform rotation.
  const double u1 = uniform(rng), u2 = uniform(rng) * 2 * M_PI, u3 = uniform(rng) * 2 * M_PI;
  return Eigen::Quaterniond(std::sqrt(u1) * std::cos(u3), std::sqrt(1 - u1) * std::sin(u2),
                            std::sqrt(1 - u1) * std::cos(u2), std::sqrt(u1) * std::sin(u3));
}

struct Tally {
  int unsafe = 0, field = 0, voxel = 0, band = 0, agreeCollision = 0, safeDisagree = 0;
  int segments = 0, segmentsFree = 0, segmentMiss = 0, exactMiss = 0;
};

// FCL at every quarter of bandStep() along the motion: is any of those poses in collision?
bool denseCollision(const CollisionChecker& c, const Pose& a, const Pose& b) {
  const double sweep = (b.position - a.position).norm() +
                       a.orientation.angularDistance(b.orientation) * c.shape().boundingRadius();
  const int steps = static_cast<int>(std::ceil(sweep / (c.bandStep() / 4))) + 1;
  for (int i = 0; i <= steps; ++i) {
    const double t = static_cast<double>(i) / steps;
    const Pose p{a.position + (b.position - a.position) * t, a.orientation.slerp(t, b.orientation)};
    if (c.checkExact(p) == Validity::collision) return true;
  }
  return false;
}

void run(const CollisionChecker& c, int poses, std::uint64_t seed, Tally& t) {
  std::mt19937_64 rng(seed);
  const Aabb b = c.bounds();
  const Eigen::Vector3d lo = b.min.array() - 0.5, span = b.size().array() + 1.0;
  const double reach = c.shape().boundingRadius() + 3.0 * c.resolution();
  for (int i = 0; i < poses; ++i) {
    Pose p;
    const bool hug = i % 2 == 1;
    p.orientation = randomOrientation(rng, i % 4 >= 2);
    p.position = lo + span.cwiseProduct(Eigen::Vector3d(uniform(rng), uniform(rng), uniform(rng)));
    if (hug) {
      // Cast a ray from the random point; stand off the surface it meets by up to `reach`.
      const Eigen::Vector3d d = randomOrientation(rng, true) * Eigen::Vector3d::UnitX();
      const RayHit hit = c.castRay(p.position, d, 0.0);
      if (hit.hit) p.position = hit.point - d * (uniform(rng) * reach);
    }
    CheckCounters n;
    const Validity fast = c.check(p, &n);
    if (i % 80 == 0 && fast == Validity::free) {
      // A short motion from a free pose: the segment check (field slack, stencil and voxel
      // steps) against FCL sampled four times finer than bandStep().
      const Eigen::Vector3d d = randomOrientation(rng, true) * Eigen::Vector3d::UnitX();
      const Pose q{p.position + d * (0.2 + uniform(rng)), randomOrientation(rng, i % 160 == 0)};
      ++t.segments;
      const bool hit = denseCollision(c, p, q);
      if (c.checkSegment(p, q).validity == Validity::free) {
        ++t.segmentsFree;
        if (hit) ++t.segmentMiss;
      }
      if (hit && c.checkSegmentExact(p, q).validity == Validity::free) ++t.exactMiss;
    }
    if (n.exact > 0) {
      ++t.band;
      continue;  // decided by FCL itself
    }
    ++(n.voxel > 0 ? t.voxel : t.field);
    const Validity truth = c.checkExact(p);
    if (fast == Validity::free && truth == Validity::collision) {
      ++t.unsafe;
      ADD_FAILURE() << "fast path says free, FCL says collision at " << p.position.transpose();
    }
    if (fast == Validity::collision && truth == Validity::collision) ++t.agreeCollision;
    if (fast == Validity::collision && truth == Validity::free) ++t.safeDisagree;
  }
}

class Exactness : public ::testing::TestWithParam<std::tuple<std::string, int>> {
 protected:
  static std::map<std::string, std::pair<std::shared_ptr<World>, std::shared_ptr<World>>>&
  worlds() {
    static std::map<std::string, std::pair<std::shared_ptr<World>, std::shared_ptr<World>>> w;
    return w;
  }
};

std::vector<std::string> mapNames() {
  std::vector<std::string> names;
  for (const auto& p : test::shippedMaps()) names.push_back("maps/" + p.filename().string());
  for (const auto& n : test::sharedMapNames()) names.push_back("shared/" + n + ".bt");
  return names;
}

TEST_P(Exactness, FastPathNeverCallsACollisionFree) {
  const auto& [name, shape] = GetParam();
  const std::filesystem::path path = name.rfind("maps/", 0) == 0
                                         ? test::sourceDir() / name
                                         : test::sharedMapsDir() / name.substr(7);
  if (!std::filesystem::exists(path)) GTEST_SKIP() << "map not present: " << path;
  auto& entry = worlds()[name];
  if (!entry.first) {
    auto map = Map::load(path);
    ASSERT_TRUE(map) << map.error().text();
    auto shared = std::make_shared<Map>(std::move(*map));
    Vehicle big = vehicles()[1];
    WorldOptions options;
    options.maxDistance = 2.5;
    big.unknown = UnknownSpace::occupied;
    auto occupied = World::create(shared, big, options);
    big.unknown = UnknownSpace::free;
    auto free = World::create(shared, big, options);
    ASSERT_TRUE(occupied && free);
    entry = {std::make_shared<World>(std::move(*occupied)),
             std::make_shared<World>(std::move(*free))};
  }
  const Vehicle v = vehicles()[static_cast<std::size_t>(shape)];
  Tally t;
  run(entry.first->checker().forVehicle(v), kPoses / 2, 1000 + static_cast<std::uint64_t>(shape),
      t);
  run(entry.second->checker().forVehicle(v), kPoses / 2, 2000 + static_cast<std::uint64_t>(shape),
      t);
  EXPECT_EQ(t.unsafe, 0);
  EXPECT_EQ(t.field + t.voxel + t.band, kPoses);
  // The property is only meaningful if every path and both answers occur often.
  EXPECT_GT(t.field, kPoses / 4) << "field answers";
  EXPECT_GT(t.voxel, kPoses / 200) << "surface-voxel answers";
  EXPECT_GT(t.agreeCollision, kPoses / 100) << "fast collisions";
  if (shape != 0) {
    EXPECT_GT(t.band, kPoses / 200) << "FCL answers";
  }
  // Segments: both checkers decide the band at discrete poses (at least every bandStep()), so
  // a collision shorter than that along the motion can slip between them; the fast one must
  // not miss more of those than the FCL-only one (by more than one motion), and most motions
  // must be free for the comparison to mean something.
  EXPECT_GT(t.segments, 250);
  EXPECT_GT(t.segmentsFree, t.segments / 2);
  EXPECT_LE(t.segmentMiss, t.exactMiss + 1) << "of " << t.segmentsFree << " free motions";
  RecordProperty("segment_misses", t.segmentMiss);
  RecordProperty("segment_misses_fcl_only", t.exactMiss);
  RecordProperty("field", t.field);
  RecordProperty("voxel", t.voxel);
  RecordProperty("band", t.band);
  RecordProperty("fast_collision_but_fcl_free", t.safeDisagree);
}

INSTANTIATE_TEST_SUITE_P(
    Maps, Exactness, ::testing::Combine(::testing::ValuesIn(mapNames()), ::testing::Range(0, 4)),
    [](const auto& info) {
      std::string n = std::get<0>(info.param) + "_" + std::to_string(std::get<1>(info.param));
      for (char& ch : n)
        if (!std::isalnum(static_cast<unsigned char>(ch))) ch = '_';
      return n;
    });

}  // namespace
}  // namespace manobra::world
