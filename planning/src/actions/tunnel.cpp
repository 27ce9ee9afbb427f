// tunnel / túnel / tunel: traverse a narrow passage (LENGTH along the heading, or to TARGET or
// X, Y, Z) keeping as far from the walls as it can: path length plus a clearance cost, with an
// asymptotically optimal planner (RRTstar by default) over its whole TIME_LIMIT. The plan event
// reports the path's minimum clearance.
//   <MAC="tunnel" LENGTH="40" TIME_LIMIT="2">     <MAC="túnel" TARGET="tunnel_exit">
#include <cmath>

#include "actions/fly.h"

namespace manobra::planning::actions {
namespace {

class TunnelAction final : public FlyAction {
  std::string default_planner() const override { return std::string(kDefaultOptimizingPlanner); }
  double base_time_limit() const override { return kBaseTunnelTimeLimit; }
  tl::expected<LegSpec, std::string> make_leg(mission::Context& ctx, Flight& flight) override {
    const YawPose& from = flight.pose();
    Eigen::Vector3d goal = from.position;
    if (auto length = ctx.param_number("LENGTH")) {
      goal += Eigen::Vector3d(std::cos(from.yaw), std::sin(from.yaw), 0.0) * *length;
    } else {
      auto p = goal_point(ctx, flight, from.position);
      if (!p) return tl::unexpected(std::string("give LENGTH, X, Y, Z or TARGET"));
      goal = *p;
    }
    return tunnel_leg(flight.space().bounds(), from, goal,
                      ctx.param_number("CLEARANCE_WEIGHT").value_or(1.0));
  }
};

}  // namespace

MANOBRA_PLANNING_ACTION(tunnel) {
  mission::ActionEntry e;
  e.name = "tunnel";
  e.aliases = {"túnel", "tunel"};
  e.description = "traverse a passage maximising clearance (optimising planner)";
  e.params = fly_params(kBaseTunnelTimeLimit);
  e.params.push_back(
      param::number("LENGTH", "m", std::nullopt, "distance ahead", 0.0, limits::kMaxDistance));
  for (auto& p : point_params("goal")) e.params.push_back(std::move(p));
  e.params.push_back(param::text("TARGET", std::nullopt, "a named point of the map"));
  e.params.push_back(
      param::number("CLEARANCE_WEIGHT", "", 1, "weight of the clearance cost against length", 0));
  e.factory = [] { return std::make_unique<TunnelAction>(); };
  return e;
}

}  // namespace manobra::planning::actions
