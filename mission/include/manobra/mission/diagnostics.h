// Diagnostics: errors are data. The library never prints; the CLI writes the .log and the terminal.
// One diagnostic is one line of the seed's .log: `<CODE> file:line:col: message`.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace manobra::mission {

/// The seed's five error codes, and MAP for what a mission asks of its world (the feasibility
/// check of planning: places outside the map or not free for the vehicle, vehicle limits, legs
/// that cannot be planned, a planning action without a map). MAP is never one of the seed's.
enum class Code {
  LF,    ///< reading: invalid characters, malformed or misplaced elements, bad LFILE
  CM,    ///< creation in memory: duplicates in a scope, resource limits
  R,     ///< missing registration: unknown action/transition/parameter, EXEC without function
  AV,    ///< variables and values: bad TYPE/VAL, VAR after maneuvers, wrong parameter values
  TJPM,  ///< invalid maneuver to jump to
  MAP,   ///< the mission against its world (map, vehicle, named points)
};

/// "<LF>", "<CM>", "<R>", "<AV>", "<TJPM>", "<MAP>".
std::string_view code_tag(Code code);

/// A place in a mission file. Lines and columns count from 1; columns count UTF-8 code points.
struct Location {
  std::string file;  ///< path as the user named it (top file) or relative to the mission root
  std::uint32_t line = 0;
  std::uint32_t column = 0;
  friend bool operator==(const Location&, const Location&) = default;
};

struct Diagnostic {
  Code code = Code::LF;
  Location where;
  std::string message;                  ///< one line, no trailing newline
  std::vector<Location> included_from;  ///< LFILE chain, innermost first; empty for the top file
};

using Diagnostics = std::vector<Diagnostic>;

/// The .log line: `<CODE> file:line:col: message` plus ` (included from f:l:c, …)` when included.
std::string format_diagnostic(const Diagnostic& d);

/// The closest of `candidates` to `name` (the same but for case, or a small edit distance), or
/// empty when none is close.
std::string suggestion(std::string_view name, const std::vector<std::string_view>& candidates);
/// ` (did you mean "x"?)` with suggestion(), or empty when no candidate is close.
std::string did_you_mean(std::string_view name, const std::vector<std::string_view>& candidates);

}  // namespace manobra::mission
