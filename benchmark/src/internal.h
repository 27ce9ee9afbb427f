// Inside the bench: prepared problems, planners (catalogue, plugins, settings) and one run in a
// child process. Internal to benchmark/src (OMPL types allowed).
#pragma once

#include <ompl/base/Planner.h>
#include <ompl/base/SpaceInformation.h>
#include <ompl/geometric/SimpleSetup.h>

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "manobra/benchmark/run.h"
#include "manobra/benchmark/spec.h"
#include "manobra/planning/ompl/ompl_space.h"
#include "manobra/planning/plan.h"
#include "manobra/planning/world_space.h"
#include "manobra/world/world.h"

namespace manobra::benchmark {

// The planning vocabulary the benchmark speaks (planning's public API).
using planning::Budget;
using planning::Checking;
using planning::Objective;
using planning::Path;
using planning::PlanRequest;
using planning::SpaceKind;
using planning::WorldSpace;
using planning::YawPose;

}  // namespace manobra::benchmark

namespace manobra::benchmark::detail {

/// A planner plugin is a shared library exporting this function (C linkage): it sets `out` to a
/// new planner over `si` when it provides `name`, and leaves it empty otherwise.
using PluginFactory = void (*)(const char* name, const ompl::base::SpaceInformationPtr& si,
                               ompl::base::PlannerPtr& out);
constexpr const char* kPluginSymbol = "manobra_bench_planner";

/// The planners of the spec's plugins (dlopen'ed once; the handles stay open).
class PlannerSource {
 public:
  /// Error: the plugin file that cannot be loaded or lacks the symbol.
  static tl::expected<PlannerSource, std::string> open(const std::vector<std::string>& plugins);
  /// The catalogue first, then the plugins; nullptr when nobody provides `name`.
  ompl::base::PlannerPtr make(const std::string& name,
                              const ompl::base::SpaceInformationPtr& si) const;

 private:
  std::vector<PluginFactory> factories_;
};

/// A problem ready to run: its world loaded, start and goal resolved, the request built.
struct Prepared {
  const Problem* problem = nullptr;
  std::unique_ptr<world::World> world;
  std::unique_ptr<WorldSpace> space;
  PlanRequest request;  ///< space kind, bounds, start, goal, objective, corridor, budget
};

/// Loads the map and vehicle, resolves the start and the action's goal. Errors are located.
tl::expected<Prepared, support::LocatedErrors> prepare(const Spec& spec, const Problem& problem,
                                                       const world::CacheOptions& cache,
                                                       std::vector<std::string>& warnings);

/// The planner's settings applied to a fresh instance over the problem's space: the located
/// errors of unknown planners, unknown parameters and refused values. On success, `common` gets
/// the planner's and the space's parameters (OMPL's common properties).
support::LocatedErrors check_planner(const Spec& spec, const Prepared& p, const PlannerSource& src,
                                     const PlannerConfig& c, Properties& common);

/// One run's OMPL setup over a prepared problem: the space, manobra's validity and motion
/// checkers (counting into `counters`), start, goal, objective, and the planner with its
/// settings, wrapped so that it also stops on the problem's work budget.
struct RunSetup {
  RunSetup(const Prepared& p, const PlannerSource& src, const PlannerConfig& c);
  SpaceKind kind;
  planning::detail::Counters counters;
  ompl::geometric::SimpleSetup ss;
  ompl::base::PlannerPtr planner;
  /// CPU time of the solving thread in the planner's last solve (s).
  std::function<double()> cpu_seconds;
  /// Page faults of the solving thread in that solve.
  std::function<long()> page_faults;
  /// Involuntary context switches of the solving thread in that solve.
  std::function<long()> preemptions;
};

/// Runs one Benchmark run in this (child) process and writes its JSON result to `fd`.
/// Never returns: exits 0 after writing, 3 when the setup failed.
[[noreturn]] void run_child(const Spec& spec, const Prepared& p, const PlannerSource& src,
                            const PlannerConfig& c, std::uint32_t seed, int fd);

/// Per run, the progress samples as OMPL's log and the database hold them: empty when no run has
/// any; otherwise runs without samples (crashed) get one at time 0 with every value unknown.
std::vector<std::vector<Properties>> progress_of(const PlannerResults& p);

/// The experiment properties manobra adds ("map STRING" …).
Properties experiment_parameters(const Spec& spec, const Prepared& p);

}  // namespace manobra::benchmark::detail
