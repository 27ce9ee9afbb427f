#include "manobra/planning/register.h"

#include "actions/fly.h"
#include "transitions/watch.h"

namespace manobra::planning {

mission::RegisterStatus register_planning(mission::Registry& registry) {
  using namespace actions;
  using namespace transitions;
  for (auto make :
       {straight_entry, curve_entry, tunnel_entry, goto_entry, waypoints_entry, home_entry,
        hover_entry}) {
    if (auto s = registry.add_action(make()); s != mission::RegisterStatus::Ok) return s;
  }
  for (auto make :
       {progress_entry, obstacle_ahead_entry, path_blocked_entry, plan_failed_entry, near_entry,
        clearance_below_entry, battery_below_entry, low_light_entry, light_ok_entry}) {
    if (auto s = registry.add_transition(make()); s != mission::RegisterStatus::Ok) return s;
  }
  return mission::RegisterStatus::Ok;
}

}  // namespace manobra::planning
