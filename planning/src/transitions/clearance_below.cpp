// clearance_below: the vehicle is closer than METERS to the nearest obstacle.
//   <TTRANS="clearance_below" METERS="0.5" JPM="slow">
#include "transitions/watch.h"

namespace manobra::planning::transitions {

mission::TransitionEntry clearance_below_entry() {
  mission::TransitionEntry e;
  e.name = "clearance_below";
  e.description = "clearance to the nearest obstacle below METERS";
  auto m = actions::number_param("METERS", "m", std::nullopt, "threshold");
  m.required = true;
  e.params = {m};
  e.factory = flight_condition([](mission::Context& ctx, const Flight& flight) {
    return flight.space().clearance(flight.pose()) < ctx.param_number("METERS").value_or(0.0);
  });
  return e;
}

}  // namespace manobra::planning::transitions
