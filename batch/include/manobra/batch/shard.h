// Sharding: which jobs a shard runs (the shard itself comes from support/shard.h). Round-robin
// over the full job list (cases in spec order, seeds in listed order): shard I of N runs the jobs
// whose index k has k mod N == I. Seeds come from the case, never from the shard, so the union of
// the N shards is the single run.
#pragma once

#include <vector>

#include "manobra/batch/job.h"
#include "manobra/support/shard.h"

namespace manobra::batch {

using support::EnvLookup;
using support::resolve_shard;
using support::Shard;

std::vector<Job> select_shard(const std::vector<Job>& jobs, const Shard& shard);

}  // namespace manobra::batch
