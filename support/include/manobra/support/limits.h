// The physical bounds every reader applies alike.
#pragma once

#include <cstdint>

namespace manobra::support {

/// The longest time anything may name (a mission's TIME and SECONDS, a spec's limits, a
/// scenario's times): 10^9 s, so that microseconds fit in 64 bits with room to add.
constexpr double kMaxSeconds = 1e9;

/// The largest memory limit a spec may name, in MiB (1 PiB): its bytes fit in 64 bits.
constexpr std::uint64_t kMaxMemoryMib = std::uint64_t{1} << 30;

}  // namespace manobra::support
