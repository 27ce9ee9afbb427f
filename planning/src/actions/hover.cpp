// hover: hold the current pose for DURATION seconds.
//   <MAC="hover" DURATION="5">
#include <cmath>

#include "actions/fly.h"

namespace manobra::planning::actions {
namespace {

class HoverAction final : public mission::Action {
 public:
  void start(mission::Context& ctx) override {
    started_ = ctx.now();
    duration_ = limits::to_micros(ctx.param_number("DURATION").value_or(0.0));
    if (ctx.service<Flight>() == nullptr) {
      ctx.note("error", "no world is bound to this run (run it with --map)");
    }
  }
  mission::ActionStatus step(mission::Context& ctx) override {
    Flight* flight = ctx.service<Flight>();
    if (flight == nullptr) return mission::ActionStatus::Failed;
    flight->sync(ctx);
    flight->move_to(flight->pose(), ctx.now(), ctx.maneuver_path());
    return ctx.now() - started_ >= duration_ ? mission::ActionStatus::Succeeded
                                             : mission::ActionStatus::Running;
  }
  void halt(mission::Context&) override {}

 private:
  mission::Micros started_ = 0;
  mission::Micros duration_ = 0;
};

}  // namespace

MANOBRA_PLANNING_ACTION(hover) {
  mission::ActionEntry e;
  e.name = "hover";
  e.description = "hold the current pose for DURATION seconds";
  e.params = {param::number("DURATION", "s", std::nullopt, "how long", 0.0, limits::kMaxSeconds)
                  .required()};
  e.factory = [] { return std::make_unique<HoverAction>(); };
  return e;
}

}  // namespace manobra::planning::actions
