// One planner run inside a child process: one run of one planner over a SimpleSetup on the
// problem's world, recorded as OMPL's Benchmark records a run (its properties, manobra's columns
// added as by a post-run event, the progress samples), the result sent to the parent as one JSON
// document.
#include <fmt/format.h>
#include <ompl/base/DiscreteMotionValidator.h>
#include <ompl/base/PlannerTerminationCondition.h>
#include <ompl/base/ScopedState.h>
#include <ompl/geometric/SimpleSetup.h>
#include <ompl/tools/benchmark/Benchmark.h>
#include <ompl/tools/benchmark/MachineSpecs.h>
#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>
#include <ompl/util/String.h>
#include <ompl/util/Time.h>
#include <sys/resource.h>
#include <time.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <filesystem>
#include <map>
#include <mutex>
#include <nlohmann/json.hpp>
#include <sstream>
#include <thread>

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

/// The time and memory limits of a run, tested in the thread that evaluates them: the time at
/// every test, the process's memory (a read of /proc) at most every 0.1 s, as often as OMPL's
/// Benchmark tests both. Safe to evaluate from several threads (a PRM-like planner's roadmap
/// thread tests the same condition).
class RunLimits {
 public:
  RunLimits(double seconds, ompl::machine::MemUsage_t max_memory)
      : end_(Clock::now() +
             std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(seconds))),
        max_memory_(max_memory),
        next_memory_test_(Clock::now().time_since_epoch().count()) {}
  bool reached() {
    const auto now = Clock::now();
    if (now >= end_ || memory_exceeded_.load(std::memory_order_relaxed)) return true;
    auto next = next_memory_test_.load(std::memory_order_relaxed);
    if (now.time_since_epoch().count() >= next &&
        next_memory_test_.compare_exchange_strong(
            next, (now + std::chrono::milliseconds(100)).time_since_epoch().count())) {
      if (ompl::machine::getProcessMemoryUsage() >= max_memory_) memory_exceeded_ = true;
    }
    return memory_exceeded_.load(std::memory_order_relaxed);
  }

 private:
  using Clock = std::chrono::steady_clock;
  Clock::time_point end_;
  ompl::machine::MemUsage_t max_memory_;
  std::atomic<Clock::rep> next_memory_test_;
  std::atomic<bool> memory_exceeded_{false};
};

/// OMPL's progress properties sampled every `period` s while the planner solves, on a thread of
/// their own as OMPL's Benchmark samples them (only for planners that declare any).
class ProgressSampler {
 public:
  ProgressSampler(const ob::Planner::PlannerProgressProperties& properties, double period) {
    if (properties.empty()) return;
    thread_ = std::thread([this, &properties, period] {
      const auto t0 = ompl::time::now();
      std::unique_lock lock(mutex_);
      while (!done_) {
        if (cv_.wait_for(lock, std::chrono::duration<double>(period)) == std::cv_status::no_timeout)
          return;
        std::map<std::string, std::string> data;
        data["time REAL"] = ompl::toString(ompl::time::seconds(ompl::time::now() - t0));
        for (const auto& property : properties) data[property.first] = property.second();
        samples_.push_back(std::move(data));
      }
    });
  }
  /// Stops sampling; the samples taken.
  ot::Benchmark::RunProgressData finish() {
    if (thread_.joinable()) {
      {
        std::lock_guard lock(mutex_);
        done_ = true;
      }
      cv_.notify_all();
      thread_.join();
    }
    return std::move(samples_);
  }
  ~ProgressSampler() { finish(); }

 private:
  std::mutex mutex_;
  std::condition_variable cv_;
  bool done_ = false;
  ot::Benchmark::RunProgressData samples_;
  std::thread thread_;
};

