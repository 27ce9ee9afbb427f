// --plugin LIB… for any subcommand that needs a registry (run, check, graph, list-actions).
#pragma once

#include <CLI/CLI.hpp>
#include <ostream>
#include <string>
#include <vector>

#include "manobra/mission/registry.h"

namespace manobra::cli {

/// Adds a repeatable `--plugin LIB` option to `sub`, filling `paths`.
void add_plugin_option(CLI::App* sub, std::vector<std::string>& paths);

/// The built-ins plus every plugin in `paths`, in order. A plugin that cannot be loaded is
/// reported on `err` (one line, naming the library) and makes this return false.
/// The libraries stay loaded as long as anything created from them exists.
bool make_registry(const std::vector<std::string>& paths, mission::Registry& registry,
                   std::ostream& err);

}  // namespace manobra::cli
