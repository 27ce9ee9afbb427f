// straight / recta: LENGTH metres ahead along the current heading (optional CLIMB). The straight
// segment when free; otherwise a planned way to the same end point within MAX_DEVIATION.
//   <MAC="straight" LENGTH="10" CLIMB="1" MAX_DEVIATION="2" SPEED="1">
#include <cmath>

#include "actions/fly.h"

namespace manobra::planning::actions {
namespace {

class StraightAction final : public FlyAction {
  tl::expected<LegSpec, std::string> make_leg(mission::Context& ctx, Flight& flight) override {
    return straight_leg(
        flight.space().bounds(), flight.pose(), ctx.param_number("LENGTH").value_or(0.0),
        ctx.param_number("CLIMB").value_or(0.0), ctx.param_number("MAX_DEVIATION").value_or(2.0));
  }
};

}  // namespace

MANOBRA_PLANNING_ACTION(straight) {
  mission::ActionEntry e;
  e.name = "straight";
  e.aliases = {"recta"};
  e.description = "LENGTH m ahead along the heading; round obstacles within MAX_DEVIATION";
  e.params = fly_params();
  e.params.push_back(
      param::number("LENGTH", "m", std::nullopt, "distance ahead", 0.0, limits::kMaxDistance)
          .required());
  e.params.push_back(param::number("CLIMB", "m", 0, "height gained over the leg",
                                   -limits::kMaxDistance, limits::kMaxDistance));
  e.params.push_back(param::number("MAX_DEVIATION", "m", 2, "how far a detour may stray", 0.01,
                                   limits::kMaxDistance));
  e.factory = [] { return std::make_unique<StraightAction>(); };
  return e;
}

}  // namespace manobra::planning::actions
