// Diagnostics: errors are data. The library never prints; the CLI writes the .log and the terminal.
// One diagnostic is one line of the seed's .log: `<CODE> file:line:col: message`.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace manobra::mission {

/// The seed's five error codes.
enum class Code {
  LF,    ///< reading: invalid characters, malformed or misplaced elements, bad LFILE
  CM,    ///< creation in memory: duplicates in a scope, resource limits
  R,     ///< missing registration: unknown action/transition/parameter, EXEC without function
  AV,    ///< variables and values: bad TYPE/VAL, VAR after maneuvers, wrong parameter values
  TJPM,  ///< invalid maneuver to jump to
};

/// "<LF>", "<CM>", "<R>", "<AV>", "<TJPM>".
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

}  // namespace manobra::mission
