// Running jobs: each in its own child process (`manobra run`, fork/exec), at most `workers`
// at once, each under its wall limit (SIGTERM, then SIGKILL after `grace`) and memory limit
// (RLIMIT_AS). A child that crashes, hangs or runs out of memory is a result, never the end of
// the batch. Every child is reaped; children get only stdin (/dev/null), stdout and stderr.
//
// Thread-safety: run_jobs must be called from one thread at a time per process (it reaps its
// own children by pid); `progress` is called on that thread.
#pragma once

#include <atomic>
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "manobra/batch/job.h"
#include "manobra/batch/spec.h"

namespace manobra::batch {

struct RunnerOptions {
  std::string executable;         ///< the manobra binary (run as `EXE run MISSION …`)
  unsigned workers = 1;           ///< children at once (≥ 1)
  std::filesystem::path out_dir;  ///< traces and outputs: DIR/CASE/seed-N.{jsonl,out,load.log}
  double grace = 2.0;             ///< seconds between SIGTERM and SIGKILL
  bool keep_all = false;          ///< keep the files of passing jobs too
  std::size_t tail_lines = 20;    ///< trace and output lines kept in results
  /// Given to every child with a map before the case's own arguments (`--cache DIR`,
  /// `--no-cache`).
  std::vector<std::string> map_args;
};

/// The argument vector of the child (argv[0] is `executable`).
std::vector<std::string> child_arguments(const Case& c, std::uint64_t seed,
                                         const std::string& executable,
                                         const std::filesystem::path& trace,
                                         const std::filesystem::path& load_log,
                                         const std::vector<std::string>& map_args = {});

using Progress = std::function<void(const JobResult& finished, std::size_t done)>;

/// Runs `jobs` of `spec`; results in the order of `jobs`. When `*stop` becomes true, running
/// children are terminated (and reaped) and jobs not started are left out of the results.
std::vector<JobResult> run_jobs(const Spec& spec, const std::vector<Job>& jobs,
                                const RunnerOptions& options, const Progress& progress = {},
                                const std::atomic<bool>* stop = nullptr);

}  // namespace manobra::batch
