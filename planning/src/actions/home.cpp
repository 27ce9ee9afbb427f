// home: fly back to the start pose of the run.
//   <MAC="home" SPEED="2">
#include "actions/fly.h"

namespace manobra::planning::actions {
namespace {

class HomeAction final : public FlyAction {
  tl::expected<LegSpec, std::string> make_leg(mission::Context&, Flight& flight) override {
    return LegSpec{request_to(flight, flight.start()), std::nullopt};
  }
};

}  // namespace

MANOBRA_PLANNING_ACTION(home) {
  mission::ActionEntry e;
  e.name = "home";
  e.description = "fly back to the start pose";
  e.params = fly_params();
  e.factory = [] { return std::make_unique<HomeAction>(); };
  return e;
}

}  // namespace manobra::planning::actions
