// curve / curva: turn by ANGLE degrees (positive left) on RADIUS, never tighter than the
// vehicle's minimum turn radius. The arc when free; otherwise a curvature-feasible (Dubins +
// altitude) path to the arc's end pose.
//   <MAC="curve" ANGLE="90" RADIUS="3" SPEED="1">
#include <algorithm>

#include "actions/fly.h"

namespace manobra::planning::actions {
namespace {

class CurveAction final : public FlyAction {
  tl::expected<LegSpec, std::string> make_leg(mission::Context& ctx, Flight& flight) override {
    const double radius =
        std::max(ctx.param_number("RADIUS").value_or(1.0), flight.vehicle().min_turn_radius);
    return curve_leg(flight.space().bounds(), flight.pose(),
                     ctx.param_number("ANGLE").value_or(0.0), radius);
  }
};

}  // namespace

MANOBRA_PLANNING_ACTION(curve) {
  mission::ActionEntry e;
  e.name = "curve";
  e.aliases = {"curva"};
  e.description = "turn by ANGLE degrees (positive left) on RADIUS";
  e.params = fly_params();
  e.params.push_back(param::number("ANGLE", "deg", std::nullopt, "turn, positive left",
                                   -limits::kMaxAngle, limits::kMaxAngle)
                         .required());
  e.params.push_back(param::number("RADIUS", "m", 2, "turn radius (at least the vehicle's)", 0.01,
                                   limits::kMaxDistance));
  e.factory = [] { return std::make_unique<CurveAction>(); };
  return e;
}

}  // namespace manobra::planning::actions
