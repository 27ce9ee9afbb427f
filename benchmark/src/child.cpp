// One planner run inside a child process: OMPL's Benchmark with one planner and one run over a
// SimpleSetup on the problem's world, manobra's columns added by the post-run event, the result
// sent to the parent as one JSON document.
#include <fmt/format.h>
#include <ompl/base/DiscreteMotionValidator.h>
#include <ompl/base/PlannerTerminationCondition.h>
#include <ompl/base/ScopedState.h>
#include <ompl/geometric/SimpleSetup.h>
#include <ompl/tools/benchmark/Benchmark.h>
#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>
#include <sys/resource.h>
#include <time.h>
#include <unistd.h>

#include <filesystem>
#include <nlohmann/json.hpp>

#include "internal.h"
#include "manobra/planning/ompl/ompl_space.h"
#include "manobra/support/json.h"

namespace manobra::benchmark::detail {

namespace ob = ompl::base;
namespace og = ompl::geometric;
namespace ot = ompl::tools;
using planning::detail::Counters;

namespace {

/// The planner as OMPL's Benchmark sees it, stopping also when manobra's work budget (checks
/// and iterations, counted by the space's checkers) is spent: with the budget binding before
/// the time limit, a run's result does not depend on the machine's speed or load. Parameters,
/// specs and progress properties are the wrapped planner's own.
class BudgetPlanner final : public ob::Planner {
 public:
  BudgetPlanner(ob::PlannerPtr inner, const std::string& name, Counters& counters, Budget budget)
      : ob::Planner(inner->getSpaceInformation(), name),
        inner_(std::move(inner)),
        counters_(counters),
        budget_(budget) {
    specs_ = inner_->getSpecs();
    params_ = inner_->params();
    plannerProgressProperties_ = inner_->getPlannerProgressProperties();
  }
  ob::PlannerStatus solve(const ob::PlannerTerminationCondition& ptc) override {
    ob::PlannerTerminationCondition budget([this] {
      const auto it = counters_.iterations.fetch_add(1, std::memory_order_relaxed) + 1;
      return it > budget_.max_iterations ||
             counters_.checks.load(std::memory_order_relaxed) >= budget_.max_checks;
    });
    const rusage u0 = thread_usage();
    const double t0 = thread_cpu_seconds();
    auto status = inner_->solve(ob::plannerOrTerminationCondition(ptc, budget));
    cpu_seconds_ = thread_cpu_seconds() - t0;
    const rusage u1 = thread_usage();
    faults_ = (u1.ru_minflt + u1.ru_majflt) - (u0.ru_minflt + u0.ru_majflt);
    switches_ = u1.ru_nivcsw - u0.ru_nivcsw;
    return status;
  }
  /// CPU time of the calling thread in the last solve (helper threads of PRM-like planners
  /// are not included).
  double cpu_seconds() const { return cpu_seconds_; }
  /// Page faults of the calling thread in the last solve.
  long page_faults() const { return faults_; }
  /// Times the calling thread was preempted (involuntary context switches) in the last solve.
  long preemptions() const { return switches_; }
  void clear() override {
    ob::Planner::clear();
    inner_->clear();
  }
  void clearQuery() override {
    ob::Planner::clearQuery();
    inner_->clearQuery();
  }
  void setProblemDefinition(const ob::ProblemDefinitionPtr& pdef) override {
    ob::Planner::setProblemDefinition(pdef);
    inner_->setProblemDefinition(pdef);
  }
  void setup() override {
    ob::Planner::setup();
    if (!inner_->isSetup()) inner_->setup();
  }
  void checkValidity() override { inner_->checkValidity(); }
  void getPlannerData(ob::PlannerData& data) const override { inner_->getPlannerData(data); }

