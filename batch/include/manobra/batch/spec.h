// A batch spec: cases (a mission, its world and seeds) and what each run must show.
// Read from YAML or JSON; every error names file:line:col.
//
// Thread-safety: plain values; parse_spec/load_spec keep no state.
#pragma once

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <tl/expected.hpp>
#include <vector>

#include "manobra/support/located.h"

namespace manobra::batch {

/// One trace condition: an event matching `event` and every `match` key fired (or, with
/// `absent`, never fired) within [after, before).
struct TraceCondition {
  std::string event;
  std::vector<std::pair<std::string, std::string>> match;  ///< trace key → value (as text)
  std::optional<double> before;                            ///< seconds of mission time (exclusive)
  std::optional<double> after;                             ///< seconds of mission time (inclusive)
  bool absent = false;
  std::string text;  ///< how the condition reads in messages
};

/// What a run must show. Unset optionals are not checked.
struct Expectations {
  /// completed, completed with failures, aborted, timeout or failed; unset: any.
  std::optional<std::string> result{"completed"};
  std::vector<std::string> visited;        ///< maneuver paths that must be entered
  std::vector<std::string> not_visited;    ///< maneuver paths that must never be entered
  std::optional<double> max_mission_time;  ///< seconds
  std::optional<double> min_clearance;     ///< metres, over every clearance in the trace
  bool no_collision = false;               ///< no `collision` event
  std::vector<TraceCondition> trace;
};

struct Case {
  std::string name;                  ///< unique in the spec; [A-Za-z0-9_.-]+
  std::string mission;               ///< absolute path
  std::string map;                   ///< absolute path, or empty
  std::string vehicle;               ///< a kind or an absolute path, or empty
  std::string start;                 ///< "x,y,z,yaw", or empty
  std::vector<std::string> events;   ///< `--event` texts, in order
  std::vector<std::string> plugins;  ///< absolute paths
  std::vector<std::string> args;     ///< extra `manobra run` arguments, verbatim
  std::vector<std::uint64_t> seeds{0};
  double time_limit = 3600;            ///< mission time (s), `--until`
  double step = 0.01;                  ///< engine step (s)
  double wall_limit = 60;              ///< wall time (s) before the child is killed
  std::uint64_t memory_limit_mib = 0;  ///< RLIMIT_AS of the child; 0: none
  Expectations expect;
  std::string where;  ///< file:line:col of the case
};

struct Spec {
  std::string file;  ///< as given
  std::vector<Case> cases;
  std::uint64_t hash =
      0;  ///< support::fnv1a of the spec's bytes (merge checks shards share a spec)
};

/// Every error of the file, located (support::format_error prints them).
using SpecResult = tl::expected<Spec, support::LocatedErrors>;

/// Parses `text` as the spec `file`; relative paths resolve against `base_dir`.
SpecResult parse_spec(std::string_view text, const std::string& file,
                      const std::filesystem::path& base_dir);

/// Reads and parses a spec file; relative paths resolve against its directory.
SpecResult load_spec(const std::filesystem::path& file);

}  // namespace manobra::batch
