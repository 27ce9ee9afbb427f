#include "actions/fly.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "manobra/planning/planners.h"

namespace manobra::planning::actions {

using mission::ActionStatus;
using mission::Context;
using mission::EventField;
using mission::Micros;

struct FlyAction::Job {
  PlanRequest request;
  WorldSpace space;
  PlanResult result;
};

namespace {

/// The most points a `plan` event's path carries: a planner's simplified path has a few tens;
/// a curve's arc (a point every 0.1 m) has more, and is then decimated to this many.
constexpr std::size_t kMaxPlanPoints = 256;

/// A coordinate to the millimetre: the path as a monitor draws it, in a short line.
double to_millimetre(double v) {
  return std::round(v * 1000.0) / 1000.0;
}

/// The path as the `plan` event carries it: at most kMaxPlanPoints, evenly spaced by index,
/// the first and the last always among them.
mission::EventPoints plan_points(const Path& path) {
  const std::size_t n = path.size();
  const std::size_t m = std::min(n, kMaxPlanPoints);
  mission::EventPoints out;
  out.reserve(m);
  for (std::size_t i = 0; i < m; ++i) {
    const std::size_t k = m < 2 ? 0 : i * (n - 1) / (m - 1);
    const Eigen::Vector3d& p = path[k].position;
    out.push_back({to_millimetre(p.x()), to_millimetre(p.y()), to_millimetre(p.z())});
  }
  return out;
}

/// The `plan` event's fields of a path about to be flown: the speed it is flown at, the mission
/// seconds it takes and the path itself (what a monitor needs for distance flown, ETA and the
/// vehicle's place along it).
void add_flight(std::vector<EventField>& fields, const PathFollower& f) {
  fields.push_back({"speed", f.speed()});
  fields.push_back({"duration", f.duration()});
  fields.push_back({"path", plan_points(f.path())});
}

}  // namespace

ActionStatus FlyAction::fail(Context& ctx, Flight* flight, const std::string& why,
                             const YawPose* goal) {
  ctx.note("plan_failed", why);
  if (flight != nullptr) {
    flight->set_plan_failed(true);
    flight->leg() = {};
    if (goal != nullptr)
      flight->add_failed_goal({ctx.now(), std::string(ctx.maneuver_path()), goal->position, why});
  }
  phase_ = Phase::Done;
  return ActionStatus::Failed;
}

void FlyAction::start(Context& ctx) {
  phase_ = Phase::Done;
  Flight* flight = ctx.service<Flight>();
  if (flight == nullptr) {
    ctx.note("error", "no world is bound to this run (run it with --map)");
    return;
  }
  flight->sync(ctx);
  speed_ = ctx.param_number("SPEED").value_or(1.0);
  replan_ = ctx.param_number("REPLAN").value_or(0.0) != 0.0;
  auto leg = make_leg(ctx, *flight);
  if (!leg) {
    fail(ctx, flight, leg.error());
    phase_ = Phase::Done;
    return;
  }
  leg_ = std::move(*leg);
  leg_.request.planner = ctx.param_text("PLANNER").value_or(default_planner());
  time_limit_ = ctx.param_number("TIME_LIMIT")
                    .value_or(default_time_limit(base_time_limit(), leg_.request,
                                                 flight->space().checker().resolution()));
  attempts_ = static_cast<int>(
      std::clamp(ctx.param_number("ATTEMPTS").value_or(2.0), 1.0, double{kMaxAttempts}));
  leg_.request.budget = budget_for(time_limit_);
  if (leg_.direct && path_free(flight->space(), *leg_.direct)) {
    auto f = PathFollower::make(*leg_.direct, speed_, flight->limits());
    std::vector<EventField> fields{{"planner", std::string("direct")},
                                   {"raw_length", path_length(*leg_.direct)},
                                   {"length", path_length(*leg_.direct)},
                                   {"min_clearance", min_clearance(flight->space(), *leg_.direct)}};
    if (f) add_flight(fields, *f);
    ctx.emit("plan", "direct path is free", std::move(fields));
    if (!f) {
      fail(ctx, flight, f.error(), &leg_.request.goal);
      return;
    }
    follower_ = std::move(*f);
    flight->add_planned({ctx.now(), std::string(ctx.maneuver_path()), *leg_.direct});
    flight->set_plan_failed(false);
    phase_ = Phase::Flying;
    return;
  }
  submit_plan(ctx, *flight, flight->pose(), 1);
}

void FlyAction::submit_plan(Context& ctx, Flight& flight, const YawPose& from, int attempt) {
  auto job = std::make_shared<Job>(Job{leg_.request, flight.space(), {}});
  job->request.start = from;
  job->request.seed = flight.next_plan_seed(ctx.seed());
  attempt_ = attempt;
  const double limit = attempt_time_limit(time_limit_, attempt);
  job->request.budget = budget_for(limit);
  if (flight.wall_bounded()) job->request.budget.wall_seconds = limit;
  const PlannerInfo* info = find_planner(job->request.planner);
  // Optimising planners spend their whole budget: TIME_LIMIT of virtual time. Others finish
  // when they find a path: one engine step.
  const Micros cost =
      info != nullptr && info->optimizing ? limits::to_micros(limit) : ctx.step_period();
  job_ = job;
  submitted_ = ctx.now();
  handle_ = ctx.submit_stoppable(
      [job](std::stop_token stop) { job->result = plan(job->request, job->space, stop); }, cost);
  phase_ = Phase::Planning;
}

std::string FlyAction::budget_failure(const std::string& why, int attempt, bool retry) const {
  const double limit = attempt_time_limit(time_limit_, attempt);
  if (retry)
    return fmt::format("{} at TIME_LIMIT {:g} s; attempt {} of {} follows with {:g} s", why, limit,
                       attempt, attempts_, attempt_time_limit(time_limit_, attempt + 1));
  if (attempt > 1)
    return fmt::format(
        "{} at TIME_LIMIT {:g} s, after {} attempts from {:g} s: the goal may lie where the "
        "start cannot reach (`manobra map info --vehicle V` counts the map's connected free "
        "parts), or give a larger TIME_LIMIT or ATTEMPTS",
        why, limit, attempt, time_limit_);
  return fmt::format(
      "{} at TIME_LIMIT {:g} s: give a larger TIME_LIMIT, or ATTEMPTS above 1 to retry with "
      "twice the budget",
      why, limit);
}

ActionStatus FlyAction::finish_plan(Context& ctx, Flight& flight) {
  const YawPose* goal = &job_->request.goal;
  if (handle_->state() == mission::JobState::Failed)
    return fail(ctx, &flight, handle_->error(), goal);
  const PlanResult& r = job_->result;
  const double seconds = static_cast<double>(ctx.now() - submitted_) / 1e6;
  // Only a plan that spent its budget is tried again: a bad start or goal stays bad.
  const bool retry = r.status == PlanStatus::NoSolution && attempt_ < attempts_;
  std::vector<mission::EventField> fields{{"planner", job_->request.planner},
                                          {"status", std::string(plan_status_name(r.status))},
                                          {"planning_time", seconds},
                                          {"raw_length", r.raw_length},
                                          {"length", r.length},
                                          {"min_clearance", r.min_clearance},
                                          {"checks", static_cast<std::int64_t>(r.checks)}};
  if (attempt_ > 1 || retry) {  // a first plan that needs no second reads as it always did
    fields.push_back({"attempt", std::int64_t{attempt_}});
    fields.push_back({"time_limit", attempt_time_limit(time_limit_, attempt_)});
  }
  const std::string message =
      r.status == PlanStatus::NoSolution ? budget_failure(r.message, attempt_, retry) : r.message;
  tl::expected<PathFollower, std::string> f = tl::unexpected(std::string());
  if (r.status == PlanStatus::Solved) {
    f = PathFollower::make(r.path, speed_, flight.limits());
    if (f) add_flight(fields, *f);
  }
  ctx.emit("plan", r.status == PlanStatus::Solved ? "solved" : message, std::move(fields));
  if (retry) {
    submit_plan(ctx, flight, job_->request.start, attempt_ + 1);
    return ActionStatus::Running;
  }
  if (r.status != PlanStatus::Solved) return fail(ctx, &flight, message, goal);
  if (!f) return fail(ctx, &flight, f.error(), goal);
  follower_ = std::move(*f);
  flight.add_planned({ctx.now(), std::string(ctx.maneuver_path()), r.path});
  flight.set_plan_failed(false);
  phase_ = Phase::Flying;
  return ActionStatus::Running;
}

ActionStatus FlyAction::fly(Context& ctx, Flight& flight) {
  follower_->advance(static_cast<double>(ctx.step_period()) / 1e6);
  flight.move_to(follower_->pose(), ctx.now(), ctx.maneuver_path());
  flight.leg() = {follower_->remaining(), follower_->progress(), true};
  const WorldSpace space = flight.space();
  if (!space.pose_free(follower_->pose())) {
    const auto& p = follower_->pose().position;
    ctx.emit("collision", "the vehicle is in collision",
             {{"x", p.x()}, {"y", p.y()}, {"z", p.z()}});
    flight.leg() = {};
    phase_ = Phase::Done;
    return ActionStatus::Failed;
  }
  if (follower_->arrived()) {
    const auto& p = follower_->pose().position;
    ctx.emit("arrived", "", {{"x", p.x()}, {"y", p.y()}, {"z", p.z()}});
    flight.leg() = {};
    phase_ = Phase::Done;
    return ActionStatus::Succeeded;
  }
  if (replan_ && !path_free(space, follower_->remaining())) {
    ctx.note("replan", "the remaining path is blocked");
    leg_.direct.reset();
    submit_plan(ctx, flight, follower_->pose(), 1);
  }
  return ActionStatus::Running;
}

ActionStatus FlyAction::step(Context& ctx) {
  Flight* flight = ctx.service<Flight>();
  if (flight == nullptr || phase_ == Phase::Done) return ActionStatus::Failed;
  flight->sync(ctx);
  if (phase_ == Phase::Planning) {
    if (!handle_->ready()) return ActionStatus::Running;
    return finish_plan(ctx, *flight);
  }
  return fly(ctx, *flight);
}

void FlyAction::halt(Context& ctx) {
  if (handle_) handle_->request_stop();
  if (Flight* flight = ctx.service<Flight>(); flight != nullptr) flight->leg() = {};
  phase_ = Phase::Done;
}

std::vector<mission::ParamSpec> fly_params(double base_time_limit) {
  namespace param = mission::param;
  return {param::choice("PLANNER", planner_names(), std::nullopt, "OMPL geometric planner"),
          param::number("TIME_LIMIT", "s", std::nullopt,
                        fmt::format("planning work: {:g} checks and {:g} iterations a second "
                                    "(default {:g} s per {:g} voxels of the leg, {:g} to {:g} s)",
                                    kChecksPerSecond, kIterationsPerSecond, base_time_limit,
                                    kVoxelsPerSecond, base_time_limit, kMaxDefaultTimeLimit),
                        0.01, 600),
          param::integer("ATTEMPTS", "", 2,
                         "plans tried while they spend their budget, each with twice the budget", 1,
                         kMaxAttempts),
          param::number("SPEED", "m/s", 1, "flying speed (clamped to the vehicle's)",
                        limits::kMinSpeed, limits::kMaxSpeed),
          param::boolean("REPLAN", false, "replan when the remaining path becomes blocked")};
}

std::vector<mission::ParamSpec> point_params(const std::string& what) {
  std::vector<mission::ParamSpec> out;
  for (const char* axis : {"X", "Y", "Z"}) {
    std::string lower(axis);
    lower[0] = static_cast<char>(lower[0] - 'A' + 'a');
    out.push_back(param::number(axis, "m", std::nullopt, what + " " + lower,
                                -limits::kMaxCoordinate, limits::kMaxCoordinate));
  }
  return out;
}

tl::expected<Eigen::Vector3d, std::string> goal_point(Context& ctx, const Flight& flight,
                                                      const Eigen::Vector3d& from) {
  if (auto target = ctx.param_text("TARGET"); target && !target->empty()) {
    if (auto p = flight.point(*target)) return *p;
    return tl::unexpected("unknown named point \"" + *target + "\"");
  }
  Eigen::Vector3d p = from;
  bool any = false;
  const char* names[3] = {"X", "Y", "Z"};
  for (int i = 0; i < 3; ++i) {
    if (auto v = ctx.param_number(names[i])) {
      p[i] = *v;
      any = true;
    }
  }
  if (!any) return tl::unexpected(std::string("give X, Y, Z or TARGET"));
  return p;
}

PlanRequest request_to(const Flight& flight, const YawPose& goal) {
  return request_between(flight.space().bounds(), flight.pose(), goal);
}

}  // namespace manobra::planning::actions
