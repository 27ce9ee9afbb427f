// Which slice of a job list a process runs: the shard index and count, from options or from the
// scheduler's environment (Slurm job arrays, Kubernetes indexed jobs, gtest sharding). Shared by
// `manobra batch` and `manobra bench`, which each slice their own list round-robin.
//
// Thread-safety: plain values; resolve_shard keeps no state (process_environment reads getenv).
#pragma once

#include <cstddef>
#include <functional>
#include <optional>
#include <string>
#include <tl/expected.hpp>

namespace manobra::support {

struct Shard {
  std::size_t index = 0;
  std::size_t count = 1;
  std::string source;  ///< where it came from: "options", "SLURM_ARRAY_TASK_ID", …, "none"
};

/// Reads an environment variable (getenv in production; a map in tests).
using EnvLookup = std::function<std::optional<std::string>(const std::string&)>;

/// The process's own environment (getenv).
EnvLookup process_environment();

/// Options first, then SLURM_ARRAY_TASK_ID (− SLURM_ARRAY_TASK_MIN) / SLURM_ARRAY_TASK_COUNT,
/// JOB_COMPLETION_INDEX with MANOBRA_SHARD_COUNT (or the count option), GTEST_SHARD_INDEX /
/// GTEST_TOTAL_SHARDS; otherwise shard 0 of 1. Error: a message naming the bad value.
tl::expected<Shard, std::string> resolve_shard(std::optional<std::size_t> index_option,
                                               std::optional<std::size_t> count_option,
                                               const EnvLookup& env);

/// Whether the item at `index` of the full list is this shard's (round-robin: index mod count).
inline bool in_shard(std::size_t index, const Shard& shard) {
  return shard.count <= 1 || index % shard.count == shard.index;
}

}  // namespace manobra::support
