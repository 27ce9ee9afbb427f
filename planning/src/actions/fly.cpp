#include "actions/fly.h"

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
  const double limit = ctx.param_number("TIME_LIMIT").value_or(1.0);
  leg_.request.budget = budget_for(limit);
  if (leg_.direct && path_free(flight->space(), *leg_.direct)) {
    ctx.emit("plan", "direct path is free",
             {{"planner", std::string("direct")},
              {"raw_length", path_length(*leg_.direct)},
              {"length", path_length(*leg_.direct)},
              {"min_clearance", min_clearance(flight->space(), *leg_.direct)}});
    auto f = PathFollower::make(*leg_.direct, speed_, flight->limits());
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
  submit_plan(ctx, *flight, flight->pose());
}

void FlyAction::submit_plan(Context& ctx, Flight& flight, const YawPose& from) {
  auto job = std::make_shared<Job>(Job{leg_.request, flight.space(), {}});
  job->request.start = from;
  job->request.seed = flight.next_plan_seed(ctx.seed());
  const PlannerInfo* info = find_planner(job->request.planner);
  // Optimising planners spend their whole budget: TIME_LIMIT of virtual time. Others finish
  // when they find a path: one engine step.
  const double limit = ctx.param_number("TIME_LIMIT").value_or(1.0);
  const Micros cost =
      info != nullptr && info->optimizing ? limits::to_micros(limit) : ctx.step_period();
  job_ = job;
  submitted_ = ctx.now();
  handle_ = ctx.submit_stoppable(
      [job](std::stop_token stop) { job->result = plan(job->request, job->space, stop); }, cost);
  phase_ = Phase::Planning;
}

ActionStatus FlyAction::finish_plan(Context& ctx, Flight& flight) {
  const YawPose* goal = &job_->request.goal;
  if (handle_->state() == mission::JobState::Failed)
    return fail(ctx, &flight, handle_->error(), goal);
  const PlanResult& r = job_->result;
  const double seconds = static_cast<double>(ctx.now() - submitted_) / 1e6;
  ctx.emit("plan", r.status == PlanStatus::Solved ? "solved" : r.message,
           {{"planner", job_->request.planner},
            {"status", std::string(plan_status_name(r.status))},
            {"planning_time", seconds},
            {"raw_length", r.raw_length},
            {"length", r.length},
            {"min_clearance", r.min_clearance},
            {"checks", static_cast<std::int64_t>(r.checks)}});
  if (r.status != PlanStatus::Solved) return fail(ctx, &flight, r.message, goal);
  auto f = PathFollower::make(r.path, speed_, flight.limits());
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
    submit_plan(ctx, flight, follower_->pose());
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

std::vector<mission::ParamSpec> fly_params(double default_time_limit) {
  namespace param = mission::param;
  // TIME_LIMIT's default keeps the text form it has always had ("1.000000").
  return {param::choice("PLANNER", planner_names(), std::nullopt, "OMPL geometric planner"),
          param::number("TIME_LIMIT", "s", std::nullopt,
                        "planning budget (work, not wall time, in simulated runs)", 0.01, 600)
              .with_default(std::to_string(default_time_limit)),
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
