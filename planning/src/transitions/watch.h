// Transitions that watch the flight: plan progress, obstacles, distance, battery, light.
#pragma once

#include <memory>
#include <utility>

#include "actions/fly.h"

namespace manobra::planning::transitions {

/// A condition reading the run's Flight (false when no world is bound).
template <class F>
class FlightCondition final : public mission::Condition {
 public:
  explicit FlightCondition(F f) : f_(std::move(f)) {}
  bool test(mission::Context& ctx) override {
    Flight* flight = ctx.service<Flight>();
    if (flight == nullptr) return false;
    flight->sync(ctx.now());
    return f_(ctx, *flight);
  }

 private:
  F f_;
};

template <class F>
mission::ConditionFactory flight_condition(F f) {
  return [f] { return std::make_unique<FlightCondition<F>>(f); };
}

mission::TransitionEntry progress_entry();
mission::TransitionEntry obstacle_ahead_entry();
mission::TransitionEntry path_blocked_entry();
mission::TransitionEntry plan_failed_entry();
mission::TransitionEntry near_entry();
mission::TransitionEntry clearance_below_entry();
mission::TransitionEntry battery_below_entry();
mission::TransitionEntry low_light_entry();
mission::TransitionEntry light_ok_entry();

}  // namespace manobra::planning::transitions
