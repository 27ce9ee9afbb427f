#include "manobra/support/located.h"

#include <fmt/format.h>

namespace manobra::support {

std::string format_error(const LocatedError& e) {
  if (e.line <= 0) return fmt::format("{}: {}", e.file, e.message);
  return fmt::format("{}:{}:{}: {}", e.file, e.line, e.column, e.message);
}

std::string format_errors(const LocatedErrors& errors) {
  std::string out;
  for (const auto& e : errors) out += format_error(e) + '\n';
  return out;
}

}  // namespace manobra::support
