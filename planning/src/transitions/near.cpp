// near: the vehicle is within RADIUS metres of X, Y, Z (or TARGET).
//   <TTRANS="near" TARGET="home" RADIUS="1" JPM="land">
#include "transitions/watch.h"

namespace manobra::planning::transitions {

MANOBRA_PLANNING_TRANSITION(near) {
  mission::TransitionEntry e;
  e.name = "near";
  e.description = "within RADIUS of X, Y, Z or TARGET";
  e.params = actions::point_params("point");
  e.params.insert(e.params.end(),
                  {param::text("TARGET", std::nullopt, "a named point of the map"),
                   param::number("RADIUS", "m", 1, "distance", 0.0, limits::kMaxDistance)});
  e.factory = flight_condition([](mission::Context& ctx, const Flight& flight) {
    const auto p = actions::goal_point(ctx, flight, flight.pose().position);
    if (!p) return false;
    return (*p - flight.pose().position).norm() <= ctx.param_number("RADIUS").value_or(1.0);
  });
  return e;
}

}  // namespace manobra::planning::transitions
