// light_ok: daylight (nothing above the vehicle); with EXEC="1" its function switches the
// vehicle's lights off.
//   <TTRANS="light_ok" EXEC="1" TIME="0.5">
#include "transitions/watch.h"

namespace manobra::planning::transitions {

MANOBRA_PLANNING_TRANSITION(light_ok) {
  mission::TransitionEntry e;
  e.name = "light_ok";
  e.description = "light enough (no roof above); its function switches the lights off";
  e.factory =
      flight_condition([](mission::Context&, const Flight& flight) { return !flight.dark(); });
  e.execute = [](mission::Context& ctx) {
    Flight* flight = ctx.service<Flight>();
    if (flight == nullptr || !flight->lights()) return;
    flight->set_lights(false);
    ctx.note("lights", "off");
  };
  return e;
}

}  // namespace manobra::planning::transitions
