// The physical bounds every reader applies alike.
#pragma once

#include <cstdint>

namespace manobra::support {

/// The longest time anything may name (a mission's TIME and SECONDS, a spec's limits, a
/// scenario's times): 10^9 s, so that microseconds fit in 64 bits with room to add.
constexpr double kMaxSeconds = 1e9;

/// The largest memory limit a spec may name, in MiB (1 PiB): its bytes fit in 64 bits.
constexpr std::uint64_t kMaxMemoryMib = std::uint64_t{1} << 30;

/// The engine's step, as `manobra run --step` takes it: 1 µs (its finest time) to 60 s.
constexpr double kMinStepSeconds = 1e-6;
constexpr double kMaxStepSeconds = 60.0;

/// The most seeds one case's range may span, and the most jobs (cases times seeds) one batch
/// spec may make: each job is a child process with its own trace.
constexpr std::uint64_t kMaxSeeds = 1'000'000;
constexpr std::uint64_t kMaxJobs = 1'000'000;

}  // namespace manobra::support
