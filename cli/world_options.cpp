#include "world_options.h"

namespace manobra::cli {

planning::BindingOptions WorldArgs::binding() const {
  planning::BindingOptions b = world;
  if (!start.empty()) b.start = start;
  if (!points.empty()) b.points = std::filesystem::path(points);
  b.cache = cache_options(cache, no_cache);
  return b;
}

void add_cache_options(CLI::App& sub, std::string& cache, bool& no_cache) {
  auto* dir = sub.add_option("--cache", cache,
                             "keep prepared maps in DIR (default $XDG_CACHE_HOME/manobra, else "
                             "~/.cache/manobra)")
                  ->type_name("DIR");
  sub.add_flag("--no-cache", no_cache,
               "build the map's world in memory; read and write no prepared map")
      ->excludes(dir);
}

world::CacheOptions cache_options(const std::string& cache, bool no_cache) {
  world::CacheOptions c;
  c.enabled = !no_cache;
  c.dir = cache;
  return c;
}

void print_cache_warnings(const world::OpenReport& report, std::ostream& err) {
  for (const auto& w : report.warnings) err << "manobra: warning: " << w << '\n';
}

void add_world_options(CLI::App& sub, WorldArgs& args) {
  sub.add_option("--map", args.world.map, "bind the mission to this OctoMap (.bt/.ot)")
      ->type_name("FILE")
      ->check(CLI::ExistingFile);
  sub.add_option("--vehicle", args.world.vehicle, "vehicle kind or vehicle file (with --map)")
      ->type_name("KIND|FILE")
      ->capture_default_str();
  sub.add_option("--start", args.start, "start pose x,y,z[,yaw degrees] (with --map)")
      ->type_name("X,Y,Z[,YAW]");
  sub.add_option("--points", args.points,
                 "named points file (JSON {\"points\": {NAME: [x, y, z]}}) instead of the map's "
                 "FILE.points.json (with --map)")
      ->type_name("FILE");
  add_cache_options(sub, args.cache, args.no_cache);
}

std::string feasibility_lines(const planning::Feasibility& f) {
  std::string lines;
  for (const auto& d : f.errors) lines += mission::format_diagnostic(d) + '\n';
  for (const auto& w : f.warnings) lines += mission::format_warning(w) + '\n';
  return lines;
}

}  // namespace manobra::cli
