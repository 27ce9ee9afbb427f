// progress: true once FRACTION of the path being flown is travelled.
//   <TTRANS="progress" FRACTION="0.5" JPM="halfway">
#include "transitions/watch.h"

namespace manobra::planning::transitions {

mission::TransitionEntry progress_entry() {
  mission::TransitionEntry e;
  e.name = "progress";
  e.description = "FRACTION of the current path travelled";
  auto f = actions::number_param("FRACTION", "", std::nullopt, "0 to 1", 0.0, 1.0);
  f.required = true;
  e.params = {f};
  e.factory = flight_condition([](mission::Context& ctx, const Flight& flight) {
    return flight.leg().active && flight.leg().progress >= ctx.param_number("FRACTION").value_or(1);
  });
  return e;
}

}  // namespace manobra::planning::transitions
