// plan_failed: the latest plan of the run found no path (or its goal was invalid).
//   <TTRANS="plan_failed" JPM="hold">
#include "transitions/watch.h"

namespace manobra::planning::transitions {

MANOBRA_PLANNING_TRANSITION(plan_failed) {
  mission::TransitionEntry e;
  e.name = "plan_failed";
  e.description = "the latest plan found no path";
  e.factory = flight_condition(
      [](mission::Context&, const Flight& flight) { return flight.plan_failed(); });
  return e;
}

}  // namespace manobra::planning::transitions
