// manobra: mission manager for autonomous vehicles.
#include <CLI/CLI.hpp>
#include <map>
#include <string>

#include "commands.h"

int main(int argc, char** argv) {
  CLI::App app{"manobra: mission manager for autonomous vehicles"};
  app.set_version_flag("--version", "manobra 0.1.0");
  app.require_subcommand(1);

  std::map<CLI::App*, manobra::cli::Runner> runners;
  const auto add = [&](CLI::App* sub, manobra::cli::Runner run) { runners[sub] = std::move(run); };
  (void)add;  // subcommands register here
  {
    auto* sub = app.add_subcommand("run", "run a mission (simulated time unless --realtime)");
    add(sub, manobra::cli::setup_run(*sub));
  }
  {
    auto* sub = app.add_subcommand("map", "inspect and generate OctoMap worlds");
    add(sub, manobra::cli::setup_map(*sub));
  }

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == 0 ? 0 : 2;
  }
  for (auto& [sub, run] : runners)
    if (sub->parsed()) return run();
  return 2;
}
