// The common part of planner-backed actions: plan on the engine's worker pool, then fly the path
// at SPEED, replanning when REPLAN="1" and the remaining path becomes blocked.
// Common parameters: PLANNER (default RRTConnect), TIME_LIMIT (s), SPEED (m/s), REPLAN (0/1).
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

 private:
  struct Job;
  /// Ends the action failed; `goal`, when known, is marked on the run's picture with `why`.
  mission::ActionStatus fail(mission::Context& ctx, Flight* flight, const std::string& why,
                             const YawPose* goal = nullptr);
  void submit_plan(mission::Context& ctx, Flight& flight, const YawPose& from);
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
};

/// PLANNER, TIME_LIMIT, SPEED, REPLAN.
std::vector<mission::ParamSpec> fly_params(double default_time_limit = 1.0);

/// X, Y, Z of a point ("goal x", …), each within limits::kMaxCoordinate of the origin.
std::vector<mission::ParamSpec> point_params(const std::string& what);

/// Where X, Y, Z (any given; the others from `from`) or TARGET (a named point) put the goal.
tl::expected<Eigen::Vector3d, std::string> goal_point(mission::Context& ctx, const Flight& flight,
                                                      const Eigen::Vector3d& from);

/// The request skeleton from the current pose to `goal` within the world's bounds.
PlanRequest request_to(const Flight& flight, const YawPose& goal);

}  // namespace manobra::planning::actions
