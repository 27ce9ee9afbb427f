// obstacle_ahead: the remaining path meets an obstacle within DISTANCE metres (current map).
//   <TTRANS="obstacle_ahead" DISTANCE="5" JPM="avoid">
#include "transitions/watch.h"

namespace manobra::planning::transitions {

/// The first DISTANCE metres of a path.
Path path_prefix(const Path& path, double distance) {
  Path out;
  if (path.empty()) return out;
  out.push_back(path.front());
  double left = distance;
  for (std::size_t i = 1; i < path.size() && left > 0.0; ++i) {
    const double len = (path[i].position - path[i - 1].position).norm();
    if (len <= left) {
      out.push_back(path[i]);
      left -= len;
    } else {
      out.push_back(interpolate(path[i - 1], path[i], left / len));
      left = 0.0;
    }
  }
  return out;
}

MANOBRA_PLANNING_TRANSITION(obstacle_ahead) {
  mission::TransitionEntry e;
  e.name = "obstacle_ahead";
  e.description = "the remaining path meets an obstacle within DISTANCE";
  e.params = {param::number("DISTANCE", "m", std::nullopt, "look-ahead along the path", 0.0,
                            limits::kMaxDistance)
                  .required()};
  e.factory = flight_condition([](mission::Context& ctx, const Flight& flight) {
    if (!flight.leg().active) return false;
    const Path ahead =
        path_prefix(flight.leg().remaining, ctx.param_number("DISTANCE").value_or(0));
    return !path_free(flight.space(), ahead);
  });
  return e;
}

}  // namespace manobra::planning::transitions
