// planning's actions and transitions, added to a mission registry.
//   actions: straight (recta), curve (curva), tunnel (túnel, tunel), goto, home, hover
//   transitions: progress, obstacle_ahead, path_blocked, plan_failed, near, clearance_below,
//                battery_below, low_light (EXEC: lights on), light_ok (EXEC: lights off)
// They need a Flight service in the run (see flight.h); without one, actions fail with a note
// and transitions read false.
#pragma once

#include "manobra/mission/registry.h"

namespace manobra::planning {

/// Ok, or the first status other than Ok (a name already taken).
mission::RegisterStatus register_planning(mission::Registry& registry);

}  // namespace manobra::planning
