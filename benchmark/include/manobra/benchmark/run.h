// Running a benchmark spec with OMPL's own ompl::tools::Benchmark, one child process per planner
// run (fork), and what comes out: the experiments as plain data, OMPL's log, the Planner Arena
// database and the report.
//
// Each run is a fresh child of the process that loaded the problem's world: it seeds OMPL with
// run_seed(), runs one Benchmark run of one planner and sends back OMPL's run properties plus
// manobra's own columns. A child that crashes (a signal, an uncaught exception), runs out of
// memory or outlives its wall limit is recorded as OMPL records a crashed run (status "Crash",
// solved 0) with a "crash STRING" column saying how; the benchmark goes on.
//
// Thread-safety: run_bench forks; call it from a single-threaded process section, one call at a
// time. The progress callback runs on the calling thread.
#pragma once

#include <atomic>
#include <chrono>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <map>
#include <string>
#include <tl/expected.hpp>
#include <vector>

#include "manobra/benchmark/spec.h"
#include "manobra/support/shard.h"
#include "manobra/world/prepared.h"

namespace manobra::benchmark {

/// OMPL's property map: "name TYPE" → value as text (TYPE: REAL, INTEGER, BOOLEAN, ENUM, STRING).
using Properties = std::map<std::string, std::string>;

/// OMPL's ompl::tools::Benchmark::PlannerExperiment as plain data.
struct PlannerResults {
  std::string name;                               ///< "geometric_" + PlannerConfig::name
  Properties common;                              ///< planner and space settings
  std::vector<Properties> runs;                   ///< one per run, in run order
  std::vector<std::vector<Properties>> progress;  ///< per run, samples over time (may be empty)
};

/// OMPL's CompleteExperiment as plain data: one problem.
struct Experiment {
  std::string name;  ///< spec name + "." + problem name
  std::string problem;
  std::vector<PlannerResults> planners;
  double max_time = 0, max_mem = 0;
  unsigned run_count = 0;
  std::chrono::system_clock::time_point start;
  double total_duration = 0;  ///< s
  std::string setup_info;
  std::uint32_t seed = 0;
  std::string host, cpu_info;
  Properties parameters;  ///< experiment properties ("name TYPE" → value)
};

/// Outcome of one child, beyond OMPL's status.
enum class RunOutcome { Completed, Crashed, OutOfMemory, WallLimit };
std::string_view run_outcome_name(RunOutcome o);

struct RunEvent {
  std::size_t done = 0, total = 0;  ///< of this shard's runs
  std::string problem, planner;
  unsigned run = 0;
  RunOutcome outcome = RunOutcome::Completed;
  bool solved = false;
  double seconds = 0;  ///< wall time of the child, fork to reap
};

struct BenchOptions {
  std::function<void(const RunEvent&)> progress;  ///< after each run
  const std::atomic<bool>* stop = nullptr;        ///< when true: no more runs start
  double grace = 2.0;  ///< s beyond OMPL's own 1.25 × time limit before the child is killed
  /// The slice of the runs this process runs: round-robin over every run of the spec (problems
  /// in spec order, then planners, then run indices), so that the union of the shards is the
  /// single run, run for run. Every experiment and planner is listed in every shard.
  support::Shard shard;
  /// Where each problem's prepared map is read from or written to (world/prepared.h).
  world::CacheOptions cache = {};
};

struct BenchResults {
  std::vector<Experiment> experiments;  ///< one per problem run (skipped ones left out)
  std::vector<std::string> skipped;     ///< "problem: why" (an if_present map is missing)
  std::vector<std::string> warnings;    ///< "map: why" (the cache could not be used)
  std::size_t runs = 0, crashed = 0;
  double overhead_seconds = 0;  ///< wall time of the children outside OMPL's measured time
  bool interrupted = false;
};

/// Loads the worlds, checks every problem and planner setting (located errors), then runs.
tl::expected<BenchResults, support::LocatedErrors> run_bench(const Spec& spec,
                                                             const BenchOptions& options = {});

/// OMPL's benchmark log of one experiment, written by ompl::tools::Benchmark itself, with the
/// version line completed ("OMPL version 1.5.2") where the library's build left it empty.
std::string ompl_log(const Experiment& e);

/// "OMPL 1.5.2": the version string of the database's experiments table.
std::string ompl_version();

/// The SQLite database Planner Arena reads (the schema of ompl_benchmark_statistics).
tl::expected<void, std::string> write_database(const std::vector<Experiment>& experiments,
                                               const std::filesystem::path& file);

/// DIR/index.html with box plots (solve time, path length, clearance) and success rates per
/// planner per problem, each as DIR/<problem>.<metric>.svg and .png, and, where a planner
/// reports OMPL's "best cost" progress property, DIR/<problem>.progress.svg and .png (its mean
/// over the runs against time, with a 95 % confidence band). Returns the files written.
tl::expected<std::vector<std::filesystem::path>, std::string> write_report(
    const std::vector<Experiment>& experiments, const std::filesystem::path& dir);

}  // namespace manobra::benchmark
