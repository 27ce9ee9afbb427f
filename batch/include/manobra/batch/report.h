// Batch results: the JSON results file (also a shard's output for `merge`), JUnit XML, the
// summary table, and merging shard results.
#pragma once

#include <string>
#include <string_view>
#include <tl/expected.hpp>
#include <vector>

#include "manobra/batch/job.h"
#include "manobra/batch/shard.h"

namespace manobra::batch {

struct Totals {
  std::size_t jobs = 0, passed = 0, failed = 0, crashed = 0, timed_out = 0, out_of_memory = 0,
              errors = 0;
  bool all_passed() const { return jobs == passed; }
};
Totals totals(const std::vector<JobResult>& results);

/// A whole batch (or one shard of it).
struct Results {
  std::string spec;                ///< the spec file
  std::string spec_hash;           ///< hex64 of its bytes
  std::vector<std::string> cases;  ///< every case name of the spec, in order
  std::size_t total_jobs = 0;      ///< jobs of the whole spec (all shards)
  Shard shard;                     ///< count 1 after a merge
  std::vector<JobResult> jobs;     ///< sorted by job index
  double wall_time = 0;            ///< seconds (sum over shards after a merge)
};

/// The results file's text: JSON, two-space indented, ending in a newline. Bytes that are not
/// UTF-8 (a child's output cut mid-character) are written as \xHH (support/text.h).
std::string to_json(const Results& r);
/// Error: not JSON (with the place), or what is missing or mistyped, with the JSON path
/// (`jobs[3].seed`).
tl::expected<Results, std::string> results_from_json(std::string_view text);

/// JUnit XML: one <testsuite> per case, one <testcase> per job; <failure> for unmet
/// expectations, <error> for crashes, timeouts, out of memory and errors.
std::string to_junit(const Results& r);

/// A plain table: per case, runs, passed, failed, crashed, timed out, oom, errors, wall time.
std::string summary_table(const Results& r);

/// Merges shard results of one spec. Errors: different specs, shard counts or total jobs, a
/// shard given twice or missing, a job given twice.
tl::expected<Results, std::string> merge(const std::vector<Results>& shards);

}  // namespace manobra::batch
