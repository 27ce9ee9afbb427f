#include "progress.h"

#include <algorithm>
#include <cstdio>

namespace manobra::service::detail {

using nlohmann::json;

namespace {

double number(const json& e, const char* key) {
  const auto it = e.find(key);
  return it != e.end() && it->is_number() ? it->get<double>() : 0.0;
}

}  // namespace

void Progress::on_event(const json& e) {
  const std::string name = e.value("event", "");
  const std::string key = e.value("maneuver", "") + ":" + e.value("action", "");
  if (name == "action_end" || name == "action_halt") {
    legs_.erase(key);
    return;
  }
  const bool planning = name == "waypoint" || name == "plan" || name == "replan" ||
                        name == "arrived" || name == "plan_failed";
  if (!planning || e.value("action", "").empty()) return;
  Leg& leg = legs_[key];
  leg.sequence = e.value("sequence", "");
  leg.maneuver = e.value("maneuver", "");
  leg.action = e.value("action", "");
  last_ = key;
  if (name == "waypoint") {  // "leg N of M": a new leg, not planned yet
    int n = 0, m = 0;
    if (std::sscanf(e.value("message", "").c_str(), "leg %d of %d", &n, &m) == 2) {
      leg.leg = n;
      leg.legs = m;
    }
    leg.planned = leg.arrived = false;
  } else if (name == "plan") {
    // Only a path that is then flown carries its duration; a failed attempt leaves none.
    leg.planned = e.contains("duration");
    leg.arrived = false;
    if (leg.planned) {
      leg.plan_t = number(e, "t");
      leg.length = number(e, "length");
      leg.duration = number(e, "duration");
      leg.speed = number(e, "speed");
    }
  } else if (name == "replan" || name == "plan_failed") {
    leg.planned = false;
  } else if (name == "arrived") {
    leg.arrived = true;
  }
}

json Progress::report(double now) const {
  const auto it = legs_.find(last_);
  if (it == legs_.end()) return nullptr;
  const Leg& l = it->second;
  json j = {{"sequence", l.sequence}, {"maneuver", l.maneuver}, {"action", l.action}};
  if (l.legs > 0) {
    j["leg"] = l.leg;
    j["legs"] = l.legs;
  }
  if (!l.planned) {
    j["phase"] = "planning";
    return j;
  }
  // Along the plan at its own pace: the fraction of its duration gone by (an estimate where
  // the climb or yaw rate slows a part of it).
  const double gone = l.arrived ? l.duration : std::clamp(now - l.plan_t, 0.0, l.duration);
  const double fraction = l.arrived || l.duration <= 0 ? 1.0 : gone / l.duration;
  j["phase"] = l.arrived ? "arrived" : "flying";
  j["length"] = l.length;
  j["flown"] = l.length * fraction;
  j["remaining"] = l.length * (1.0 - fraction);
  j["speed"] = l.speed;
  j["eta"] = l.duration - gone;
  return j;
}

}  // namespace manobra::service::detail
