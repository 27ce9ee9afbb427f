// plan(): sets up OMPL for one request, solves under a counted budget, simplifies, reports.
#include "manobra/planning/plan.h"

#include <fmt/format.h>
#include <ompl/base/ProblemDefinition.h>
#include <ompl/base/ScopedState.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/geometric/PathSimplifier.h>
#include <ompl/util/Console.h>
#include <ompl/util/Exception.h>
#include <ompl/util/RandomNumbers.h>

#include <chrono>
#include <cmath>
#include <exception>
#include <mutex>
#include <optional>

#include "manobra/planning/ompl/ompl_space.h"
#include "manobra/planning/ompl/planner_factory.h"
#include "manobra/planning/planners.h"

namespace manobra::planning {
namespace {

namespace ob = ompl::base;
namespace og = ompl::geometric;

/// Collects OMPL's warnings and errors of the current plan instead of printing them.
class CaptureOutput final : public ompl::msg::OutputHandler {
 public:
  void log(const std::string& text, ompl::msg::LogLevel level, const char*, int) override {
    if (level < ompl::msg::LOG_WARN) return;
    std::lock_guard lock(mutex_);
    messages_.push_back(text);
  }
  std::vector<std::string> take() {
    std::lock_guard lock(mutex_);
    return std::move(messages_);
  }

 private:
  std::mutex mutex_;
  std::vector<std::string> messages_;
};

/// OMPL's seed generator and message handler are process-wide: one plan at a time.
std::mutex& ompl_mutex() {
  static std::mutex m;
  return m;
}

/// Installs a capture handler for the scope of one plan and restores the previous one.
class ScopedCapture {
 public:
  ScopedCapture() : previous_(ompl::msg::getOutputHandler()) {
    ompl::msg::useOutputHandler(&capture_);
  }
  ~ScopedCapture() {
    if (previous_ != nullptr) {
      ompl::msg::useOutputHandler(previous_);
    } else {
      ompl::msg::noOutputHandler();
    }
  }
  CaptureOutput& capture() { return capture_; }

 private:
  CaptureOutput capture_;
  ompl::msg::OutputHandler* previous_;
};

bool finite(const YawPose& p) {
  return p.position.allFinite() && std::isfinite(p.yaw);
}

std::string check_request(const PlanRequest& r, const SpaceQuery& query) {
  // A ground vehicle's bounds are flat: its start's height (see ground_request()).
  world::Aabb box = r.bounds;
  if (query.on_ground() && box.min.z() == box.max.z())
    box.max.z() = std::nextafter(box.min.z(), INFINITY);
  if (!plannable(box)) {
    return "the planning bounds are empty or not finite";
  }
  if (!finite(r.start) || !finite(r.goal)) return "the start or goal pose is not finite";
  if (r.space == SpaceKind::DubinsAltitude &&
      !(r.turn_radius > 0.0 && std::isfinite(r.turn_radius))) {
    return "the turn radius must be a positive number of metres";
  }
  if (r.budget.max_checks == 0 || r.budget.max_iterations == 0) return "the budget is zero";
  if (!(r.budget.wall_seconds >= 0.0)) return "the wall-time cap must be zero or positive";
  if (!(r.goal_tolerance >= 0.0)) return "the goal tolerance must be zero or positive";
  if (!(r.clearance_weight >= 0.0)) return "the clearance weight must be zero or positive";
  if (r.max_deviation && !(*r.max_deviation > 0.0)) return "MAX_DEVIATION must be positive";
  if (!(query.resolution() > 0.0)) return "the space's resolution must be positive";
  return {};
}

PlanResult solve(const PlanRequest& req, const SpaceQuery& query, detail::Counters& counters,
                 const std::stop_token& stop) {
  PlanResult result;
  auto space = detail::make_space(req);
  auto si = std::make_shared<ob::SpaceInformation>(space);
  std::optional<detail::Corridor> corridor;
  if (req.max_deviation) {
    corridor = detail::Corridor{req.start.position, req.goal.position, *req.max_deviation};
  }
  auto checker =
      std::make_shared<detail::QueryValidityChecker>(si, query, req.space, corridor, counters);
  si->setStateValidityChecker(checker);
  si->setMotionValidator(
      std::make_shared<detail::QueryMotionValidator>(si, query, req.space, *checker, counters));
  si->setup();

  ob::ScopedState<> start(space), goal(space);
  detail::to_state(req.space, req.start, start.get());
  detail::to_state(req.space, req.goal, goal.get());
  if (!si->satisfiesBounds(start.get()) || !checker->valid_pose(req.start)) {
    result.status = PlanStatus::InvalidStart;
    result.message = "the start pose is in collision or outside the planning region";
    return result;
  }
  if (!si->satisfiesBounds(goal.get()) || !checker->valid_pose(req.goal)) {
    result.status = PlanStatus::InvalidGoal;
    result.message = "the goal pose is in collision or outside the planning region";
    return result;
  }

  auto pdef = std::make_shared<ob::ProblemDefinition>(si);
  pdef->setStartAndGoalStates(start, goal, std::max(req.goal_tolerance, 1e-9));
  auto objective = detail::make_objective(si, req.objective, req.clearance_weight);
  pdef->setOptimizationObjective(objective);

  auto planner = detail::make_planner(req.planner, si);
  planner->setProblemDefinition(pdef);
  planner->setup();

  const auto t0 = std::chrono::steady_clock::now();
  const auto deadline = t0 + std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                                 std::chrono::duration<double>(req.budget.wall_seconds));
  const Budget budget = req.budget;
  ob::PlannerTerminationCondition ptc([&counters, budget, deadline, &stop] {
    if (stop.stop_requested()) return true;
    const std::uint64_t it = counters.iterations.fetch_add(1, std::memory_order_relaxed) + 1;
    if (it > budget.max_iterations) return true;
    if (counters.checks.load(std::memory_order_relaxed) >= budget.max_checks) return true;
    return budget.wall_seconds > 0.0 && std::chrono::steady_clock::now() >= deadline;
  });
  planner->solve(ptc);

