// The seed's .log lines.
#include "manobra/mission/diagnostics.h"

#include <fmt/format.h>

#include "manobra/support/text.h"

namespace manobra::mission {

std::string_view code_tag(Code code) {
  switch (code) {
    case Code::LF:
      return "<LF>";
    case Code::CM:
      return "<CM>";
    case Code::R:
      return "<R>";
    case Code::AV:
      return "<AV>";
    case Code::TJPM:
      return "<TJPM>";
    case Code::MAP:
      return "<MAP>";
  }
  return "<?>";
}

std::string format_diagnostic(const Diagnostic& d) {
  std::string line = fmt::format("{} {}:{}:{}: {}", code_tag(d.code), d.where.file, d.where.line,
                                 d.where.column, d.message);
  for (std::size_t i = 0; i < d.included_from.size(); ++i) {
    const Location& at = d.included_from[i];
    line +=
        fmt::format("{}{}:{}:{}", i == 0 ? " (included from " : ", ", at.file, at.line, at.column);
  }
  if (!d.included_from.empty()) line += ')';
  return support::escape_non_utf8(line);
}

}  // namespace manobra::mission
