// Transitions that watch the flight: plan progress, obstacles, distance, battery, light.
#pragma once

#include <memory>
#include <utility>

#include "actions/fly.h"

namespace manobra::planning::transitions {

namespace param = mission::param;
namespace limits = mission::limits;

/// A condition reading the run's Flight (false when no world is bound).
template <class F>
class FlightCondition final : public mission::Condition {
 public:
  explicit FlightCondition(F f) : f_(std::move(f)) {}
  bool test(mission::Context& ctx) override {
    Flight* flight = ctx.service<Flight>();
    if (flight == nullptr) return false;
    flight->sync(ctx);
    return f_(ctx, *flight);
  }

 private:
  F f_;
};

template <class F>
mission::ConditionFactory flight_condition(F f) {
  return [f] { return std::make_unique<FlightCondition<F>>(f); };
}

}  // namespace manobra::planning::transitions
