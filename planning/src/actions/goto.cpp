// goto: fly to a point, planning round obstacles.
//   <MAC="goto" X="12" Y="3" Z="2" YAW="90" PLANNER="RRTConnect" TIME_LIMIT="1" SPEED="1.5">
//   <MAC="goto" TARGET="tunnel_entry">   (a named point of the map's sidecar file)
#include <numbers>

#include "actions/fly.h"

namespace manobra::planning::actions {
namespace {

class GotoAction final : public FlyAction {
  tl::expected<LegSpec, std::string> make_leg(mission::Context& ctx, Flight& flight) override {
    auto p = goal_point(ctx, flight, flight.pose().position);
    if (!p) return tl::unexpected(p.error());
    YawPose goal{*p, flight.pose().yaw};
    if (auto yaw = ctx.param_number("YAW")) goal.yaw = *yaw * std::numbers::pi / 180.0;
    return LegSpec{request_to(flight, goal), std::nullopt};
  }
};

}  // namespace

MANOBRA_PLANNING_ACTION(goto) {
  mission::ActionEntry e;
  e.name = "goto";
  e.description = "fly to X, Y, Z (or TARGET), planning round obstacles";
  e.params = fly_params();
  for (auto& p : point_params("goal")) e.params.push_back(std::move(p));
  e.params.push_back(param::number("YAW", "deg", std::nullopt, "heading at the goal",
                                   -limits::kMaxAngle, limits::kMaxAngle));
  e.params.push_back(param::text("TARGET", std::nullopt, "a named point of the map"));
  e.factory = [] { return std::make_unique<GotoAction>(); };
  return e;
}

}  // namespace manobra::planning::actions
