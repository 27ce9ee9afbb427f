// manobra map: `info FILE [--vehicle V] [--no-connectivity] [--json]`, `generate KIND --out FILE
// [--seed N] [size options]` and `probe FILE x,y,z[,yaw] [--vehicle V] [--json]` and `sample FILE
// --free N [--vehicle V]
// [--seed S] [--min-separation M] [--json|--points OUT]` (world/query.h).
#include <fmt/format.h>
#include <manobra/world/connectivity.h>
#include <manobra/world/generate.h>
#include <manobra/world/map.h>
#include <manobra/world/query.h>
#include <manobra/world/world.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>

#include "commands.h"
#include "manobra/planning/binding.h"
#include "manobra/support/json.h"
#include "manobra/support/located.h"
#include "output.h"
#include "progress.h"
#include "world_options.h"

namespace manobra::cli {
namespace {

namespace mw = manobra::world;

struct MapOptions {
  std::string file;
  bool json = false;
  std::string kind;
  std::string out;
  std::string points;
  std::uint64_t seed = 1;
  double resolution = 0.0;
  std::vector<double> size;
  std::string point;  ///< probe: x,y,z[,yaw]
  std::string cache;  ///< --cache DIR
  bool no_cache = false;
  std::string vehicle = "multirotor";  ///< probe, sample: a kind or a vehicle file
  std::size_t free = 0;                ///< sample: how many places
  double separation = 0.0;             ///< sample: --min-separation
  bool connectivity = true;            ///< info: free-space connectivity for --vehicle
};

double round3(double v) {
  return std::round(v * 1000.0) / 1000.0;
}

int generate(const MapOptions& o) {
  const auto kind = mw::parse_map_kind(o.kind);
  if (!kind) {
    std::cerr << fmt::format(
        "error: unknown map kind \"{}\" (tunnel, warehouse, forest, urban, cave, maze)\n", o.kind);
    return 2;
  }
  mw::GeneratorOptions g;
  g.seed = o.seed;
  g.resolution = o.resolution;
  if (!o.size.empty()) {
    if (o.size.size() != 3) {
      std::cerr << "error: --size takes three numbers: X,Y,Z (metres)\n";
      return 2;
    }
    g.size = Eigen::Vector3d(o.size[0], o.size[1], o.size[2]);
  }
  auto made = mw::generate_map(*kind, g);
  if (!made) {
    std::cerr << "error: " << made.error() << "\n";
    return 1;
  }
  if (auto saved = made->map.save(o.out); !saved) {
    std::cerr << "error: " << saved.error().text() << "\n";
    return 1;
  }
  std::filesystem::path points_file = o.points;
  if (points_file.empty()) {
    points_file = std::filesystem::path(o.out);
    points_file.replace_extension(".points.json");
  }
  const mw::GeneratorOptions used = mw::with_defaults(*kind, g);
  nlohmann::ordered_json j;
  j["map"] = std::filesystem::path(o.out).filename().string();
  j["kind"] = std::string(mw::to_string(*kind));
  j["seed"] = o.seed;
  j["resolution"] = used.resolution;
  j["size"] = {used.size.x(), used.size.y(), used.size.z()};
  j["points"] = nlohmann::ordered_json::object();
  for (const auto& p : made->points)
    j["points"][p.name] = {round3(p.point.x()), round3(p.point.y()), round3(p.point.z())};
  if (!write_output(points_file, support::dump_json(j, 2) + "\n")) return 1;
  const mw::MapStats s = made->map.stats();
  fmt::print(
      "{}: {} map, seed {}, {} m, {:.1f} x {:.1f} x {:.1f} m, {} occupied / {} free leaves; {} "
      "points in {}\n",
      o.out, o.kind, o.seed, s.resolution, s.bounds.size().x(), s.bounds.size().y(),
      s.bounds.size().z(), s.occupied_leaves, s.free_leaves, made->points.size(),
      points_file.string());
  return 0;
}

nlohmann::ordered_json probe_json(const MapOptions& o, const mw::Vehicle& v, const mw::Probe& p) {
  const auto xyz = [](const Eigen::Vector3d& q) {
    return nlohmann::ordered_json::array({q.x(), q.y(), q.z()});
  };
  nlohmann::ordered_json j;
  j["file"] = o.file;
  j["point"] = xyz(p.point);
  j["vehicle"] = v.name;
  j["map"] = p.occupancy == mw::Occupancy::Free       ? "free"
             : p.occupancy == mw::Occupancy::Occupied ? "occupied"
                                                      : "unknown";
  j["inside"] = p.outside_distance == 0.0;
  j["outside_by"] = xyz(p.outside_by);
  j["outside_distance"] = p.outside_distance;
  j["clearance"] = p.clearance;
  j["needed"] = p.needed;
  j["state"] = std::string(mw::to_string(p.state));
  j["message"] = mw::describe_state(p);
  j["nearest"] = p.nearest ? xyz(*p.nearest) : nlohmann::ordered_json();
  j["nearest_distance"] =
      p.nearest ? nlohmann::ordered_json(p.nearest_distance) : nlohmann::ordered_json();
  j["searched_radius"] = p.searched_radius;
  j["cells_searched"] = p.cells_searched;
  j["unknown_free_would_help"] = p.unknown_free_would_help;
  j["fix"] = mw::describe_fix(p);
  return j;
}

/// The map and its world for --vehicle; nullopt after the error on stderr.
struct Loaded {
  mw::Vehicle vehicle;
  std::shared_ptr<const mw::Map> map;
  mw::World world;
  mw::OpenReport report;
};
std::optional<Loaded> load_world(const MapOptions& o) {
  const auto vehicle = mw::kind_or_file(o.vehicle);
  if (!vehicle) {
    std::cerr << "error: " << support::format_errors(vehicle.error()) << "\n";
    return std::nullopt;
  }
  auto opened = [&] {
    const LoadNotice notice(fmt::format("loading the world of {}", o.file));
    return mw::open_world(o.file, *vehicle, cache_options(o.cache, o.no_cache));
  }();
  if (!opened) {
    std::cerr << "error: " << opened.error() << "\n";
    return std::nullopt;
  }
  print_cache_warnings(opened->report, std::cerr);
  return Loaded{*vehicle, opened->map, std::move(opened->world), std::move(opened->report)};
}

/// `map prepare`: the prepared world in the cache, built unless a valid one is there.
int prepare(const MapOptions& o) {
  if (o.no_cache) {
    std::cerr << "manobra map prepare: --no-cache leaves nothing to prepare\n";
    return 2;
  }
  const auto loaded = load_world(o);
  if (!loaded) return 1;
  const mw::OpenReport& r = loaded->report;
  if (r.file.empty()) {
    std::cerr << "manobra map prepare: " << o.file << ": no prepared map written\n";
    return 1;
  }
  const bool built = r.source == mw::OpenReport::Source::Written;
  fmt::print("{} {} ({:.3f} s){}\n", built ? "prepared" : "up to date", r.file.string(), r.seconds,
             r.rebuilt_because.empty() ? "" : "; rebuilt: " + r.rebuilt_because);
  return 0;
}

/// The connectivity lines of `map info` (and its JSON object).
nlohmann::ordered_json connectivity_json(const mw::Vehicle& v, const mw::Connectivity& c) {
  const auto r3 = [](double x) { return std::round(x * 1000.0) / 1000.0; };
  nlohmann::ordered_json j;
  j["vehicle"] = v.name;
  j["step"] = r3(c.step);
  j["points"] = c.checked;
  j["free"] = c.free;
  j["components"] = c.components;
  j["largest"] = c.largest;
  const Eigen::Vector3d e = c.largest_extent.size();
  j["largest_extent"] = {r3(e.x()), r3(e.y()), r3(e.z())};
  j["fine"] = c.fine;
  return j;
}

void print_connectivity(const mw::Vehicle& v, const mw::Connectivity& c) {
  const Eigen::Vector3d e = c.largest_extent.size();
  fmt::print("free space  for the {} vehicle: {} of {} points on a {:.3f} m lattice{}\n", v.name,
             c.free, c.checked, c.step, c.fine ? "" : " (coarse: thin walls may be stepped over)");
  if (c.components == 0) {
    fmt::print("components  none: the vehicle fits nowhere in the map\n");
    return;
  }
  fmt::print(
      "components  {} connected; the largest has {} points ({:.1f} %), {:.1f} x {:.1f} x "
      "{:.1f} m\n",
      c.components, c.largest, 100.0 * static_cast<double>(c.largest) / static_cast<double>(c.free),
      e.x(), e.y(), e.z());
}

int info(const MapOptions& o) {
  std::optional<Loaded> loaded;
  std::shared_ptr<const mw::Map> map;
  if (o.connectivity) {
    loaded = load_world(o);
    if (!loaded) return 1;
    map = loaded->map;
  } else {
    auto read = mw::Map::load(o.file);
    if (!read) {
      std::cerr << "error: " << read.error().text() << "\n";
      return 1;
    }
    map = std::make_shared<const mw::Map>(std::move(*read));
  }
  std::optional<mw::Connectivity> c;
  if (loaded) c = mw::free_connectivity(loaded->world.checker());
  const mw::MapStats s = map->stats();
  const Eigen::Vector3d ext = s.bounds.size();
  if (o.json) {
    nlohmann::ordered_json j;
    j["file"] = o.file;
    j["resolution"] = s.resolution;
    const auto r6 = [](double v) { return std::round(v * 1e6) / 1e6; };
    j["bounds"] = {{"min", {r6(s.bounds.min.x()), r6(s.bounds.min.y()), r6(s.bounds.min.z())}},
                   {"max", {r6(s.bounds.max.x()), r6(s.bounds.max.y()), r6(s.bounds.max.z())}}};
    j["size"] = {r6(ext.x()), r6(ext.y()), r6(ext.z())};
    j["leaves"] = {{"occupied", s.occupied_leaves}, {"free", s.free_leaves}};
    j["voxels"] = {{"total", s.total_voxels}, {"unknown", s.unknown_voxels}};
    j["nodes"] = s.nodes;
    j["depth"] = s.depth;
    j["memory_bytes"] = s.memory_bytes;
    if (c) j["connectivity"] = connectivity_json(loaded->vehicle, *c);
    std::cout << support::dump_json(j, 2) << "\n";
    return 0;
  }
  fmt::print("file        {}\n", o.file);
  fmt::print("resolution  {} m\n", s.resolution);
  fmt::print("bounds      [{:.3f}, {:.3f}, {:.3f}] .. [{:.3f}, {:.3f}, {:.3f}] m\n",
             s.bounds.min.x(), s.bounds.min.y(), s.bounds.min.z(), s.bounds.max.x(),
             s.bounds.max.y(), s.bounds.max.z());
  fmt::print("size        {:.3f} x {:.3f} x {:.3f} m\n", ext.x(), ext.y(), ext.z());
  fmt::print("leaves      {} occupied, {} free\n", s.occupied_leaves, s.free_leaves);
  fmt::print(
      "voxels      {} in the bounds, {} unknown ({:.1f} %)\n", s.total_voxels, s.unknown_voxels,
      s.total_voxels
          ? 100.0 * static_cast<double>(s.unknown_voxels) / static_cast<double>(s.total_voxels)
          : 0.0);
  fmt::print("nodes       {} (depth {})\n", s.nodes, s.depth);
  fmt::print("memory      {:.2f} MB\n", static_cast<double>(s.memory_bytes) / 1e6);
  if (c) print_connectivity(loaded->vehicle, *c);
  return 0;
}

int probe(const MapOptions& o) {
  const auto at = planning::parse_pose(o.point);
  if (!at) {
    std::cerr << "error: " << at.error() << "\n";
    return 2;
  }
  const auto loaded = load_world(o);
  if (!loaded) return 1;
  const mw::Vehicle* vehicle = &loaded->vehicle;
  mw::ProbeOptions options;
  options.yaw = at->yaw;
  const mw::Probe p = mw::probe(*loaded->map, loaded->world.checker(), at->position, options);
  if (o.json) {
    std::cout << support::dump_json(probe_json(o, *vehicle, p), 2) << "\n";
    return 0;
  }
  fmt::print("point       {}\n", mw::format_point(p.point));
  fmt::print("map         {}\n", p.occupancy == mw::Occupancy::Free       ? "free"
                                 : p.occupancy == mw::Occupancy::Occupied ? "occupied"
                                                                          : "unknown");
  fmt::print("clearance   {:.2f} m (the {} needs {:.2f} m)\n", p.clearance, vehicle->name,
             p.needed);
  fmt::print("vehicle     {}\n", mw::describe_state(p));
  if (p.state != mw::PlaceState::Fits) fmt::print("fix         {}\n", mw::describe_fix(p));
  return 0;
}

int sample(const MapOptions& o) {
  if (o.free == 0 || o.free > mw::kMaxSamples) {
    std::cerr << fmt::format("error: --free takes 1 to {} places\n", mw::kMaxSamples);
    return 2;
  }
  if (!o.points.empty() && o.json) {
    std::cerr << "error: give --json or --points, not both\n";
    return 2;
  }
  const auto loaded = load_world(o);
  if (!loaded) return 1;
  const auto places = mw::sample_free(loaded->world.checker(), o.free, o.seed, o.separation);
  nlohmann::ordered_json j;
  j["map"] = std::filesystem::path(o.file).filename().string();
  j["vehicle"] = loaded->vehicle.name;
  j["seed"] = o.seed;
  j["min_separation"] = o.separation;
  j["points"] = nlohmann::ordered_json::object();
  for (std::size_t i = 0; i < places.size(); ++i)
    j["points"][fmt::format("free_{}", i + 1)] = {places[i].x(), places[i].y(), places[i].z()};
  if (o.json) {
    std::cout << support::dump_json(j, 2) << "\n";
  } else if (!o.points.empty()) {
    if (!write_output(o.points, support::dump_json(j, 2) + "\n")) return 1;
    fmt::print("{}: {} free places for the {}\n", o.points, places.size(), loaded->vehicle.name);
  } else {
    for (std::size_t i = 0; i < places.size(); ++i)
      fmt::print("free_{}  {}\n", i + 1, mw::format_point(places[i]));
  }
  if (places.size() < o.free) {
    std::cerr << fmt::format("error: only {} of {} free places found ({} tries)\n", places.size(),
                             o.free, o.free * mw::kTriesPerSample);
    return 1;
  }
  return 0;
}

}  // namespace

Runner setup_map(CLI::App& map) {
  auto o = std::make_shared<MapOptions>();
  map.require_subcommand(1);
  CLI::App* info_cmd =
      map.add_subcommand("info",
                         "Print a map's resolution, bounds, leaf counts, memory and how its free "
                         "space for a vehicle falls into connected parts");
  info_cmd->add_option("FILE", o->file, "OctoMap file (.bt or .ot)")->required();
  info_cmd->add_flag("--json", o->json, "Print JSON");
  info_cmd->add_option("--vehicle", o->vehicle, "vehicle kind or file the connectivity is for")
      ->type_name("KIND|FILE")
      ->capture_default_str();
  info_cmd->add_flag("!--no-connectivity", o->connectivity,
                     "Do not build the vehicle's world to count its connected free space");
  CLI::App* gen = map.add_subcommand(
      "generate", "Generate a deterministic world (writes FILE and FILE's .points.json)");
  gen->add_option("KIND", o->kind, "tunnel, warehouse, forest, urban, cave or maze")->required();
  gen->add_option("--out", o->out, "Output map (.bt, or .ot for the full format)")->required();
  gen->add_option("--seed", o->seed, "Random seed (same seed, same bytes)");
  gen->add_option("--resolution", o->resolution, "Voxel size in metres (default per kind)");
  gen->add_option("--size", o->size, "Extent X,Y,Z in metres (default per kind)")
      ->delimiter(',')
      ->expected(3);
  gen->add_option("--points", o->points, "Named points file (default: OUT with .points.json)");
  CLI::App* probe_cmd = map.add_subcommand(
      "probe",
      "Say what a place is for a vehicle: free, occupied, unknown or outside the bounds, "
      "its clearance and the nearest free place");
  probe_cmd->add_option("FILE", o->file, "OctoMap file (.bt or .ot)")->required();
  probe_cmd->add_option("POINT", o->point, "x,y,z[,yaw degrees]")->required();
  probe_cmd->add_option("--vehicle", o->vehicle, "vehicle kind or vehicle file")
      ->type_name("KIND|FILE")
      ->capture_default_str();
  probe_cmd->add_flag("--json", o->json, "Print JSON");
  CLI::App* sample_cmd = map.add_subcommand(
      "sample", "N free places for a vehicle, spread out, as a named points file (free_1, ...)");
  sample_cmd->add_option("FILE", o->file, "OctoMap file (.bt or .ot)")->required();
  sample_cmd->add_option("--free", o->free, "how many places")->required();
  sample_cmd->add_option("--vehicle", o->vehicle, "vehicle kind or vehicle file")
      ->type_name("KIND|FILE")
      ->capture_default_str();
  sample_cmd->add_option("--seed", o->seed, "random seed (same seed, same places)")
      ->capture_default_str();
  sample_cmd->add_option("--min-separation", o->separation, "metres between any two places")
      ->check(CLI::Range(0.0, 1e6));
  sample_cmd->add_flag("--json", o->json, "Print the points file's JSON");
  sample_cmd->add_option("--points", o->points, "Write the points file here")->type_name("OUT");
  CLI::App* prepare_cmd = map.add_subcommand(
      "prepare",
      "Build a map's prepared world for a vehicle (distance field, surface masks, bounds) into "
      "the cache, where run, check, batch and bench find it");
  prepare_cmd->add_option("FILE", o->file, "OctoMap file (.bt or .ot)")->required();
  prepare_cmd->add_option("--vehicle", o->vehicle, "vehicle kind or vehicle file")
      ->type_name("KIND|FILE")
      ->capture_default_str();
  for (CLI::App* c : {info_cmd, probe_cmd, sample_cmd, prepare_cmd})
    add_cache_options(*c, o->cache, o->no_cache);
  return [o, info_cmd, gen, probe_cmd, sample_cmd, prepare_cmd]() {
    if (prepare_cmd->parsed()) return prepare(*o);
    if (info_cmd->parsed()) return info(*o);
    if (gen->parsed()) return generate(*o);
    if (probe_cmd->parsed()) return probe(*o);
    if (sample_cmd->parsed()) return sample(*o);
    return 2;
  };
}

}  // namespace manobra::cli
