// Runs a bench spec's problems in this process, without OMPL's Benchmark or a child per run: the
// same setup as a `manobra bench` run (RunSetup), then the planner's solve under the spec's time
// limit and budget, timed by the thread's CPU clock. For profilers (valgrind --tool=callgrind,
// perf) and for the split of a solve's time; `manobra bench` gives the reported figures.
//   solve_profile SPEC [PROBLEM_SUBSTRING [PLANNER [RUNS]]]
#include <ompl/base/PlannerTerminationCondition.h>
#include <ompl/util/Console.h>
#include <time.h>

#include <algorithm>
#include <cstdio>
#include <string>
#include <vector>

#include "internal.h"

namespace {

namespace ob = ompl::base;
namespace bd = manobra::benchmark::detail;

double cpu_now() {
  timespec ts{};
  ::clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) {
    std::fprintf(stderr, "usage: solve_profile SPEC [PROBLEM_SUBSTRING [PLANNER [RUNS]]]\n");
    return 2;
  }
  ompl::msg::noOutputHandler();
  auto spec = manobra::benchmark::load_bench_spec(argv[1]);
  if (!spec) {
    for (const auto& e : spec.error())
      std::fprintf(stderr, "%s\n", manobra::support::format_error(e).c_str());
    return 2;
  }
  const std::string only_problem = argc > 2 ? argv[2] : "";
  const std::string only_planner = argc > 3 ? argv[3] : "";
  const unsigned runs = argc > 4 ? static_cast<unsigned>(std::stoul(argv[4])) : spec->runs;
  auto src = bd::PlannerSource::open(spec->plugins);
  if (!src) {
    std::fprintf(stderr, "%s\n", src.error().c_str());
    return 2;
  }
  std::printf("%-26s %-12s %8s %10s %10s %10s %8s %8s\n", "problem", "planner", "solved",
              "setup_ms", "solve_ms", "checks", "motions", "iters");
  for (const auto& problem : spec->problems) {
    if (problem.name.find(only_problem) == std::string::npos) continue;
    std::vector<std::string> warnings;
    auto prepared = bd::prepare(*spec, problem, {}, warnings);
    for (const auto& w : warnings) std::fprintf(stderr, "warning: %s\n", w.c_str());
    if (!prepared) {
      for (const auto& e : prepared.error())
        std::fprintf(stderr, "%s\n", manobra::support::format_error(e).c_str());
      continue;
    }
    for (const auto& c : spec->planners) {
      if (!only_planner.empty() && c.name != only_planner) continue;
      std::vector<double> solve_ms;
      unsigned solved = 0;
      std::uint64_t checks = 0, motions = 0, iterations = 0;
      for (unsigned run = 0; run < runs; ++run) {
        const double t0 = cpu_now();
        bd::RunSetup setup(*prepared, *src, c);
        setup.ss.setup();
        const double t1 = cpu_now();
        const auto status =
            setup.planner->solve(ob::timedPlannerTerminationCondition(spec->time_limit));
        solve_ms.push_back(1e3 * (cpu_now() - t1));
        solved += status == ob::PlannerStatus::EXACT_SOLUTION ? 1 : 0;
        checks += setup.counters.checks.load();
        iterations += setup.counters.iterations.load();
        motions += setup.ss.getSpaceInformation()->getMotionValidator()->getCheckedMotionCount();
        if (run + 1 == runs) {
          std::sort(solve_ms.begin(), solve_ms.end());
          std::printf("%-26s %-12s %4u/%-3u %10.3f %10.3f %10llu %8llu %8llu\n",
                      problem.name.c_str(), c.name.c_str(), solved, runs, 1e3 * (t1 - t0),
                      solve_ms[solve_ms.size() / 2], static_cast<unsigned long long>(checks / runs),
                      static_cast<unsigned long long>(motions / runs),
                      static_cast<unsigned long long>(iterations / runs));
        }
      }
    }
  }
  return 0;
}