  if (stop.stop_requested()) {
    result.status = PlanStatus::Stopped;
    result.message = "planning was stopped";
    return result;
  }
  if (!pdef->hasExactSolution()) {
    result.status = PlanStatus::NoSolution;
    result.message = "no path found within the planning budget (" +
                     std::to_string(counters.checks.load()) + " checks, " +
                     std::to_string(counters.iterations.load()) + " iterations)";
    return result;
  }
  auto path = *pdef->getSolutionPath()->as<og::PathGeometric>();
  // Land exactly on the goal when the planner stopped within tolerance of it.
  const auto land_on_goal = [&](og::PathGeometric& p) {
    const ob::State* last = p.getState(p.getStateCount() - 1);
    if (si->distance(last, goal.get()) > 0.0 && si->checkMotion(last, goal.get()))
      p.append(goal.get());
  };
  {
    og::PathGeometric raw = path;
    land_on_goal(raw);
    result.raw_length = path_length(detail::to_poses(raw, req.space, 0.1));
  }
  if (req.simplify && req.objective == Objective::Length) {
    // OMPL's simplifier over the same motion checker, seeded like the planner and bounded by
    // its own step counts. R³ × yaw: vertices removed, shortcuts, then B-spline smoothing (each
    // moved vertex kept only if its motions stay valid). Dubins (not a metric space): vertices
    // removed and shortcuts in the space itself, every new motion a Dubins curve at the
    // vehicle's turn radius; no B-spline, which would bend below it.
    og::PathSimplifier simplifier(si, pdef->getGoal(), objective);
    simplifier.simplifyMax(path);
    if (req.space == SpaceKind::DubinsAltitude) {
      simplifier.shortcutPath(path);
      simplifier.reduceVertices(path);
    }
  }
  land_on_goal(path);
  result.status = PlanStatus::Solved;
  result.path = detail::to_poses(path, req.space, 0.1);
  result.wall_seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return result;
}

/// A ground vehicle plans in x, y and yaw at its start's height: the bounds' height is that one
/// value, and a goal at another height is refused (it cannot climb or fall to it).
std::optional<PlanResult> ground_request(PlanRequest& req) {
  const double z = req.start.position.z();
  const double rise = req.goal.position.z() - z;
  if (std::abs(rise) > 1e-6) {
    PlanResult refused;
    refused.status = PlanStatus::InvalidGoal;
    refused.message =
        fmt::format("a ground vehicle stays at its ride height: the goal is {:.2f} m {} its start",
                    std::abs(rise), rise > 0 ? "above" : "below");
    return refused;
  }
  req.goal.position.z() = z;
  if (std::isfinite(z) && z >= req.bounds.min.z() && z <= req.bounds.max.z()) {
    req.bounds.min.z() = z;
    req.bounds.max.z() = z;
  }
  return std::nullopt;
}

}  // namespace

std::string_view plan_status_name(PlanStatus status) {
  switch (status) {
    case PlanStatus::Solved:
      return "solved";
    case PlanStatus::NoSolution:
      return "no_solution";
    case PlanStatus::InvalidStart:
      return "invalid_start";
    case PlanStatus::InvalidGoal:
      return "invalid_goal";
    case PlanStatus::UnknownPlanner:
      return "unknown_planner";
    case PlanStatus::InvalidRequest:
      return "invalid_request";
    case PlanStatus::PlannerError:
      return "planner_error";
    case PlanStatus::Stopped:
      return "stopped";
  }
  return "unknown";
}

PlanResult plan(const PlanRequest& original, const SpaceQuery& query, std::stop_token stop) {
  PlanResult result;
  PlanRequest request = original;
  if (query.on_ground() && finite(request.start) && finite(request.goal)) {
    if (auto refused = ground_request(request)) return *refused;
  }
  if (find_planner(request.planner) == nullptr) {
    result.status = PlanStatus::UnknownPlanner;
    result.message = "unknown planner \"" + request.planner + "\"";
    return result;
  }
  if (auto why = check_request(request, query); !why.empty()) {
    result.status = PlanStatus::InvalidRequest;
    result.message = std::move(why);
    return result;
  }
  detail::Counters counters;
  std::lock_guard lock(ompl_mutex());
  ScopedCapture capture;
  // Re-seeding OMPL's seed generator makes every RNG this plan creates draw the same seeds in
  // the same order. OMPL complains once generation has started; that complaint is expected.
  ompl::RNG::setSeed(request.seed == 0 ? 0x9E3779B9u : request.seed);
  capture.capture().take();
  try {
    result = solve(request, query, counters, stop);
  } catch (const std::exception& e) {
    result = PlanResult{};
    result.status = PlanStatus::PlannerError;
    result.message = std::string("the planner refused the problem: ") + e.what();
  }
  result.checks = counters.checks.load();
  result.iterations = counters.iterations.load();
  result.planner_messages = capture.capture().take();
  if (result.status == PlanStatus::Solved) {
    result.length = path_length(result.path);
    result.min_clearance = min_clearance(query, result.path);
  }
  return result;
}

}  // namespace manobra::planning
