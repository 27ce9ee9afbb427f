// What the feasibility check asks of each action wherever it is in the mission, and of the start.
#include <fmt/format.h>

#include <cmath>
#include <numbers>

#include "feasibility/pass.h"
#include "manobra/world/query.h"

namespace manobra::planning {

bool needs_map(std::string_view action) {
  return feasibility::kind_of(action).has_value();
}

Feasibility check_feasibility(const mission::MissionModel& model, const Binding* binding,
                              const FeasibilityOptions& options) {
  feasibility::Pass pass(model, binding, options);
  for (mission::Index i = 0; i < model.actions.size(); ++i) pass.check_action(i);
  if (binding != nullptr) {
    pass.check_start();
    pass.walk();
  }
  return pass.take();
}

}  // namespace manobra::planning

namespace manobra::planning::feasibility {

using mission::Code;

std::optional<Kind> kind_of(std::string_view action) {
  static const std::map<std::string_view, Kind> kinds = {
      {"goto", Kind::Goto},   {"tunnel", Kind::Tunnel}, {"straight", Kind::Straight},
      {"curve", Kind::Curve}, {"home", Kind::Home},     {"waypoints", Kind::Waypoints},
      {"hover", Kind::Hover}};
  const auto it = kinds.find(action);
  if (it == kinds.end()) return std::nullopt;
  return it->second;
}

void Pass::error(Code code, const mission::ActionNode& a, std::string message) {
  out_.errors.push_back({code, model_.location(a.where), std::move(message), {}});
}

void Pass::warn(const mission::ActionNode& a, std::string message) {
  out_.warnings.push_back(
      {mission::WarningKind::VehicleLimit, model_.location(a.where), std::move(message)});
}

/// The heading at a goal known before the run: YAW when given, else the start's (the vehicle
/// keeps its heading; a collision shape that is not round may fit otherwise where it arrives).
double Pass::goal_yaw(const Params& p) const {
  return p.number("YAW").value_or(binding_->flight().start().yaw * 180.0 / std::numbers::pi) *
         std::numbers::pi / 180.0;
}

bool Pass::place(mission::Index action, int leg, const std::string& what, const Eigen::Vector3d& p,
                 double yaw) {
  const auto key = std::make_pair(action, leg);
  if (const auto it = placed_.find(key); it != placed_.end()) return it->second;
  world::ProbeOptions o;
  o.yaw = yaw;
  o.max_radius = options_.probe_radius;
  const world::Probe at = world::probe(binding_->map(), binding_->world().checker(), p, o);
  const bool fits = at.state == world::PlaceState::Fits;
  placed_[key] = fits;
  if (!fits) {
    const auto& a = model_.actions[action];
    error(Code::MAP, a,
          fmt::format("{}: {} {} is {}; {}", a.name, what, world::format_point(p),
                      world::describe_state(at), world::describe_fix(at)));
  }
  return fits;
}

void Pass::check_action(mission::Index action) {
  const mission::ActionNode& a = model_.actions[action];
  const auto kind = kind_of(a.name);
  if (!kind) return;
  const Params p(model_, a);
  if (binding_ == nullptr)
    error(Code::MAP, a, fmt::format("{} needs a map: give --map FILE", a.name));
  check_goal(action, p, *kind);
  if (binding_ != nullptr) check_limits(a, p, *kind);
}

void Pass::check_goal(mission::Index action, const Params& p, Kind kind) {
  const mission::ActionNode& a = model_.actions[action];
  if (kind != Kind::Goto && kind != Kind::Tunnel && kind != Kind::Waypoints) return;
  if (kind == Kind::Waypoints) {
    const auto text = p.text("POINTS");
    if (!text || binding_ == nullptr) return;
    const auto points = actions::parse_waypoints(*text, binding_->flight().points());
    if (!points) {
      error(Code::AV, a, fmt::format("{}: {}", a.name, points.error()));
      return;
    }
    for (std::size_t i = 0; i < points->size(); ++i)
      place(action, static_cast<int>(i), fmt::format("POINTS item {}", i + 1), (*points)[i],
            binding_->flight().start().yaw);
    return;
  }
  const bool has_target =
      p.written("TARGET") && (p.dynamic("TARGET") || !p.text("TARGET")->empty());
  bool any_xyz = false;
  for (const char* axis : {"X", "Y", "Z"}) any_xyz |= p.written(axis);
  if (kind == Kind::Tunnel && p.written("LENGTH")) return;  // ahead of wherever it is
  if (!has_target && !any_xyz) {
    error(Code::R, a,
          fmt::format("{} needs a goal: give {}X, Y, Z or TARGET", a.name,
                      kind == Kind::Tunnel ? "LENGTH, " : ""));
    return;
  }
  if (binding_ == nullptr) return;
  const auto& points = binding_->flight().points();
  if (has_target) {
    const auto target = p.text("TARGET");
    if (!target) return;  // a $var
    const auto it = points.find(std::string(*target));
    if (it == points.end()) {
      std::vector<std::string_view> names;
      for (const auto& [name, xyz] : points) names.push_back(name);
      error(Code::AV, a,
            fmt::format("{}: TARGET \"{}\" names no point of the map{}", a.name, *target,
                        mission::did_you_mean(*target, names)));
      return;
    }
    place(action, 0, fmt::format("the point \"{}\"", *target), it->second, goal_yaw(p));
    return;
  }
  Eigen::Vector3d goal;
  const char* axes[3] = {"X", "Y", "Z"};
  for (int i = 0; i < 3; ++i) {
    const auto v = p.number(axes[i]);
    if (!v) return;  // taken from where the vehicle is, or a $var: the walk checks it
    goal[i] = *v;
  }
  place(action, 0, "the goal", goal, goal_yaw(p));
}

void Pass::check_limits(const mission::ActionNode& a, const Params& p, Kind kind) {
  const world::Vehicle& v = binding_->flight().vehicle();
  const auto speed = p.number("SPEED");
  if (speed && *speed > v.max_speed) {
    warn(a, fmt::format("{}: SPEED {} m/s is above the vehicle's maximum {} m/s (it flies at {} "
                        "m/s)",
                        a.name, *speed, v.max_speed, v.max_speed));
  }
  if (kind == Kind::Curve) {
    const auto radius = p.number("RADIUS");
    if (radius && *radius < v.min_turn_radius) {
      warn(a, fmt::format("{}: RADIUS {} m is below the vehicle's minimum turn radius {} m (it "
                          "turns on {} m)",
                          a.name, *radius, v.min_turn_radius, v.min_turn_radius));
    }
  }
  if (kind == Kind::Straight) {
    const auto climb = p.number("CLIMB").value_or(0.0);
    const auto length = p.number("LENGTH").value_or(0.0);
    const double flown = std::min(speed.value_or(1.0), v.max_speed);
    const double rise = std::hypot(length, climb) > 0 ? climb / std::hypot(length, climb) : 0.0;
    if (climb > 0 && v.kind != world::VehicleKind::Ground && flown * rise > v.climb_rate) {
      warn(a, fmt::format("{}: CLIMB {} m over LENGTH {} m at {} m/s climbs at {:.2f} m/s, above "
                          "the vehicle's climb rate {} m/s (it slows to keep it)",
                          a.name, climb, length, flown, flown * rise, v.climb_rate));
    }
  }
}

void Pass::check_start() {
  const YawPose& start = binding_->flight().start();
  for (const auto& a : model_.actions) {
    if (!kind_of(a.name)) continue;
    world::ProbeOptions o;
    o.yaw = start.yaw;
    o.max_radius = options_.probe_radius;
    const world::Probe at =
        world::probe(binding_->map(), binding_->world().checker(), start.position, o);
    if (at.state != world::PlaceState::Fits) {
      error(Code::MAP, a,
            fmt::format("the start pose {} (where {} leaves from) is {}; {}",
                        world::format_point(start.position), a.name, world::describe_state(at),
                        world::describe_fix(at)));
    }
    return;  // checked once, at the first action that needs it
  }
}

}  // namespace manobra::planning::feasibility