 private:
  static double thread_cpu_seconds() {
    timespec ts{};
    ::clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
    return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
  }
  static rusage thread_usage() {
    rusage u{};
    ::getrusage(RUSAGE_THREAD, &u);
    return u;
  }
  ob::PlannerPtr inner_;
  Counters& counters_;
  Budget budget_;
  double cpu_seconds_ = 0.0;
  long faults_ = 0;
  long switches_ = 0;
};

void write_all(int fd, const std::string& text) {
  std::size_t off = 0;
  while (off < text.size()) {
    const auto n = ::write(fd, text.data() + off, text.size() - off);
    if (n <= 0) return;
    off += static_cast<std::size_t>(n);
  }
}

}  // namespace

RunSetup::RunSetup(const Prepared& p, const PlannerSource& src, const PlannerConfig& c)
    : kind(p.request.space), ss(planning::detail::make_space(p.request)) {
  const PlanRequest& req = p.request;
  const auto si = ss.getSpaceInformation();
  std::optional<planning::detail::Corridor> corridor;
  if (req.max_deviation)
    corridor =
        planning::detail::Corridor{req.start.position, req.goal.position, *req.max_deviation};
  auto checker = std::make_shared<planning::detail::QueryValidityChecker>(si, *p.space, req.space,
                                                                          corridor, counters);
  si->setStateValidityChecker(checker);
  if (p.problem->checker == Checker::OmplFcl) {
    // The usual OMPL + FCL setup: OMPL's own motion validator, states sampled every half voxel
    // of the space's distance (a fraction of its maximum extent), each decided by FCL.
    si->setMotionValidator(std::make_shared<ob::DiscreteMotionValidator>(si));
    si->setStateValidityCheckingResolution(2.0 * p.space->resolution() /
                                           ss.getStateSpace()->getMaximumExtent());
  } else {
    si->setMotionValidator(std::make_shared<planning::detail::QueryMotionValidator>(
        si, *p.space, req.space, *checker, counters));
  }
  ob::ScopedState<> start(ss.getStateSpace()), goal(ss.getStateSpace());
  planning::detail::to_state(req.space, req.start, start.get());
  planning::detail::to_state(req.space, req.goal, goal.get());
  ss.setStartAndGoalStates(start, goal, std::max(req.goal_tolerance, 1e-9));
  ss.setOptimizationObjective(
      planning::detail::make_objective(si, req.objective, req.clearance_weight));
  auto inner = src.make(c.planner, si);
  if (!inner) throw std::runtime_error("unknown planner " + c.planner);
  for (const Setting& s : c.settings) inner->params().setParam(s.key, s.value);
  auto budget = std::make_shared<BudgetPlanner>(inner, c.name, counters, req.budget);
  planner = budget;
  cpu_seconds = [budget] { return budget->cpu_seconds(); };
  page_faults = [budget] { return budget->page_faults(); };
  preemptions = [budget] { return budget->preemptions(); };
  ss.setPlanner(planner);
}

namespace {

nlohmann::json run_one(const Spec& spec, const Prepared& p, const PlannerSource& src,
                       const PlannerConfig& c, std::uint32_t seed) {
  const PlanRequest& req = p.request;
  RunSetup setup(p, src, c);
  og::SimpleSetup& ss = setup.ss;
  Counters& counters = setup.counters;
  const auto si = ss.getSpaceInformation();
  const auto& planner = setup.planner;

  ot::Benchmark b(ss, spec.name + "." + p.problem->name);
  b.addPlanner(planner);
  const std::string map_name = std::filesystem::path(p.problem->map).filename().string();
  b.setPreRunEvent([&counters](const ob::PlannerPtr&) {
    counters.checks = 0;
    counters.iterations = 0;
  });
  b.setPostRunEvent([&](const ob::PlannerPtr&, ot::Benchmark::RunProperties& run) {
    run["validity checks INTEGER"] = std::to_string(counters.checks.load());
    run["segment checks INTEGER"] =
        std::to_string(si->getMotionValidator()->getCheckedMotionCount());
    run["planner iterations INTEGER"] = std::to_string(counters.iterations.load());
    run["map STRING"] = map_name;
    run["action STRING"] = p.problem->action;
    run["seed INTEGER"] = std::to_string(seed);
    run["cpu time REAL"] = fmt::format("{:g}", setup.cpu_seconds());
    run["solve page faults INTEGER"] = std::to_string(setup.page_faults());
    run["solve preemptions INTEGER"] = std::to_string(setup.preemptions());
    if (ss.haveExactSolutionPath()) {
      // The path as flown, not its bare states: along its own motions (the Dubins curves of a
      // curve problem), at most the space's resolution (a quarter voxel) apart.
      const double step = p.space->resolution();
      const Path path = planning::detail::to_poses(ss.getSolutionPath(), req.space, step);
      run["min clearance REAL"] = std::to_string(min_clearance(*p.space, path, step));
      const bool exact = path_free_exact(p.space->checker(), path, step);
      run["fcl verified BOOLEAN"] = std::to_string(exact ? 1 : 0);
    }
  });
  ot::Benchmark::Request request(spec.time_limit, spec.memory_limit_mib, 1, 0.05, false, false,
                                 spec.simplify);
  b.benchmark(request);

  const auto& exp = b.getRecordedExperimentData();
  nlohmann::json out;
  out["setup"] = exp.setupInfo;
  out["host"] = exp.host;
  if (exp.planners.empty() || exp.planners[0].runs.empty())
    throw std::runtime_error("OMPL's Benchmark recorded no run");
  out["run"] = exp.planners[0].runs[0];
  out["progress"] = nlohmann::json::array();
  if (!exp.planners[0].runsProgressData.empty())
    out["progress"] = exp.planners[0].runsProgressData[0];
  return out;
}

}  // namespace

void run_child(const Spec& spec, const Prepared& p, const PlannerSource& src,
               const PlannerConfig& c, std::uint32_t seed, int fd) {
  int code = 0;
  nlohmann::json out;
  try {
    ompl::msg::noOutputHandler();
    ompl::RNG::setSeed(seed);
    out = run_one(spec, p, src, c, seed);
  } catch (const std::exception& e) {
    out = nlohmann::json{{"error", e.what()}};
    code = 3;
  }
  write_all(fd, support::dump_json(out, -1));
  ::close(fd);
  ::_exit(code);
}

}  // namespace manobra::benchmark::detail
