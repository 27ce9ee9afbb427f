// The common part of planner-backed actions: plan on the engine's worker pool, then fly the path
// at SPEED, replanning when REPLAN="1" and the remaining path becomes blocked.
// Common parameters: PLANNER (default RRTConnect), TIME_LIMIT (s of planning work; by default
// scaled with the leg's length), ATTEMPTS (plans tried, each with twice the budget of the one
// before, while they spend their budget), SPEED (m/s), REPLAN (0/1).
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <tl/expected.hpp>
#include <vector>

#include "actions/legs.h"
#include "actions/registration.h"
#include "manobra/mission/limits.h"
#include "manobra/mission/registry.h"
#include "manobra/planning/flight.h"
#include "manobra/planning/plan.h"
#include "manobra/planning/planners.h"

namespace manobra::planning::actions {

namespace param = mission::param;
namespace limits = mission::limits;

class FlyAction : public mission::Action {
 public:
  void start(mission::Context& ctx) override;
  mission::ActionStatus step(mission::Context& ctx) override;
  void halt(mission::Context& ctx) override;

 protected:
  /// The leg from the flight's current pose, or why there is none.
  virtual tl::expected<LegSpec, std::string> make_leg(mission::Context& ctx, Flight& flight) = 0;
  /// The planner when PLANNER is not given.
  virtual std::string default_planner() const { return std::string(kDefaultPlanner); }
  /// TIME_LIMIT's base when it is not given (default_time_limit() scales it with the leg).
  virtual double base_time_limit() const { return kBaseTimeLimit; }

 private:
  struct Job;
  /// Ends the action failed; `goal`, when known, is marked on the run's picture with `why`.
  mission::ActionStatus fail(mission::Context& ctx, Flight* flight, const std::string& why,
                             const YawPose* goal = nullptr);
  /// Plans from `from` on the worker pool: attempt 1, or a retry with a doubled budget.
  void submit_plan(mission::Context& ctx, Flight& flight, const YawPose& from, int attempt);
  /// The message of a plan that spent its budget: how much, and what follows or what to change.
  std::string budget_failure(const std::string& why, int attempt, bool retry) const;
  mission::ActionStatus finish_plan(mission::Context& ctx, Flight& flight);
  mission::ActionStatus fly(mission::Context& ctx, Flight& flight);

  enum class Phase { Planning, Flying, Done };
  Phase phase_ = Phase::Done;
  LegSpec leg_;
  std::shared_ptr<Job> job_;
  std::shared_ptr<mission::Job> handle_;
  mission::Micros submitted_ = 0;
  std::optional<PathFollower> follower_;
  double speed_ = 1.0;
  bool replan_ = false;
  double time_limit_ = kBaseTimeLimit;  ///< of the first attempt
  int attempts_ = 1;                    ///< ATTEMPTS
  int attempt_ = 1;                     ///< the plan on the worker pool is this attempt
};

/// PLANNER, TIME_LIMIT, ATTEMPTS, SPEED, REPLAN; `base_time_limit` is the base of TIME_LIMIT's
/// scaled default (FlyAction::base_time_limit()).
std::vector<mission::ParamSpec> fly_params(double base_time_limit = kBaseTimeLimit);

/// X, Y, Z of a point ("goal x", …), each within limits::kMaxCoordinate of the origin.
std::vector<mission::ParamSpec> point_params(const std::string& what);

/// Where X, Y, Z (any given; the others from `from`) or TARGET (a named point) put the goal.
tl::expected<Eigen::Vector3d, std::string> goal_point(mission::Context& ctx, const Flight& flight,
                                                      const Eigen::Vector3d& from);

/// The request skeleton from the current pose to `goal` within the world's bounds.
PlanRequest request_to(const Flight& flight, const YawPose& goal);

}  // namespace manobra::planning::actions
