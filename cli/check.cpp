// `manobra check FILE… [--log PATH] [--root DIR] [--json] [--werror] [--plugin LIB…]`
// Loads and validates each mission; writes its .log (the seed's error lines, then the mission
// graph's `warning:` lines) beside it, prints the same lines to stderr, or the diagnostics and
// warnings as JSON on stdout. A clean file gets one line on stdout:
// `FILE: ok (N maneuvers, M sequences[, K warnings])` (N counts sub-maneuvers too).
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
#include "manobra/support/json.h"
#include "mission_log.h"
#include "output.h"
#include "plugins.h"

namespace manobra::cli {
namespace {

namespace fs = std::filesystem;
using namespace manobra::mission;

struct CheckArgs {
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
  Registry registry;
  if (!make_registry(a.plugins, registry, std::cerr)) return 1;
  const std::optional<fs::path> root =
      a.root.empty() ? std::nullopt : std::optional<fs::path>(a.root);
  std::string shared_log;  // with --log: every file's lines, written once at the end
  bool errors = false;
  nlohmann::json report = nlohmann::json::array();
  for (const auto& file : a.files) {
    const LoadResult r = load_mission_file(file, registry, root);
    const MissionLog log = mission_log(r);
    const std::string& lines = log.lines;
    const fs::path log_path = a.log.empty() ? log_beside(file) : fs::path(a.log);
    if (!a.log.empty())
      shared_log += lines;
    else if (!write_mission_log(log_path, lines, r.status != LoadStatus::Ok))
      errors = true;
    if (!a.json) std::cerr << lines;
    if (!a.json && r.status == LoadStatus::Ok) {
      const auto count = [](std::size_t n, std::string_view what) {
        return std::to_string(n) + " " + std::string(what) + (n == 1 ? "" : "s");
      };
      std::cout << file << ": ok (" << count(r.mission->maneuvers.size(), "maneuver") << ", "
                << count(r.mission->sequences.size(), "sequence")
                << (log.warnings.empty() ? "" : ", " + count(log.warnings.size(), "warning"))
                << ")\n";
    }
    errors |= r.status != LoadStatus::Ok || (a.werror && !log.warnings.empty());
    nlohmann::json entry = {{"file", file},
                            {"status", r.status == LoadStatus::Ok ? "ok" : "errors"},
                            {"log", log_path.string()},
                            {"diagnostics", nlohmann::json::array()}};
    for (const auto& d : r.diagnostics) entry["diagnostics"].push_back(diagnostic_json(d));
    entry["warnings"] = nlohmann::json::array();
    for (const auto& w : log.warnings) entry["warnings"].push_back(warning_json(w));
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
  return [args] { return run_check(*args); };
}

}  // namespace manobra::cli
