// The OMPL geometric planners manobra offers, by name. Listable, so the mission language can check
// a PLANNER parameter at load time (a Choice parameter over planner_names()).
#pragma once

#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace manobra::planning {

struct PlannerInfo {
  std::string_view name;         ///< OMPL's class name, e.g. "RRTConnect"
  bool optimizing = false;       ///< asymptotically (near-)optimal: uses the whole budget
  bool deterministic = true;     ///< same seed and budget give the same path (see docs/planning.md)
  std::string_view description;  ///< one line
};

/// Default planner of actions that only need a feasible path.
constexpr std::string_view kDefaultPlanner = "RRTConnect";
/// Default planner of actions that optimise (the tunnel's clearance).
constexpr std::string_view kDefaultOptimizingPlanner = "RRTstar";

/// Every planner, in a stable order (RRTConnect first).
std::span<const PlannerInfo> planner_catalog();

/// Names only, same order: for ParamSpec::choices.
std::vector<std::string> planner_names();

/// Exact, case-sensitive match on the name; nullptr when unknown.
const PlannerInfo* find_planner(std::string_view name);

}  // namespace manobra::planning
