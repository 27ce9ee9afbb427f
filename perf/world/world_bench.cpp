// Collision checking speed: the distance-field checker against FCL alone on the same poses, on
// the real maps (../shared/maps when present) and the shipped generated ones; field build time
// and memory, including an Atlas-size map (200 x 170 x 10 m at 0.2 m); a box and a capsule on
// the poses the exact shape-vs-voxel test decides.
#include <benchmark/benchmark.h>
#include <manobra/world/generate.h>
#include <manobra/world/world.h>
#include <sys/resource.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <map>
#include <memory>
#include <random>

namespace mw = manobra::world;
namespace fs = std::filesystem;

namespace {

struct Case {
  std::string name;
  fs::path path;
  std::shared_ptr<mw::Map> map;
  std::shared_ptr<mw::World> world;
  std::vector<mw::Pose> poses;
  std::vector<mw::Pose> field_poses;  // the poses the distance field decides alone
  std::vector<mw::Pose> voxel_poses;  // the poses the surface-voxel test decides
  std::vector<std::pair<mw::Pose, mw::Pose>> segments;
};

double uniform(std::mt19937_64& rng) {
  return static_cast<double>(rng() >> 11) * 0x1.0p-53;
}

mw::Vehicle sphere_vehicle() {
  return mw::Vehicle::defaults(mw::VehicleKind::Multirotor);
}

Case& prepare(Case& c) {
  if (c.world) return c;
  auto map = mw::Map::load(c.path);
  if (!map) throw std::runtime_error(map.error().text());
  c.map = std::make_shared<mw::Map>(std::move(*map));
  auto world = mw::World::create(c.map, sphere_vehicle());
  if (!world) throw std::runtime_error(world.error());
  c.world = std::make_shared<mw::World>(std::move(*world));
  // Poses a sampling planner would draw: uniform in the map's bounds, random yaw.
  std::mt19937_64 rng(12345);
  const mw::Aabb b = c.map->bounds();
  const auto draw = [&] {
    const Eigen::Vector3d u(uniform(rng), uniform(rng), uniform(rng));
    return mw::Pose::from_yaw(b.min + b.size().cwiseProduct(u), uniform(rng) * 2 * M_PI);
  };
  for (int i = 0; i < 8192; ++i) c.poses.push_back(draw());
  const mw::CollisionChecker checker = c.world->checker();
  for (const auto& p : c.poses) {
    mw::CheckCounters n;
    checker.check(p, &n);
    if (n.exact == 0 && n.voxel == 0) c.field_poses.push_back(p);
    if (n.voxel > 0) c.voxel_poses.push_back(p);
  }
  for (auto* v : {&c.field_poses, &c.voxel_poses})
    while (v->size() & (v->size() - 1)) v->pop_back();  // a power of 2
  // Short motions (planner edges up to 2 m) starting from free poses.
  while (c.segments.size() < 512) {
    const mw::Pose a = draw();
    if (checker.check(a) != mw::Validity::Free) continue;
    Eigen::Vector3d d(uniform(rng) - 0.5, uniform(rng) - 0.5, uniform(rng) - 0.5);
    d = d.normalized() * (0.5 + 1.5 * uniform(rng));
    c.segments.emplace_back(a, mw::Pose::from_yaw(a.position + d, uniform(rng) * 2 * M_PI));
  }
  return c;
}

enum class Subset { Uniform, Field, Voxel };

// check() (fast) or check_exact() over `poses` (a power of 2 of them), round and round.
void time_checks(benchmark::State& state, const mw::CollisionChecker& checker,
                 const std::vector<mw::Pose>& poses, bool fast) {
  if (poses.empty()) {
    state.SkipWithError("no such poses");
    return;
  }
  mw::CheckCounters n;
  std::size_t i = 0, free_count = 0;
  for (auto _ : state) {
    const mw::Pose& p = poses[i++ & (poses.size() - 1)];
    const mw::Validity v = fast ? checker.check(p, &n) : checker.check_exact(p, &n);
    free_count += v == mw::Validity::Free;
    benchmark::DoNotOptimize(v);
  }
  const auto share = [&](std::uint64_t k) {
    return 100.0 * static_cast<double>(k) / static_cast<double>(n.checks);
  };
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations()));
  state.counters["free%"] =
      100.0 * static_cast<double>(free_count) / static_cast<double>(state.iterations());
  state.counters["fcl%"] = share(n.exact);
  state.counters["voxel%"] = share(n.voxel);
}

void checks(benchmark::State& state, Case* c, bool fast, Subset subset) {
  prepare(*c);
  const std::vector<mw::Pose>& poses = subset == Subset::Field   ? c->field_poses
                                       : subset == Subset::Voxel ? c->voxel_poses
                                                                 : c->poses;
  time_checks(state, c->world->checker(), poses, fast);
}

