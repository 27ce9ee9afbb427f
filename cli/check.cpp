// `manobra check FILE… [--log PATH] [--root DIR] [--json] [--werror] [--plugin LIB…]
//  [--map FILE [--vehicle V] [--points P] [--start x,y,z[,yaw]]] [--plan]`
// Loads and validates each mission; writes its .log (the seed's error lines, then the mission
// graph's `warning:` lines) beside it, prints the same lines to stderr, or the diagnostics and
// warnings as JSON on stdout. With --map (or --plan) the mission is also checked against its
// world (planning/feasibility.h): its <MAP> findings and vehicle-limit warnings join the lines;
// --plan plans every leg of the first path. A clean file gets one line on stdout:
// `FILE: ok (N maneuvers, M sequences[, K warnings][, L legs planned])` (N counts
// sub-maneuvers too).
#include <fmt/format.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <string_view>

#include "commands.h"
#include "manobra/mission/loader.h"
#include "manobra/planning/feasibility.h"
#include "manobra/support/json.h"
#include "mission_log.h"
#include "output.h"
#include "plugins.h"
#include "progress.h"
#include "world_options.h"

namespace manobra::cli {
namespace {

namespace fs = std::filesystem;
using namespace manobra::mission;

struct CheckArgs : WorldArgs {
  bool plan = false;  ///< plan every leg of the first path (needs --map)
  std::vector<std::string> files;
  std::string log;
  std::string root;
  bool json = false;
  bool werror = false;  ///< warnings count as errors for the exit code
  std::vector<std::string> plugins;
};

nlohmann::json location_json(const Location& l) {
  return {{"file", l.file}, {"line", l.line}, {"column", l.column}};
}

nlohmann::json diagnostic_json(const Diagnostic& d) {
  nlohmann::json j = location_json(d.where);
  const auto tag = code_tag(d.code);
  j["code"] = std::string(tag.substr(1, tag.size() - 2));
  j["message"] = d.message;
  j["included_from"] = nlohmann::json::array();
  for (const auto& l : d.included_from) j["included_from"].push_back(location_json(l));
  j["line_text"] = format_diagnostic(d);
  return j;
}

nlohmann::json warning_json(const Warning& w) {
  nlohmann::json j = location_json(w.where);
  j["message"] = w.message;
  j["line_text"] = format_warning(w);
  return j;
}

nlohmann::json leg_json(const planning::LegCheck& l) {
  nlohmann::json j = location_json(l.where);
  j["action"] = l.action;
  const auto xyz = [](const planning::YawPose& p) {
    return nlohmann::json::array({p.position.x(), p.position.y(), p.position.z()});
  };
  j["from"] = xyz(l.from);
  j["goal"] = xyz(l.goal);
  j["planned"] = l.planned;
  if (l.planned) {
    j["status"] = l.direct ? std::string("direct") : std::string(plan_status_name(l.status));
    j["length"] = l.length;
    j["checks"] = l.checks;
    if (!l.message.empty()) j["message"] = l.message;
  }
  return j;
}

/// The world findings of one loaded mission; nullopt (after a message) when the world cannot be
/// bound at all (the map, vehicle or points cannot be read, a bad --start).
std::optional<planning::Feasibility> world_findings(const CheckArgs& a,
                                                    const MissionModel& mission) {
  std::unique_ptr<planning::Binding> binding;
  if (!a.world.map.empty()) {
    planning::BindingOptions options = a.binding();
    options.check_start = false;  // a finding of the check, with the mission's place
    auto bound = [&] {
      const LoadNotice notice(fmt::format("loading the world of {}", a.world.map.string()));
      return planning::Binding::create(options, mission);
    }();
    if (!bound) {
      std::cerr << "manobra: " << bound.error() << '\n';
      return std::nullopt;
    }
    binding = std::move(*bound);
    print_cache_warnings(binding->open_report(), std::cerr);
  }
  planning::FeasibilityOptions options;
  options.plan = a.plan;
  return planning::check_feasibility(mission, binding.get(), options);
}

fs::path log_beside(const std::string& file) {
  return fs::path(file).replace_extension(".log");
}

/// The missions are the inputs, their .log files (or --log) the outputs: never one file. A
/// mission named twice writes its one .log twice.
bool logs_apart(const CheckArgs& a) {
  std::vector<NamedPath> inputs, outputs;
  for (const auto& file : a.files) {
    const bool again = std::any_of(inputs.begin(), inputs.end(),
                                   [&](const NamedPath& in) { return same_file(in.path, file); });
    if (again) continue;
    inputs.push_back({"the mission", file});
    if (a.log.empty()) outputs.push_back({"the .log of " + file, log_beside(file)});
  }
  if (!a.log.empty()) outputs.push_back({"--log", a.log});
  return outputs_apart(inputs, outputs);
}

int run_check(const CheckArgs& a) {
  if (!logs_apart(a)) return 2;
  if (a.world.map.empty() && (!a.start.empty() || !a.points.empty())) {
    std::cerr << "manobra: --start and --points need --map (they are places on the map)\n";
    return 2;
  }
  const bool with_world = !a.world.map.empty() || a.plan;
  Registry registry;
  if (!make_registry(a.plugins, registry, std::cerr)) return 1;
  const std::optional<fs::path> root =
      a.root.empty() ? std::nullopt : std::optional<fs::path>(a.root);
  std::string shared_log;  // with --log: every file's lines, written once at the end
  bool errors = false;
  nlohmann::json report = nlohmann::json::array();
  for (const auto& file : a.files) {
    const LoadResult r = load_mission_file(file, registry, root);
    MissionLog log = mission_log(r);
    std::optional<planning::Feasibility> world;
    if (with_world && r.mission) {
      world = world_findings(a, *r.mission);
      if (!world) return 2;
      log.lines += feasibility_lines(*world);
      log.warnings.insert(log.warnings.end(), world->warnings.begin(), world->warnings.end());
    }
    const bool failed = r.status != LoadStatus::Ok || (world && !world->ok());
    const std::string& lines = log.lines;
    const fs::path log_path = a.log.empty() ? log_beside(file) : fs::path(a.log);
    if (!a.log.empty())
      shared_log += lines;
    else if (!write_mission_log(log_path, lines, failed))
      errors = true;
    if (!a.json) std::cerr << lines;
    std::size_t planned = 0;
    if (world)
      for (const auto& l : world->legs) planned += l.planned ? 1 : 0;
    if (!a.json && !failed) {
      const auto count = [](std::size_t n, std::string_view what) {
        return std::to_string(n) + " " + std::string(what) + (n == 1 ? "" : "s");
      };
      std::cout << file << ": ok (" << count(r.mission->maneuvers.size(), "maneuver") << ", "
                << count(r.mission->sequences.size(), "sequence")
                << (log.warnings.empty() ? "" : ", " + count(log.warnings.size(), "warning"))
                << (planned == 0 ? "" : ", " + count(planned, "leg") + " planned") << ")\n";
    }
    errors |= failed || (a.werror && !log.warnings.empty());
    nlohmann::json entry = {{"file", file},
                            {"status", failed ? "errors" : "ok"},
                            {"log", log_path.string()},
                            {"diagnostics", nlohmann::json::array()}};
    for (const auto& d : r.diagnostics) entry["diagnostics"].push_back(diagnostic_json(d));
    if (world)
      for (const auto& d : world->errors) entry["diagnostics"].push_back(diagnostic_json(d));
    entry["warnings"] = nlohmann::json::array();
    for (const auto& w : log.warnings) entry["warnings"].push_back(warning_json(w));
    if (world && a.plan) {
      entry["legs"] = nlohmann::json::array();
      for (const auto& l : world->legs) entry["legs"].push_back(leg_json(l));
    }
    report.push_back(std::move(entry));
  }
  if (!a.log.empty() && !write_mission_log(a.log, shared_log, errors)) errors = true;
  // Bytes that are not UTF-8 (in a file name, an LFILE path) are written as \xHH.
  if (a.json) std::cout << support::dump_json(report, 2) << '\n';
  return errors ? 1 : 0;
}

}  // namespace

Runner setup_check(CLI::App& sub) {
  auto args = std::make_shared<CheckArgs>();
  sub.add_option("files", args->files, "mission files to check")->required()->type_name("FILE");
  sub.add_option("--log", args->log, "write the .log here (default: <stem>.log beside each file)")
      ->type_name("PATH");
  sub.add_option("--root", args->root,
                 "mission root that LFILE paths stay inside (default: each file's directory)")
      ->type_name("DIR")
      ->check(CLI::ExistingDirectory);
  sub.add_flag("--json", args->json, "print the diagnostics and warnings as JSON on stdout");
  sub.add_flag("--werror", args->werror, "exit 1 when a mission has warnings too");
  add_plugin_option(&sub, args->plugins);
  add_world_options(sub, *args);
  sub.add_flag("--plan", args->plan,
               "plan every leg of the mission's first path with the action's own budget (with "
               "--map)");
  return [args] { return run_check(*args); };
}

}  // namespace manobra::cli
