// The legs the planning actions fly, as pure functions of where the vehicle is and the action's
// parameters: the actions build their legs with them, and the feasibility check builds the same
// legs before anything runs.
#pragma once

#include <Eigen/Core>
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <tl/expected.hpp>
#include <vector>

#include "manobra/planning/geometry.h"
#include "manobra/planning/plan.h"

namespace manobra::planning::actions {

/// Planning work per second of TIME_LIMIT: the budget that makes simulated runs deterministic.
constexpr double kChecksPerSecond = 100'000;
constexpr double kIterationsPerSecond = 5'000;

/// What an action wants flown from the current pose.
struct LegSpec {
  PlanRequest request;  ///< start, goal, space … (planner and budget filled in by FlyAction)
  std::optional<Path> direct;  ///< a path to fly as is when it is free (straight, curve arcs)
};

/// The planning work TIME_LIMIT seconds allow (its checks and iterations).
Budget budget_for(double time_limit);

/// TIME_LIMIT's base when a mission gives none: 1 s, 2 s for tunnel's optimising plan.
constexpr double kBaseTimeLimit = 1.0;
constexpr double kBaseTunnelTimeLimit = 2.0;
/// Straight-line voxels one second of default budget is sized for, and the most seconds a
/// default reaches (TIME_LIMIT itself may be set up to 600).
constexpr double kVoxelsPerSecond = 100.0;
constexpr double kMaxDefaultTimeLimit = 60.0;
/// The most plans ATTEMPTS may ask for; each doubles the one before's budget.
constexpr int kMaxAttempts = 8;

/// TIME_LIMIT when the mission gives none: `base` seconds per kVoxelsPerSecond voxels of the
/// leg's straight-line length, rounded up to 0.01 s (at least `base`, at most
/// kMaxDefaultTimeLimit). A sampling
/// planner needs iterations in proportion to how far it must reach: a goto across a 200 m floor
/// at 0.2 m gets 10 s of work where a 20 m one gets 1 s.
double default_time_limit(double base, const PlanRequest& request, double resolution);

/// The TIME_LIMIT of attempt `attempt` (1 for the first): doubled each time, at most 600 s.
double attempt_time_limit(double time_limit, int attempt);

/// The request skeleton from `from` to `goal` within `bounds`.
PlanRequest request_between(const world::Aabb& bounds, const YawPose& from, const YawPose& goal);

/// straight: LENGTH ahead along the heading, CLIMB up over it; a detour within MAX_DEVIATION.
LegSpec straight_leg(const world::Aabb& bounds, const YawPose& from, double length, double climb,
                     double max_deviation);

/// curve: ANGLE degrees (positive left) on `radius` (already at least the vehicle's minimum).
LegSpec curve_leg(const world::Aabb& bounds, const YawPose& from, double angle_degrees,
                  double radius);

/// tunnel: to `goal` (the heading kept), length plus `clearance_weight` times the clearance cost.
LegSpec tunnel_leg(const world::Aabb& bounds, const YawPose& from, const Eigen::Vector3d& goal,
                   double clearance_weight);

/// waypoints: the points of POINTS (x,y,z triples and names of `named`, ';'-separated), or why
/// an item is bad ("POINTS item 2 \"8,2\": expected three numbers x,y,z"). Defined in
/// waypoints.cpp.
tl::expected<std::vector<Eigen::Vector3d>, std::string> parse_waypoints(
    std::string_view text, const std::map<std::string, Eigen::Vector3d>& named);

}  // namespace manobra::planning::actions
