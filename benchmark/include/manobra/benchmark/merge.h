// Shards of one bench joined into one: OMPL's logs read back into experiments, and the shards'
// experiments merged run by run, so that the log, database and report written from the result
// are those of the single run (`manobra bench merge`, docs/bench.md).
//
// Thread-safety: plain functions over plain values.
#pragma once

#include <string>
#include <string_view>
#include <tl/expected.hpp>
#include <vector>

#include "manobra/benchmark/run.h"

namespace manobra::benchmark {

/// OMPL's benchmark log (as ompl::tools::Benchmark writes it, and ompl_log) read back into an
/// experiment. The log's date has a second's precision. Error: "FILE:LINE: what was expected".
tl::expected<Experiment, std::string> parse_ompl_log(std::string_view text,
                                                     const std::string& file);

/// Joins the experiments of a bench's shards: experiments of one name become one, their planners
/// (same names, same settings, in the same order) get every shard's runs, ordered by their
/// `run index`. Every run index 0 … runs − 1 of every planner must be given exactly once (a
/// missing or repeated shard is an error naming the experiment, planner and run), and the
/// shards must agree on the experiment's limits, seed and properties. The total duration is the
/// sum of the shards', the start the earliest; distinct hosts are joined by ", ".
tl::expected<std::vector<Experiment>, std::string> merge_shards(
    const std::vector<Experiment>& parts);

}  // namespace manobra::benchmark
