// The seed's directed graph of a mission: maneuvers are nodes, transitions are edges.
// Sequences are drawn side by side, each with its start marked; an action holding sub-maneuvers
// is a cluster nested in its maneuver's cluster; transitions that only execute (no JPM) are
// listed on their maneuver. Output is deterministic: the same model gives the same bytes.
//
// Thread-safety: pure functions of the model.
#pragma once

#include <string>

#include "manobra/mission/model.h"

namespace manobra::mission {

enum class GraphFormat { Dot, Mermaid };

/// Graphviz DOT (render with `dot -Tsvg`) or a Mermaid flowchart.
std::string mission_graph(const MissionModel& mission, GraphFormat format);

/// Seconds from microseconds without trailing zeros: 1500000 -> "1.5".
std::string seconds_text(Micros micros);

}  // namespace manobra::mission
