// path_blocked: the remaining path is no longer free.
//   <TTRANS="path_blocked" JPM="replan">
#include "transitions/watch.h"

namespace manobra::planning::transitions {

MANOBRA_PLANNING_TRANSITION(path_blocked) {
  mission::TransitionEntry e;
  e.name = "path_blocked";
  e.description = "the remaining path is no longer free";
  e.factory = flight_condition([](mission::Context&, const Flight& flight) {
    return flight.leg().active && !path_free(flight.space(), flight.leg().remaining);
  });
  return e;
}

}  // namespace manobra::planning::transitions
