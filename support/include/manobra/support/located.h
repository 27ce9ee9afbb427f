// One error type for every reader of a located text (specs, vehicles, scenarios, points): the
// file, the 1-based line and column, the message; and one way to print it.
//
// Thread-safety: plain values.
#pragma once

#include <string>
#include <vector>

namespace manobra::support {

struct LocatedError {
  std::string file;
  int line = 0;    ///< 1-based; 0 when the error concerns the whole file
  int column = 0;  ///< 1-based
  std::string message;
};

using LocatedErrors = std::vector<LocatedError>;

/// "file:line:col: message", or "file: message" when the error has no place.
std::string format_error(const LocatedError& e);

/// Each error formatted, one a line (each line ends with '\n').
std::string format_errors(const LocatedErrors& errors);

}  // namespace manobra::support
