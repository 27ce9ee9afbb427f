// Sharding: which jobs a shard runs. Round-robin over the full job list (cases in spec order,
// seeds in listed order): shard I of N runs the jobs whose index k has k mod N == I. Seeds come
// from the case, never from the shard, so the union of the N shards is the single run.
#pragma once

#include <functional>
#include <optional>
#include <string>
#include <tl/expected.hpp>
#include <vector>

#include "manobra/batch/job.h"

namespace manobra::batch {

struct Shard {
  std::size_t index = 0;
  std::size_t count = 1;
  std::string source;  ///< where it came from: "options", "SLURM_ARRAY_TASK_ID", …, "none"
};

/// Reads an environment variable (getenv in production; a map in tests).
using EnvLookup = std::function<std::optional<std::string>(const std::string&)>;

/// Options first, then SLURM_ARRAY_TASK_ID (− SLURM_ARRAY_TASK_MIN) / SLURM_ARRAY_TASK_COUNT,
/// JOB_COMPLETION_INDEX with MANOBRA_SHARD_COUNT (or the count option), GTEST_SHARD_INDEX /
/// GTEST_TOTAL_SHARDS; otherwise shard 0 of 1. Error: a message naming the bad value.
tl::expected<Shard, std::string> resolve_shard(std::optional<std::size_t> index_option,
                                               std::optional<std::size_t> count_option,
                                               const EnvLookup& env);

std::vector<Job> select_shard(const std::vector<Job>& jobs, const Shard& shard);

}  // namespace manobra::batch