/// One run recorded as OMPL 1.5.2's `Benchmark::benchmark` records it (the same properties,
/// computed in the same order: the planner cleared, the pre-run event, the solve, the solution's
/// and simplified solution's properties, the planner data, the post-run event), except for
/// the termination condition. OMPL's solves with `Planner::solve(fn, 0.1)`, whose condition is
/// evaluated on a thread started for each solve, waking every millisecond and joined inside the
/// measured time: on a solve of a millisecond, that thread is most of what is measured. Here
/// the same limits are tested in the solving thread (RunLimits) and no thread is started
/// for a planner without progress properties.
nlohmann::json run_one(const Spec& spec, const Prepared& p, const PlannerSource& src,
                       const PlannerConfig& c, std::uint32_t seed) {
  const PlanRequest& req = p.request;
  RunSetup setup(p, src, c);
  og::SimpleSetup& ss = setup.ss;
  Counters& counters = setup.counters;
  const auto si = ss.getSpaceInformation();
  const auto& pdef = ss.getProblemDefinition();
  const auto& planner = setup.planner;

  if (!si->isSetup()) si->setup();
  planner->setProblemDefinition(pdef);
  if (!planner->isSetup()) planner->setup();
  std::stringstream info;
  ss.print(info);
  info << std::endl << "Properties of benchmarked planners:" << std::endl;
  planner->printProperties(info);
  ss.setup();
  const auto mem_start = ompl::machine::getProcessMemoryUsage();
  const auto max_mem =
      mem_start + static_cast<ompl::machine::MemUsage_t>(spec.memory_limit_mib * 1024 * 1024);

  planner->clear();
  pdef->clearSolutionPaths();
  si->getMotionValidator()->resetMotionCounter();
  counters.checks = 0;
  counters.iterations = 0;

  ob::PlannerStatus status;
  double time_used = 0.0;
  ot::Benchmark::RunProgressData progress;
  {
    const auto t0 = ompl::time::now();
    try {
      RunLimits limits(spec.time_limit, max_mem);
      ProgressSampler sampler(planner->getPlannerProgressProperties(), 0.05);
      status =
          planner->solve(ob::PlannerTerminationCondition([&limits] { return limits.reached(); }));
      progress = sampler.finish();
    } catch (const std::runtime_error&) {
      // OMPL's Benchmark records such a run with an unknown status
    }
    time_used = ompl::time::seconds(ompl::time::now() - t0);
  }
  const auto mem_end = ompl::machine::getProcessMemoryUsage();

  ot::Benchmark::RunProperties run;
  run["time REAL"] = ompl::toString(time_used);
  run["memory REAL"] = ompl::toString(
      static_cast<double>(mem_end > mem_start ? mem_end - mem_start : 0) / (1024.0 * 1024.0));
  run["status ENUM"] =
      std::to_string(static_cast<int>(static_cast<ob::PlannerStatus::StatusType>(status)));
  run["solved BOOLEAN"] = std::to_string(ss.haveExactSolutionPath());
  run["valid segment fraction REAL"] =
      ompl::toString(si->getMotionValidator()->getValidMotionFraction());
  if (ss.haveSolutionPath()) {
    const auto path_properties = [&](const std::string& prefix) {
      og::PathGeometric& path = ss.getSolutionPath();
      run[prefix + "solution length REAL"] = ompl::toString(path.length());
      run[prefix + "solution smoothness REAL"] = ompl::toString(path.smoothness());
      run[prefix + "solution clearance REAL"] = ompl::toString(path.clearance());
      run[prefix + "solution segments INTEGER"] = std::to_string(path.getStateCount() - 1);
      const std::string correct =
          prefix.empty() ? "correct solution" : "simplified correct solution";
      run[correct + " BOOLEAN"] = std::to_string(path.check());
      const unsigned factor = ss.getStateSpace()->getValidSegmentCountFactor();
      ss.getStateSpace()->setValidSegmentCountFactor(factor * 4);
      run[correct + " strict BOOLEAN"] = std::to_string(path.check());
      ss.getStateSpace()->setValidSegmentCountFactor(factor);
    };
    run["approximate solution BOOLEAN"] = std::to_string(pdef->hasApproximateSolution());
    run["solution difference REAL"] = ompl::toString(pdef->getSolutionDifference());
    path_properties("");
    if (spec.simplify) {
      const auto t0 = ompl::time::now();
      ss.simplifySolution();
      run["simplification time REAL"] = ompl::toString(ompl::time::seconds(ompl::time::now() - t0));
      path_properties("simplified ");
    }
  }
  ob::PlannerData pd(si);
  planner->getPlannerData(pd);
  run["graph states INTEGER"] = std::to_string(pd.numVertices());
  run["graph motions INTEGER"] = std::to_string(pd.numEdges());
  for (const auto& prop : pd.properties) run[prop.first] = prop.second;

  run["validity checks INTEGER"] = std::to_string(counters.checks.load());
  run["segment checks INTEGER"] = std::to_string(si->getMotionValidator()->getCheckedMotionCount());
  run["planner iterations INTEGER"] = std::to_string(counters.iterations.load());
  run["map STRING"] = std::filesystem::path(p.problem->map).filename().string();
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

  nlohmann::json out;
  out["setup"] = info.str();
  out["host"] = ompl::machine::getHostname();
  out["run"] = run;
  out["progress"] = nlohmann::json::array();
  if (!planner->getPlannerProgressProperties().empty()) out["progress"] = progress;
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
