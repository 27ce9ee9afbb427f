// Pausing a real-time run (docs/service.md, "Pause"): which runs can, and the route.
#include <algorithm>

#include "api.h"
#include "manobra/world/vehicle.h"

namespace manobra::service::detail {

std::string pause_refusal(const std::string& clock, const std::vector<std::string>& args) {
  if (clock != "realtime")
    return "a simulated-clock run has no wall time to hold: only real-time runs pause";
  const bool has_map = std::find(args.begin(), args.end(), "--map") != args.end();
  if (!has_map) return {};             // no vehicle: the mission clock alone stops
  std::string vehicle = "multirotor";  // manobra run's default
  for (const auto& a : args)
    if (a.rfind("--vehicle=", 0) == 0) vehicle = a.substr(10);
  const auto v = world::kind_or_file(vehicle);
  // A vehicle that cannot be read fails its run at start; it never reaches a pause.
  if (v && v->kind == world::VehicleKind::FixedWing)
    return "a fixed-wing vehicle cannot hover in place, so its run cannot pause (abort it, or "
           "give the mission a loiter maneuver)";
  return {};
}

Reply pause_reply(ApiContext& api, std::int64_t id, bool pause) {
  if (const auto refused = api.runs->pause(id, pause)) return error_reply(*refused);
  return json_reply(200, {{"id", id}, {"state", pause ? "paused" : "running"}});
}

}  // namespace manobra::service::detail
