// clearance_below: the vehicle is closer than METERS to the nearest obstacle.
//   <TTRANS="clearance_below" METERS="0.5" JPM="slow">
#include "transitions/watch.h"

namespace manobra::planning::transitions {

MANOBRA_PLANNING_TRANSITION(clearance_below) {
  mission::TransitionEntry e;
  e.name = "clearance_below";
  e.description = "clearance to the nearest obstacle below METERS";
  e.params = {param::number("METERS", "m", std::nullopt, "threshold", -limits::kMaxDistance,
                            limits::kMaxDistance)
                  .required()};
  e.factory = flight_condition([](mission::Context& ctx, const Flight& flight) {
    return flight.space().measured_clearance(flight.pose()) <
           ctx.param_number("METERS").value_or(0.0);
  });
  return e;
}

}  // namespace manobra::planning::transitions
