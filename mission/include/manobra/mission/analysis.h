// Static analysis of a loaded mission's graph: what loads but is very likely a mistake.
// Warnings are not errors: the mission stays valid and runs as written. They are data (the
// library never prints); `manobra check` and `manobra run` write them to the .log as
// `warning: file:line:col: message` lines, and `manobra graph` marks unreachable maneuvers.
//
// Thread-safety: pure functions of the model.
#pragma once

#include <string>
#include <vector>

#include "manobra/mission/diagnostics.h"
#include "manobra/mission/model.h"

namespace manobra::mission {

enum class WarningKind {
  Unreachable,     ///< no INIT and no transition of an enterable maneuver leads to it
  Trap,            ///< a top-level maneuver from which neither END nor ABORT can be reached
  NoTransition,    ///< a maneuver with no transition at all
  NoAction,        ///< done/failed/ended on a maneuver with no action
  Shadowed,        ///< a transition that repeats an earlier one of its maneuver (never fires)
  ExecEveryCheck,  ///< EXEC without a jump or a TIME: the function may run at every engine step
  VehicleLimit,    ///< an action asks more of the vehicle than it can do (planning's feasibility)
};

struct Warning {
  WarningKind kind = WarningKind::Unreachable;
  Location where;
  std::string message;  ///< one line
};

struct Analysis {
  std::vector<Warning> warnings;  ///< in file order of the elements they are about
  std::vector<bool> reachable;    ///< per maneuver (MissionModel::maneuvers): can be entered
};

/// The mission graph's warnings and which maneuvers can be entered.
Analysis analyse(const MissionModel& model);

/// `warning: file:line:col: message`.
std::string format_warning(const Warning& w);

}  // namespace manobra::mission
