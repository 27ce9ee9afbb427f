// Shared by the batch and bench spec targets (both report support::LocatedError): every error names
// the fuzzed file, has a message and a position (0 when it concerns the whole file).
#pragma once

#include <string_view>
#include <vector>

#include "fuzz_check.h"
#include "manobra/support/located.h"

inline void check_spec_errors(const manobra::support::LocatedErrors& errors,
                              std::string_view file) {
  FUZZ_CHECK(!errors.empty());
  for (const auto& e : errors) {
    FUZZ_CHECK(e.file == file && !e.message.empty() && e.line >= 0 && e.column >= 0);
    FUZZ_CHECK(!manobra::support::format_error(e).empty());
  }
}
