// low_light: dark here (a roof above the vehicle, as in a tunnel); with EXEC="1" its function
// switches the vehicle's lights on.
//   <TTRANS="low_light" EXEC="1" TIME="0.5">
#include "transitions/watch.h"

namespace manobra::planning::transitions {

MANOBRA_PLANNING_TRANSITION(low_light) {
  mission::TransitionEntry e;
  e.name = "low_light";
  e.description = "dark (a roof above); its function switches the lights on";
  e.factory =
      flight_condition([](mission::Context&, const Flight& flight) { return flight.dark(); });
  e.execute = [](mission::Context& ctx) {
    Flight* flight = ctx.service<Flight>();
    if (flight == nullptr || flight->lights()) return;
    flight->set_lights(true);
    ctx.note("lights", "on");
  };
  return e;
}

}  // namespace manobra::planning::transitions
