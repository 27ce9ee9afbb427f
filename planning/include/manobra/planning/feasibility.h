// The feasibility check: a loaded mission against its world (map, vehicle, named points, start)
// before anything runs. What `manobra check MISSION --map FILE [--plan]` reports and what
// `manobra run` refuses to start on. Findings are data (the library never prints), each at the
// file:line:col of its action:
//
//   - a planning action without a map (<MAP>);
//   - goto or tunnel with no goal at all (<R>), a TARGET or a POINTS item that names no point or
//     is not x,y,z (<AV>, with "did you mean");
//   - the start, every named point used and every explicit coordinate outside the map's bounds
//     or where the vehicle may not be: occupied, unknown (for `unknown: occupied`), too close to
//     an obstacle; each with the nearest free place (<MAP>);
//   - vehicle limits: a ground vehicle asked to climb (<MAP>); a SPEED above the vehicle's
//     maximum, a curve RADIUS below its minimum turn radius, a climb steeper than its climb rate
//     allows at that speed (warnings: the run clamps them, the mission still flies);
//   - with `plan`: every leg of the mission's first path planned as the action would plan it,
//     from where the mission would be, with the action's own budget; each leg that fails (<MAP>).
//
// Parameters given as `$var` are not checked (their values are the run's); the path is followed
// no further than an action whose goal depends on one.
//
// Thread-safety: a pure function of its arguments (planning is serialised as plan() is).
#pragma once

#include <cstdint>
#include <stop_token>
#include <string>
#include <vector>

#include "manobra/mission/analysis.h"
#include "manobra/mission/diagnostics.h"
#include "manobra/mission/model.h"
#include "manobra/planning/binding.h"
#include "manobra/planning/plan.h"

namespace manobra::planning {

struct FeasibilityOptions {
  bool plan = false;           ///< plan every leg of the first path
  std::uint64_t seed = 0;      ///< the run's seed: the legs get the seeds the run's plans would
  double probe_radius = 10.0;  ///< how far the nearest free place is looked for (m)
  std::stop_token stop = {};   ///< ends planning early (the legs left are not planned)
};

/// One leg of the first path and, with `plan`, what planning it gave.
struct LegCheck {
  std::string action;  ///< canonical name
  mission::Location where;
  YawPose from;
  YawPose goal;
  bool planned = false;  ///< false without `plan` (or once stopped)
  bool direct = false;   ///< the action's own direct path (straight, curve arc) is free
  PlanStatus status = PlanStatus::Solved;
  std::string message;  ///< why, when not solved
  double length = 0.0;
  std::uint64_t checks = 0;
};

struct Feasibility {
  mission::Diagnostics errors;             ///< file order per check
  std::vector<mission::Warning> warnings;  ///< WarningKind::VehicleLimit
  std::vector<LegCheck> legs;              ///< the first path, in flying order
  bool ok() const { return errors.empty(); }
};

/// Whether the action (canonical name) is one of planning's flying actions, which need a map.
bool needs_map(std::string_view action);

/// Checks `model` against `binding` (nullptr: no map was given: then only the checks that need
/// none, and an error for every planning action).
Feasibility check_feasibility(const mission::MissionModel& model, const Binding* binding,
                              const FeasibilityOptions& options = {});

}  // namespace manobra::planning
