// What `run` and `check` share about the world a mission flies over: the options that name it
// (--map, --vehicle, --start, --points, parsed alike) and the feasibility findings as .log lines.
#pragma once

#include <CLI/CLI.hpp>
#include <string>

#include "manobra/planning/binding.h"
#include "manobra/planning/feasibility.h"

namespace manobra::cli {

/// The world's options as given; `binding()` makes the binding's options from them.
struct WorldArgs {
  planning::BindingOptions world;
  std::string start;   ///< --start x,y,z[,yaw]
  std::string points;  ///< --points FILE

  planning::BindingOptions binding() const;
};

/// Adds --map, --vehicle, --start and --points to `sub`.
void add_world_options(CLI::App& sub, WorldArgs& args);

/// One line per finding (`<CODE> file:line:col: …`, then `warning: …`), each ending in '\n'.
std::string feasibility_lines(const planning::Feasibility& f);

}  // namespace manobra::cli
