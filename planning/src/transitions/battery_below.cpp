// battery_below: the battery is under PERCENT (energy spent per metre flown and per second).
//   <TTRANS="battery_below" PERCENT="20" JPM="go_home">
#include "transitions/watch.h"

namespace manobra::planning::transitions {

MANOBRA_PLANNING_TRANSITION(battery_below) {
  mission::TransitionEntry e;
  e.name = "battery_below";
  e.description = "battery under PERCENT";
  e.params = {param::number("PERCENT", "%", std::nullopt, "threshold", 0.0, 100.0).required()};
  e.factory = flight_condition([](mission::Context& ctx, const Flight& flight) {
    return flight.battery_percent() < ctx.param_number("PERCENT").value_or(0.0);
  });
  return e;
}

}  // namespace manobra::planning::transitions
