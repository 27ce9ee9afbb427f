// Prepared worlds: a world read back from its prepared file answers every query as the world
// built from the map does; stale, truncated and corrupt files are rebuilt, never trusted; a
// changed map gets a new key; a cache that cannot be used is a warning, not an error.
#include <gtest/gtest.h>
#include <manobra/world/prepared.h>

#include <fstream>
#include <random>

#include "temp_dir.h"
#include "test_maps.h"

namespace manobra::world {
namespace {

namespace fs = std::filesystem;
using manobra::test::TempDir;
using Source = OpenReport::Source;

double uniform(std::mt19937_64& rng, double lo, double hi) {
  return lo + (hi - lo) * static_cast<double>(rng() >> 11) * 0x1.0p-53;
}

Point random_point(std::mt19937_64& rng, const Aabb& b) {
  const Eigen::Vector3d pad = Eigen::Vector3d::Constant(0.5);
  const Point lo = b.min - pad, hi = b.max + pad;
  return {uniform(rng, lo.x(), hi.x()), uniform(rng, lo.y(), hi.y()), uniform(rng, lo.z(), hi.z())};
}

OpenedWorld open(const fs::path& map, const Vehicle& v, const fs::path& dir, bool enabled = true) {
  CacheOptions cache;
  cache.enabled = enabled;
  cache.dir = dir;
  auto w = open_world(map, v, cache);
  EXPECT_TRUE(w) << (w ? "" : w.error());
  return std::move(*w);
}

void flip_byte(const fs::path& file, std::uint64_t at) {
  std::fstream f(file, std::ios::in | std::ios::out | std::ios::binary);
  f.seekg(static_cast<std::streamoff>(at));
  char c = 0;
  f.read(&c, 1);
  c = static_cast<char>(c ^ 0x10);
  f.seekp(static_cast<std::streamoff>(at));
  f.write(&c, 1);
}

// Every query of the two worlds and maps, on the same random points and poses.
void expect_same(const OpenedWorld& a, const OpenedWorld& b, std::uint64_t seed, int points) {
  ASSERT_EQ(a.map->resolution(), b.map->resolution());
  const Aabb ba = a.map->bounds(), bb = b.map->bounds();
  ASSERT_EQ(ba.min, bb.min);
  ASSERT_EQ(ba.max, bb.max);
  const CollisionChecker ca = a.world.checker(), cb = b.world.checker();
  ASSERT_EQ(ca.bounds().min, cb.bounds().min);
  ASSERT_EQ(ca.field_stats().max_distance, cb.field_stats().max_distance);
  std::mt19937_64 rng(seed);
  std::uint64_t collisions = 0;
  for (int i = 0; i < points; ++i) {
    const Point p = random_point(rng, ba);
    const Pose pose = Pose::at(p.x(), p.y(), p.z(), uniform(rng, -3.1, 3.1));
    const Point q = p + Eigen::Vector3d(uniform(rng, -1, 1), uniform(rng, -1, 1), 0.0);
    const Pose to = Pose::at(q.x(), q.y(), q.z(), 0.0);
    ASSERT_EQ(a.map->occupancy(p), b.map->occupancy(p)) << p.transpose();
    ASSERT_EQ(ca.occupancy(p), cb.occupancy(p)) << p.transpose();
    ASSERT_EQ(ca.distance(p), cb.distance(p)) << p.transpose();
    ASSERT_EQ(ca.distance_bound(p), cb.distance_bound(p)) << p.transpose();
    const Validity v = ca.check(pose);
    ASSERT_EQ(v, cb.check(pose)) << p.transpose();
    collisions += v == Validity::Collision;
    ASSERT_EQ(ca.clearance(pose), cb.clearance(pose)) << p.transpose();
    const SegmentResult sa = ca.check_segment(pose, to), sb = cb.check_segment(pose, to);
    ASSERT_EQ(sa.validity, sb.validity) << p.transpose();
    ASSERT_EQ(sa.last_free, sb.last_free) << p.transpose();
    if (i % 8 == 0) {
      ASSERT_EQ(ca.check_exact(pose), cb.check_exact(pose)) << p.transpose();
    }
    const Eigen::Vector3d dir(uniform(rng, -1, 1), uniform(rng, -1, 1), uniform(rng, -1, 1));
    const RayHit ra = ca.cast_ray(p, dir, 5.0), rb = cb.cast_ray(p, dir, 5.0);
    ASSERT_EQ(ra.hit, rb.hit);
    ASSERT_EQ(ra.point, rb.point);
  }
  // The points are neither all free nor all in collision.
  EXPECT_GT(collisions, static_cast<std::uint64_t>(points / 20));
  EXPECT_LT(collisions, static_cast<std::uint64_t>(points - points / 20));
}

TEST(Prepared, AnswersEveryQueryAsTheLoadedMap) {
  TempDir tmp("prepared");
  const fs::path map = test::source_dir() / "maps" / "warehouse.bt";
  for (const auto kind : {VehicleKind::Multirotor, VehicleKind::Ground}) {
    Vehicle v = Vehicle::defaults(kind);
    for (const auto unknown : {UnknownSpace::Occupied, UnknownSpace::Free}) {
      v.unknown = unknown;
      const OpenedWorld built = open(map, v, {}, false);
      EXPECT_EQ(built.report.source, Source::Built);
      EXPECT_TRUE(built.report.file.empty());
      const OpenedWorld written = open(map, v, tmp.path());
      EXPECT_EQ(written.report.source, Source::Written);
      const OpenedWorld prepared = open(map, v, tmp.path());
      ASSERT_EQ(prepared.report.source, Source::Prepared);
      EXPECT_EQ(prepared.report.file, written.report.file);
      expect_same(built, prepared, 7 + static_cast<int>(unknown),
                  kind == VehicleKind::Ground ? 600 : 3000);
      // The map's tree is read only for what needs it; then its stats are the map's own.
      EXPECT_EQ(built.map->stats().occupied_leaves, prepared.map->stats().occupied_leaves);
    }
  }
}

TEST(Prepared, RoomMapAtFineResolution) {
  TempDir tmp("prepared");
  const fs::path map = tmp / "blocks.bt";
  ASSERT_TRUE(test::blocks_map(0.02).save(map));
  const Vehicle v = test::sphere(0.3, UnknownSpace::Free);
  const OpenedWorld built = open(map, v, {}, false);
  open(map, v, tmp / "cache");
  const OpenedWorld prepared = open(map, v, tmp / "cache");
  ASSERT_EQ(prepared.report.source, Source::Prepared);
  expect_same(built, prepared, 3, 3000);
}

// Each damage in turn: the file is not used but rebuilt, and then it is valid again.
TEST(Prepared, StaleTruncatedOrCorruptFilesAreRebuilt) {
  TempDir tmp("prepared");
  const fs::path map = test::source_dir() / "maps" / "warehouse.bt";
  const Vehicle v = Vehicle::defaults(VehicleKind::Multirotor);
  const fs::path file = open(map, v, tmp.path()).report.file;
  ASSERT_TRUE(fs::is_regular_file(file));
  const auto size = fs::file_size(file);
  struct Damage {
    std::string name;
    std::function<void()> apply;
    std::string why;
  };
  const std::vector<Damage> damages = {
      {"flipped payload byte", [&] { flip_byte(file, size / 2); }, "corrupt"},
      {"flipped last byte", [&] { flip_byte(file, size - 1); }, "corrupt"},
      {"flipped header byte", [&] { flip_byte(file, 100); }, ""},
      {"wrong magic", [&] { flip_byte(file, 0); }, "magic"},
      {"other builder version", [&] { flip_byte(file, 12); }, "builder version"},
      {"other format version", [&] { flip_byte(file, 8); }, "format version"},
      {"truncated", [&] { fs::resize_file(file, size - 4096); }, "bytes, not"},
      {"truncated to a few bytes", [&] { fs::resize_file(file, 10); }, "truncated"},
      {"empty", [&] { fs::resize_file(file, 0); }, "truncated"},
      {"grown", [&] { fs::resize_file(file, size + 64); }, "bytes, not"},
  };
  for (const auto& d : damages) {
    SCOPED_TRACE(d.name);
    d.apply();
    const OpenedWorld again = open(map, v, tmp.path());
    EXPECT_EQ(again.report.source, Source::Written);
    EXPECT_FALSE(again.report.rebuilt_because.empty());
    EXPECT_NE(again.report.rebuilt_because.find(d.why), std::string::npos)
        << again.report.rebuilt_because;
    EXPECT_EQ(fs::file_size(file), size);
    EXPECT_EQ(open(map, v, tmp.path()).report.source, Source::Prepared);
  }
}

TEST(Prepared, KeyFollowsTheMapAndTheParameters) {
  TempDir tmp("prepared");
  const fs::path map = tmp / "room.bt";
  Map room = test::room_map();
  ASSERT_TRUE(room.save(map));
  const Vehicle small = test::sphere(0.2);
  const fs::path first = open(map, small, tmp / "cache").report.file;
  // Another vehicle radius or unknown-space policy: another file.
  const OpenedWorld big = open(map, test::sphere(0.6), tmp / "cache");
  EXPECT_EQ(big.report.source, Source::Written);
  EXPECT_NE(big.report.file, first);
  const OpenedWorld free = open(map, test::sphere(0.2, UnknownSpace::Free), tmp / "cache");
  EXPECT_NE(free.report.file, first);
  EXPECT_NE(free.report.file, big.report.file);
  // The map changes: a new key, and the world is the new map's.
  room.set_box(Aabb{Point(1.0, 1.0, 0.5), Point(1.4, 1.4, 1.5)}, Occupancy::Occupied);
  room.prune();
  ASSERT_TRUE(room.save(map));
  const OpenedWorld changed = open(map, small, tmp / "cache");
  EXPECT_EQ(changed.report.source, Source::Written);
  EXPECT_NE(changed.report.file, first);
  EXPECT_EQ(changed.world.checker().check(Pose::at(1.2, 1.2, 1.0, 0)), Validity::Collision);
  EXPECT_EQ(open(map, small, tmp / "cache").report.source, Source::Prepared);
}

// A prepared world whose map file changed after it was opened reads nothing from the new file:
// what FCL decides is then closed, never called free.
TEST(Prepared, MapChangedUnderAPreparedWorldIsClosed) {
  TempDir tmp("prepared");
  const fs::path map = tmp / "room.bt";
  ASSERT_TRUE(test::room_map().save(map));
  Vehicle box = Vehicle::defaults(VehicleKind::Ground);
  const Pose inside = Pose::at(1.5, 1.5, 1.5, 0);
  ASSERT_EQ(open(map, box, tmp / "cache").world.checker().check_exact(inside), Validity::Free);
  const OpenedWorld prepared = open(map, box, tmp / "cache");
  ASSERT_EQ(prepared.report.source, Source::Prepared);
  ASSERT_TRUE(Map(0.1).save(map));
  EXPECT_EQ(prepared.world.checker().check_exact(inside), Validity::Collision);
}

TEST(Prepared, NoCacheWritesNothing) {
  TempDir tmp("prepared");
  const fs::path map = test::source_dir() / "maps" / "warehouse.bt";
  const OpenedWorld w = open(map, Vehicle::defaults(VehicleKind::Multirotor), tmp / "c", false);
  EXPECT_EQ(w.report.source, Source::Built);
  EXPECT_TRUE(w.report.warnings.empty());
  EXPECT_FALSE(fs::exists(tmp / "c"));
}

TEST(Prepared, UnusableCacheDirectoryIsAWarning) {
  TempDir tmp("prepared");
  const fs::path map = test::source_dir() / "maps" / "warehouse.bt";
  manobra::test::write_file(tmp / "plain", "a file, not a directory\n");
  const OpenedWorld w = open(map, Vehicle::defaults(VehicleKind::Multirotor), tmp / "plain" / "c");
  EXPECT_EQ(w.report.source, Source::Built);
  ASSERT_EQ(w.report.warnings.size(), 1u);
  EXPECT_NE(w.report.warnings[0].find("going on without a cache"), std::string::npos);
  EXPECT_EQ(w.world.checker().check(Pose::at(-100, -100, -100, 0)), Validity::Collision);
}

TEST(Prepared, DefaultDirectoryFollowsXdgThenHome) {
  const char* xdg = std::getenv("XDG_CACHE_HOME");
  const std::string saved = xdg != nullptr ? xdg : "";
  ::setenv("XDG_CACHE_HOME", "/somewhere/cache", 1);
  EXPECT_EQ(default_cache_dir(), fs::path("/somewhere/cache/manobra"));
  ::unsetenv("XDG_CACHE_HOME");
  if (const char* home = std::getenv("HOME"); home != nullptr && *home != '\0') {
    EXPECT_EQ(default_cache_dir(), fs::path(home) / ".cache" / "manobra");
  }
  if (xdg != nullptr) ::setenv("XDG_CACHE_HOME", saved.c_str(), 1);
}

}  // namespace
}  // namespace manobra::world
