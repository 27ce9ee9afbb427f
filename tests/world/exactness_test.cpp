// The fast path never calls a pose free that FCL calls in collision: random and surface-hugging
// poses on every shipped and shared map, for each collision shape, under both unknown policies;
// short motions from free poses against FCL sampled four times finer than the band step.
#include <gtest/gtest.h>
#include <manobra/world/generate.h>
#include <manobra/world/world.h>

#include <random>

#include "slowdown.h"
#include "test_maps.h"

namespace manobra::world {
namespace {

// Per map and shape, split over the two unknown-space policies (fewer under a sanitizer).
constexpr int kPoses = manobra::test::kAddressSanitizer ? 20000 : 100000;

std::vector<Vehicle> vehicles() {
  std::vector<Vehicle> out;
  const auto make = [&](const Shape& s) {
    Vehicle v = Vehicle::defaults(VehicleKind::Multirotor);
    v.shape = s;
    v.safety_margin = 0.05;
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

Eigen::Quaterniond random_orientation(std::mt19937_64& rng, bool full) {
  if (!full)
    return Eigen::Quaterniond(Eigen::AngleAxisd(uniform(rng) * 2 * M_PI, Eigen::Vector3d::UnitZ()));
  // Shoemake's uniform rotation.
  const double u1 = uniform(rng), u2 = uniform(rng) * 2 * M_PI, u3 = uniform(rng) * 2 * M_PI;
  return Eigen::Quaterniond(std::sqrt(u1) * std::cos(u3), std::sqrt(1 - u1) * std::sin(u2),
                            std::sqrt(1 - u1) * std::cos(u2), std::sqrt(u1) * std::sin(u3));
}

struct Tally {
  int unsafe = 0, field = 0, voxel = 0, band = 0, agree_collision = 0, safe_disagree = 0;
  int agree_free = 0;
  int voxel_disagree = 0;  // own voxel-test collisions (steps 5 and 6) that FCL calls free
  int segments = 0, segments_free = 0, segment_miss = 0, exact_miss = 0;
};

// FCL at every quarter of band_step() along the motion: is any of those poses in collision?
bool dense_collision(const CollisionChecker& c, const Pose& a, const Pose& b) {
  const double sweep = (b.position - a.position).norm() +
                       a.orientation.angularDistance(b.orientation) * c.shape().bounding_radius();
  const int steps = static_cast<int>(std::ceil(sweep / (c.band_step() / 4))) + 1;
  for (int i = 0; i <= steps; ++i) {
    const double t = static_cast<double>(i) / steps;
    const Pose p{a.position + (b.position - a.position) * t, a.orientation.slerp(t, b.orientation)};
    if (c.check_exact(p) == Validity::Collision) return true;
  }
  return false;
}

void run(const CollisionChecker& c, int poses, std::uint64_t seed, Tally& t) {
  std::mt19937_64 rng(seed);
  const Aabb b = c.bounds();
  const Eigen::Vector3d lo = b.min.array() - 0.5, span = b.size().array() + 1.0;
  const double reach = c.shape().bounding_radius() + 3.0 * c.resolution();
  for (int i = 0; i < poses; ++i) {
    Pose p;
    const bool hug = i % 2 == 1;
    p.orientation = random_orientation(rng, i % 4 >= 2);
    p.position = lo + span.cwiseProduct(Eigen::Vector3d(uniform(rng), uniform(rng), uniform(rng)));
    if (hug) {
      // Cast a ray from the random point; stand off the surface it meets by up to `reach`.
      const Eigen::Vector3d d = random_orientation(rng, true) * Eigen::Vector3d::UnitX();
      const RayHit hit = c.cast_ray(p.position, d, 0.0);
      if (hit.hit) p.position = hit.point - d * (uniform(rng) * reach);
    }
    CheckCounters n;
    const Validity fast = c.check(p, &n);
    if (i % 80 == 0 && fast == Validity::Free) {
      // A short motion from a free pose: the segment check (field slack, stencil and voxel
      // steps) against FCL sampled four times finer than band_step().
      const Eigen::Vector3d d = random_orientation(rng, true) * Eigen::Vector3d::UnitX();
      const Pose q{p.position + d * (0.2 + uniform(rng)), random_orientation(rng, i % 160 == 0)};
      ++t.segments;
      const bool hit = dense_collision(c, p, q);
      if (c.check_segment(p, q).validity == Validity::Free) {
        ++t.segments_free;
        if (hit) ++t.segment_miss;
      }
      if (hit && c.check_segment_exact(p, q).validity == Validity::Free) ++t.exact_miss;
    }
    if (n.exact > 0) {
      ++t.band;
      if (fast == Validity::Free) ++t.agree_free;
      continue;  // decided by FCL itself
    }
    ++(n.voxel > 0 ? t.voxel : t.field);
    const Validity truth = c.check_exact(p);
    if (n.voxel > 0 && fast == Validity::Collision && truth == Validity::Free) ++t.voxel_disagree;
    if (fast == Validity::Free && truth == Validity::Collision) {
      ++t.unsafe;
      ADD_FAILURE() << "fast path says free, FCL says collision at " << p.position.transpose();
    }
    if (fast == Validity::Collision && truth == Validity::Collision) ++t.agree_collision;
    if (fast == Validity::Collision && truth == Validity::Free) ++t.safe_disagree;
    if (fast == Validity::Free && truth == Validity::Free) ++t.agree_free;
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

std::vector<std::string> map_names() {
  std::vector<std::string> names;
  for (const auto& p : test::shipped_maps()) names.push_back("maps/" + p.filename().string());
  for (const auto& n : test::shared_map_names()) names.push_back("shared/" + n + ".bt");
  names.push_back("generated/forest");  // not shipped: another seed and size
  return names;
}

TEST_P(Exactness, FastPathNeverCallsACollisionFree) {
  const auto& [name, shape] = GetParam();
  const std::filesystem::path path = name.rfind("maps/", 0) == 0
                                         ? test::source_dir() / name
                                         : test::shared_maps_dir() / name.substr(7);
  const bool generated = name.rfind("generated/", 0) == 0;
  if (!generated && !std::filesystem::exists(path)) GTEST_SKIP() << "map not present: " << path;
  auto& entry = worlds()[name];
  if (!entry.first) {
    std::shared_ptr<Map> shared;
    if (generated) {
      GeneratorOptions g;
      g.seed = 7;
      g.resolution = 0.1;
      g.size = Eigen::Vector3d(20.0, 20.0, 8.0);
      auto made = generate_map(MapKind::Forest, g);
      ASSERT_TRUE(made) << made.error();
      shared = std::make_shared<Map>(std::move(made->map));
    } else {
      auto map = Map::load(path);
      ASSERT_TRUE(map) << map.error().text();
      shared = std::make_shared<Map>(std::move(*map));
    }
    Vehicle big = vehicles()[1];
    WorldOptions options;
    options.max_distance = 2.5;
    big.unknown = UnknownSpace::Occupied;
    auto occupied = World::create(shared, big, options);
    big.unknown = UnknownSpace::Free;
    auto free = World::create(shared, big, options);
    ASSERT_TRUE(occupied && free);
    entry = {std::make_shared<World>(std::move(*occupied)),
             std::make_shared<World>(std::move(*free))};
  }
  const Vehicle v = vehicles()[static_cast<std::size_t>(shape)];
  Tally t;
  run(entry.first->checker().for_vehicle(v), kPoses / 2, 1000 + static_cast<std::uint64_t>(shape),
      t);
  run(entry.second->checker().for_vehicle(v), kPoses / 2, 2000 + static_cast<std::uint64_t>(shape),
      t);
  EXPECT_EQ(t.unsafe, 0);
  EXPECT_EQ(t.field + t.voxel + t.band, kPoses);
  // The property is only meaningful if every path and both answers occur often.
  EXPECT_GT(t.field, kPoses / 4) << "field answers";
  EXPECT_GT(t.voxel, kPoses / 200) << "surface-voxel answers";
  EXPECT_GT(t.agree_collision, kPoses / 100) << "fast collisions";
  // What the spheres leave open: boxes and capsules are decided by the exact shape test (FCL
  // only for a shape wider than the walk's cap, none here), cylinders between their bounding
  // and inscribed boxes, and FCL where those differ. The own voxel tests call in collision what
  // FCL calls free only within their tolerance: a few poses in 100 000 at most.
  if (shape == 1 || shape == 3) {
    EXPECT_EQ(t.band, 0) << "FCL answers";
  } else if (shape == 2) {
    EXPECT_GT(t.band, kPoses / 1000) << "FCL answers";
  }
  EXPECT_LE(t.voxel_disagree, 5) << "of " << t.voxel << " voxel-test answers";
  // Segments: both checkers decide the band at discrete poses (at least every band_step()), so
  // a collision shorter than that along the motion can slip between them; the fast one must
  // not miss more of those than the FCL-only one (by more than one motion), and most motions
  // must be free for the comparison to mean something.
  EXPECT_GT(t.segments, kPoses / 400);
  EXPECT_GT(t.segments_free, t.segments / 2);
  EXPECT_LE(t.segment_miss, t.exact_miss + 1) << "of " << t.segments_free << " free motions";
  RecordProperty("segment_misses", t.segment_miss);
  RecordProperty("segment_misses_fcl_only", t.exact_miss);
  RecordProperty("field", t.field);
  RecordProperty("voxel", t.voxel);
  RecordProperty("band", t.band);
  RecordProperty("voxel_collision_but_fcl_free", t.voxel_disagree);
  RecordProperty("fast_collision_but_fcl_free", t.safe_disagree);
}

INSTANTIATE_TEST_SUITE_P(
    Maps, Exactness, ::testing::Combine(::testing::ValuesIn(map_names()), ::testing::Range(0, 4)),
    [](const auto& info) {
      std::string n = std::get<0>(info.param) + "_" + std::to_string(std::get<1>(info.param));
      for (char& ch : n)
        if (!std::isalnum(static_cast<unsigned char>(ch))) ch = '_';
      return n;
    });

// Where the field saturates (a vehicle wider than the field's range at fine voxels) its value
// means "at least this far": free poses are never refused, collisions never missed, at every
// resolution from 5 mm up, for a 0.5 m vehicle (the multirotor: r 0.35 + 0.15 margin) and a box.
class Saturation : public ::testing::TestWithParam<std::tuple<double, int>> {};

TEST_P(Saturation, FreeAndCollisionAgreeWithFcl) {
  const auto& [res, shape] = GetParam();
  Vehicle v = Vehicle::defaults(VehicleKind::Multirotor);
  if (shape == 1) v.shape = Shape::box(Eigen::Vector3d(0.8, 0.5, 0.3));
  v.unknown = UnknownSpace::Free;
  auto world = World::create(std::make_shared<Map>(test::blocks_map(res)), v);
  ASSERT_TRUE(world) << world.error();
  const CollisionChecker c = world->checker();
  Tally t;
  run(c, 3000, 3000 + static_cast<std::uint64_t>(shape), t);
  EXPECT_EQ(t.unsafe, 0);
  EXPECT_EQ(t.safe_disagree, 0) << "poses FCL calls free, refused by the fast path";
  EXPECT_LE(t.segment_miss, t.exact_miss + 1);
  // Both answers occur without FCL for the comparison to mean something.
  EXPECT_GT(t.agree_free, 150);
  EXPECT_GT(t.agree_collision, 30);
  RecordProperty("field", t.field);
  RecordProperty("voxel", t.voxel);
  RecordProperty("band", t.band);
}

INSTANTIATE_TEST_SUITE_P(
    Resolutions, Saturation,
    ::testing::Combine(::testing::Values(0.005, 0.02, 0.1, 0.2), ::testing::Range(0, 2)),
    [](const auto& info) {
      return std::to_string(static_cast<int>(std::lround(std::get<0>(info.param) * 1000))) + "mm_" +
             std::to_string(std::get<1>(info.param));
    });

}  // namespace
}  // namespace manobra::world
