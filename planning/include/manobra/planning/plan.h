// One planning query: start → goal over a SpaceQuery with a named OMPL planner.
//
// Determinism: the planner's random numbers are seeded from PlanRequest::seed, and termination is
// decided by a work budget (checks and planner iterations) counted by manobra, not by a clock, so
// the same request over the same space gives the same path byte for byte on any machine load. An
// optional wall-time cap (for real-time runs) makes the result depend on the machine; it is off
// unless set.
//
// Thread-safety: plan() may be called from any thread. Plans are serialised process-wide (OMPL's
// seed generator and message handler are global), so concurrent calls wait for each other.
#pragma once

#include <cstdint>
#include <optional>
#include <stop_token>
#include <string>
#include <string_view>
#include <vector>

#include "manobra/planning/geometry.h"
#include "manobra/planning/space_query.h"

namespace manobra::planning {

enum class SpaceKind {
  PositionYaw,     ///< R³ × SO(2): free 3-D motion with a heading (multirotor, AUV)
  DubinsAltitude,  ///< Dubins curves in x-y with a minimum turn radius, altitude linear along them
};

enum class Objective {
  Length,              ///< shortest path
  ClearanceAndLength,  ///< length + weight · ∫ 1/clearance ds: keeps away from walls
};

/// Planning work allowed. Both limits count; 0 means "no limit" for the wall cap only.
struct Budget {
  std::uint64_t max_checks = 200'000;     ///< state checks plus motion-check samples
  std::uint64_t max_iterations = 50'000;  ///< planner loop iterations (termination tests)
  double wall_seconds = 0.0;              ///< 0: none (deterministic); > 0: also stop by time
};

struct PlanRequest {
  std::string planner{"RRTConnect"};
  SpaceKind space = SpaceKind::PositionYaw;
  double turn_radius = 1.0;  ///< m, DubinsAltitude only
  world::Aabb bounds{world::Point::Zero(),
                     world::Point::Zero()};  ///< where to plan; see plannable()
  YawPose start;
  YawPose goal;
  double goal_tolerance = 0.05;  ///< in the space's metric; the exact goal is appended when free
  Objective objective = Objective::Length;
  double clearance_weight = 1.0;  ///< for ClearanceAndLength
  /// States farther than this from the straight segment start→goal are invalid (straight's
  /// MAX_DEVIATION); unset: no corridor.
  std::optional<double> max_deviation;
  Budget budget;
  std::uint32_t seed = 1;
  /// Shorten and smooth the path (Length objective only): OMPL's PathSimplifier with shortcuts,
  /// and B-spline smoothing in R³ × yaw only (docs/planning.md).
  bool simplify = true;
};

enum class PlanStatus {
  Solved,
  NoSolution,    ///< budget spent without an exact solution
  InvalidStart,  ///< the start pose is in collision or outside the bounds/corridor
  InvalidGoal,   ///< the goal pose is in collision or outside the bounds/corridor
  UnknownPlanner,
  InvalidRequest,  ///< bad bounds, radius, budget …; see PlanResult::message
  PlannerError,    ///< OMPL refused the problem; see PlanResult::message
  Stopped,         ///< a stop was requested before a path was found
};

std::string_view plan_status_name(PlanStatus status);

struct PlanResult {
  PlanStatus status = PlanStatus::NoSolution;
  Path path;  ///< start … goal, dense enough to follow by straight segments; empty unless Solved
  double length = 0.0;           ///< m, Euclidean along `path`
  double raw_length = 0.0;       ///< m, the same along the planner's path before simplification
  double min_clearance = 0.0;    ///< m, measured along `path` (SpaceQuery::measured_clearance)
  std::uint64_t checks = 0;      ///< work done (the budget's unit), including simplification
  std::uint64_t iterations = 0;  ///< termination tests made by the planner
  double wall_seconds = 0.0;  ///< measured; machine-dependent, never part of a deterministic trace
  std::string message;        ///< why, when not Solved
  std::vector<std::string> planner_messages;  ///< OMPL's warnings and errors during this plan
};

/// Plans. Never throws; every failure is a status with a message. A stop request (the action
/// was halted) ends planning early with NoSolution.
PlanResult plan(const PlanRequest& request, const SpaceQuery& query, std::stop_token stop = {});

}  // namespace manobra::planning