void segments(benchmark::State& state, Case* c, bool fast) {
  prepare(*c);
  const mw::CollisionChecker checker = c->world->checker();
  std::size_t i = 0, poses = 0, free_count = 0;
  for (auto _ : state) {
    const auto& s = c->segments[i++ & (c->segments.size() - 1)];
    const mw::SegmentResult r = fast ? checker.check_segment(s.first, s.second)
                                     : checker.check_segment_exact(s.first, s.second);
    poses += r.poses;
    free_count += r.validity == mw::Validity::Free;
    benchmark::DoNotOptimize(r);
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations()));
  state.counters["poses/seg"] =
      static_cast<double>(poses) / static_cast<double>(state.iterations());
  state.counters["free%"] =
      100.0 * static_cast<double>(free_count) / static_cast<double>(state.iterations());
}

// A box and a capsule (margin 0.05 m): the poses the spheres leave open, which the exact
// shape-vs-voxel test decides, checked by check() and by FCL alone (what decided them before).
mw::Vehicle shaped(mw::ShapeType type) {
  mw::Vehicle v = sphere_vehicle();
  v.shape = type == mw::ShapeType::Box ? mw::Shape::box(Eigen::Vector3d(0.7, 0.5, 0.3))
                                       : mw::Shape::capsule(0.2, 0.5);
  v.safety_margin = 0.05;
  return v;
}

void shape_checks(benchmark::State& state, Case* c, mw::ShapeType type, bool fast) {
  prepare(*c);
  static std::map<std::pair<std::string, int>, std::vector<mw::Pose>> cache;
  const mw::CollisionChecker checker = c->world->checker().for_vehicle(shaped(type));
  const auto ball = [&](double r) {
    mw::Vehicle v = sphere_vehicle();
    v.shape = mw::Shape::sphere(r);
    v.safety_margin = 0.0;
    return c->world->checker().for_vehicle(v);
  };
  const mw::CollisionChecker outer = ball(checker.shape().bounding_radius());
  const mw::CollisionChecker inner = ball(checker.shape().inscribed_radius());
  std::vector<mw::Pose>& poses = cache[{c->name, static_cast<int>(type)}];
  if (poses.empty()) {
    std::mt19937_64 rng(777);
    const mw::Aabb b = c->map->bounds();
    for (int i = 0; i < (1 << 21) && poses.size() < 4096; ++i) {
      const Eigen::Vector3d u(uniform(rng), uniform(rng), uniform(rng));
      const mw::Pose p =
          mw::Pose::from_yaw(b.min + b.size().cwiseProduct(u), uniform(rng) * 2 * M_PI);
      // Undecided by the spheres (the bounding one meets an obstacle, the inscribed one
      // does not; both are decided exactly for a sphere), and not sent to FCL.
      mw::CheckCounters n;
      checker.check(p, &n);
      if (n.exact == 0 && outer.check(p) == mw::Validity::Collision &&
          inner.check(p) == mw::Validity::Free)
        poses.push_back(p);
    }
    while (poses.size() & (poses.size() - 1)) poses.pop_back();  // a power of 2
  }
  time_checks(state, checker, poses, fast);
}

long peak_rss_kb() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return u.ru_maxrss;
}

double rss_mb() {
  long pages = 0, resident = 0;
  if (FILE* f = std::fopen("/proc/self/statm", "r")) {
    if (std::fscanf(f, "%ld %ld", &pages, &resident) != 2) resident = 0;
    std::fclose(f);
  }
  return static_cast<double>(resident) * static_cast<double>(sysconf(_SC_PAGESIZE)) / 1e6;
}

void build(benchmark::State& state, std::shared_ptr<mw::Map> map) {
  mw::FieldStats stats;
  const double before = rss_mb();
  const double peak_before = static_cast<double>(peak_rss_kb()) / 1e3;
  double held = 0.0;
  for (auto _ : state) {
    auto world = mw::World::create(map, sphere_vehicle());
    held = rss_mb() - before;
    if (!world) {
      state.SkipWithError(world.error().c_str());
      return;
    }
    stats = world->checker().field_stats();
    benchmark::DoNotOptimize(stats);
  }
  state.counters["cells_M"] = static_cast<double>(stats.cells.cast<double>().prod()) / 1e6;
  state.counters["field_MB"] = static_cast<double>(stats.field_bytes) / 1e6;
  state.counters["tree_MB"] = static_cast<double>(stats.tree_bytes) / 1e6;
  state.counters["unique_blocks%"] =
      100.0 * static_cast<double>(stats.unique_blocks) / static_cast<double>(stats.blocks);
  state.counters["world_MB"] = held;  // resident memory the built World holds
  state.counters["map_MB"] = static_cast<double>(map->stats().memory_bytes) / 1e6;
  state.counters["peak_rss_MB"] = static_cast<double>(peak_rss_kb()) / 1e3;
  state.counters["peak_before_MB"] = peak_before;
}

void update(benchmark::State& state, Case* c) {
  prepare(*c);
  const mw::Aabb b = c->map->bounds();
  const mw::Obstacle box = mw::Obstacle::box(b.center(), Eigen::Vector3d(1.0, 1.0, 1.0));
  for (auto _ : state) {
    auto id = c->world->add_obstacle(box);
    if (!id) {
      state.SkipWithError(id.error().c_str());
      return;
    }
    benchmark::DoNotOptimize(c->world->remove_obstacle(*id));
  }
  state.SetItemsProcessed(2 * static_cast<std::int64_t>(state.iterations()));
}

