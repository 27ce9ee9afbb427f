// Shared by the spec parser's files.
#pragma once

#include <cstdint>

#include "manobra/batch/spec.h"
#include "manobra/support/limits.h"
#include "manobra/support/reader.h"

namespace manobra::batch::detail {

/// Upper bounds of a spec's times (as a mission's own) and memory limits (1 PiB).
constexpr double kMaxSeconds = 1e9;
constexpr std::uint64_t kMaxMemoryMib = std::uint64_t{1} << 30;

/// Case fields over `defaults` (already parsed).
Case parse_case(support::Reader& r, const support::Node& node, const Case& defaults,
                bool is_defaults);

}  // namespace manobra::batch::detail
