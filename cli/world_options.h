// What `run` and `check` share about the world a mission flies over: the options that name it
// (--map, --vehicle, --start, --points, parsed alike) and the feasibility findings as .log lines.
#pragma once

#include <CLI/CLI.hpp>
#include <ostream>
#include <string>

#include "manobra/planning/binding.h"
#include "manobra/planning/feasibility.h"

namespace manobra::cli {

/// The world's options as given; `binding()` makes the binding's options from them.
struct WorldArgs {
  planning::BindingOptions world;
  std::string start;   ///< --start x,y,z[,yaw]
  std::string points;  ///< --points FILE
  std::string cache;   ///< --cache DIR
  bool no_cache = false;

  planning::BindingOptions binding() const;
};

/// Adds --map, --vehicle, --start, --points, --cache and --no-cache to `sub`.
void add_world_options(CLI::App& sub, WorldArgs& args);
/// Adds --cache DIR and --no-cache (where prepared worlds are kept) to `sub`.
void add_cache_options(CLI::App& sub, std::string& cache, bool& no_cache);
/// The cache's options from --cache and --no-cache.
world::CacheOptions cache_options(const std::string& cache, bool no_cache);
/// "manobra: warning: …" lines for what the cache could not do.
void print_cache_warnings(const world::OpenReport& report, std::ostream& err);

/// One line per finding (`<CODE> file:line:col: …`, then `warning: …`), each ending in '\n'.
std::string feasibility_lines(const planning::Feasibility& f);

}  // namespace manobra::cli