// A scenario's worth of obstacles: 1 000 boxes of 0.2-0.8 m at seeded places inside the map's
// bounds, added one after another to a fresh world (one run: the cost of the k-th must not grow
// with k).
void scenario(benchmark::State& state, Case* c) {
  prepare(*c);
  const mw::Aabb b = c->map->bounds();
  for (auto _ : state) {
    state.PauseTiming();
    auto world = mw::World::create(c->map, sphere_vehicle());
    if (!world) {
      state.SkipWithError(world.error().c_str());
      return;
    }
    std::mt19937_64 rng(7);
    state.ResumeTiming();
    for (int i = 0; i < 1000; ++i) {
      const Eigen::Vector3d size(0.2 + 0.6 * uniform(rng), 0.2 + 0.6 * uniform(rng),
                                 0.2 + 0.6 * uniform(rng));
      const Eigen::Vector3d room = b.size() - size - Eigen::Vector3d::Constant(0.2);
      const mw::Point centre =
          b.min + Eigen::Vector3d::Constant(0.1) + size / 2.0 +
          room.cwiseProduct(Eigen::Vector3d(uniform(rng), uniform(rng), uniform(rng)));
      auto id = world->add_obstacle(mw::Obstacle::box(centre, size));
      if (!id) {
        state.SkipWithError(id.error().c_str());
        return;
      }
    }
    state.counters["obstacles"] = static_cast<double>(world->checker().obstacle_count());
  }
}

}  // namespace

int main(int argc, char** argv) {
  static std::vector<Case> cases;
  const fs::path root = MANOBRA_SOURCE_DIR;
  for (const char* shared : {"geb079", "mbzirc_challenge3"}) {
    const fs::path p = root / ".." / "shared" / "maps" / (std::string(shared) + ".bt");
    if (fs::exists(p)) cases.push_back(Case{shared, p, {}, {}, {}, {}, {}, {}});
  }
  for (const char* kind : {"tunnel", "warehouse", "forest", "urban", "cave", "maze"})
    cases.push_back(
        Case{kind, root / "maps" / (std::string(kind) + ".bt"), {}, {}, {}, {}, {}, {}});
  cases.reserve(cases.size());
  for (auto& c : cases) {
    for (const auto& [subset, label] :
         {std::pair{Subset::Uniform, ""}, std::pair{Subset::Field, "field_decided/"},
          std::pair{Subset::Voxel, "voxel_decided/"}}) {
      benchmark::RegisterBenchmark(("check/" + std::string(label) + "fast/" + c.name).c_str(),
                                   checks, &c, true, subset);
      benchmark::RegisterBenchmark(("check/" + std::string(label) + "fcl/" + c.name).c_str(),
                                   checks, &c, false, subset);
    }
    for (const auto& [type, label] :
         {std::pair{mw::ShapeType::Box, "box"}, std::pair{mw::ShapeType::Capsule, "capsule"}}) {
      benchmark::RegisterBenchmark(
          ("shape_decided/" + std::string(label) + "/fast/" + c.name).c_str(), shape_checks, &c,
          type, true);
      benchmark::RegisterBenchmark(
          ("shape_decided/" + std::string(label) + "/fcl/" + c.name).c_str(), shape_checks, &c,
          type, false);
    }
    benchmark::RegisterBenchmark(("segment/fast/" + c.name).c_str(), segments, &c, true);
    benchmark::RegisterBenchmark(("segment/fcl/" + c.name).c_str(), segments, &c, false);
    benchmark::RegisterBenchmark(("update/box/" + c.name).c_str(), update, &c);
    benchmark::RegisterBenchmark(("scenario/1000_boxes/" + c.name).c_str(), scenario, &c)
        ->Unit(benchmark::kMillisecond)
        ->Iterations(1);
    benchmark::RegisterBenchmark(("build/" + c.name).c_str(),
                                 [&c](benchmark::State& s) {
                                   prepare(c);
                                   build(s, c.map);
                                 })
        ->Unit(benchmark::kMillisecond)
        ->Iterations(3);
  }
  // Atlas-size: 200 x 170 x 10 m at 0.2 m (42.5 M voxels), built once.
  benchmark::RegisterBenchmark("build/atlas_200x170x10_0.2",
                               [](benchmark::State& s) {
                                 static std::shared_ptr<mw::Map> atlas;
                                 if (!atlas) {
                                   mw::GeneratorOptions o;
                                   o.resolution = 0.2;
                                   o.size = Eigen::Vector3d(200, 170, 10);
                                   auto g = mw::generate_map(mw::MapKind::Warehouse, o);
                                   if (!g) {
                                     s.SkipWithError(g.error().c_str());
                                     return;
                                   }
                                   atlas = std::make_shared<mw::Map>(std::move(g->map));
                                 }
                                 build(s, atlas);
                               })
      ->Unit(benchmark::kMillisecond)
      ->Iterations(1);
  benchmark::Initialize(&argc, argv);
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
