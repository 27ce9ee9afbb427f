// The progress of a run's active planning action, read from its trace (docs/service.md,
// "Progress"): the leg, the distance flown and left along the plan, the ETA in mission seconds.
//
// Thread-safety: none; one per read of a trace.
#pragma once

#include <map>
#include <nlohmann/json.hpp>
#include <string>

namespace manobra::service::detail {

class Progress {
 public:
  /// Takes the trace's events in order.
  void on_event(const nlohmann::json& e);
  /// The planning action acted on last, if it is still running, at mission time `now` (the last
  /// event's t, or later for a real-time run between events); null when there is none.
  nlohmann::json report(double now) const;

 private:
  struct Leg {
    std::string sequence, maneuver, action;
    int leg = 0, legs = 0;  ///< waypoints: leg N of M; 0 for a one-leg action
    bool planned = false, arrived = false;
    double plan_t = 0, length = 0, duration = 0, speed = 0;
  };
  std::map<std::string, Leg> legs_;  ///< by maneuver:action, while the action runs
  std::string last_;                 ///< the key of the last one an event was about
};

}  // namespace manobra::service::detail
