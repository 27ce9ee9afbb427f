// progress: true once FRACTION of the path being flown is travelled.
//   <TTRANS="progress" FRACTION="0.5" JPM="halfway">
#include "transitions/watch.h"

namespace manobra::planning::transitions {

MANOBRA_PLANNING_TRANSITION(progress) {
  mission::TransitionEntry e;
  e.name = "progress";
  e.description = "FRACTION of the current path travelled";
  e.params = {param::number("FRACTION", "", std::nullopt, "0 to 1", 0.0, 1.0).required()};
  e.factory = flight_condition([](mission::Context& ctx, const Flight& flight) {
    return flight.leg().active && flight.leg().progress >= ctx.param_number("FRACTION").value_or(1);
  });
  return e;
}

}  // namespace manobra::planning::transitions
