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

  {
    auto* sub = app.add_subcommand("check", "load and validate missions; write their .log");
    add(sub, manobra::cli::setup_check(*sub));
  }
  {
    auto* sub = app.add_subcommand("graph", "draw a mission's graph (dot, svg or mermaid)");
    add(sub, manobra::cli::setup_graph(*sub));
  }
  {
    auto* sub = app.add_subcommand("list-actions", "the registered actions and their parameters");
    add(sub, manobra::cli::setup_list_actions(*sub));
  }
  {
    auto* sub =
        app.add_subcommand("list-transitions", "the registered transitions and their parameters");
    add(sub, manobra::cli::setup_list_transitions(*sub));
  }

  {
    auto* sub = app.add_subcommand("batch", "run batch mission tests (cases x seeds) in children");
    add(sub, manobra::cli::setup_batch(*sub));
  }
  {
    auto* sub = app.add_subcommand("bench", "benchmark planners with OMPL's Benchmark");
    add(sub, manobra::cli::setup_bench(*sub));
  }

  {
    auto* sub =
        app.add_subcommand("serve", "the service: missions over HTTP, watched live, stored");
    add(sub, manobra::cli::setup_serve(*sub));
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
