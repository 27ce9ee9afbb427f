// The feasibility check along the mission's first path: each leg from where the mission would be
// (the start, then the previous leg's goal), planned with the action's own request and budget.
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <numbers>

#include "feasibility/pass.h"
#include "manobra/planning/planners.h"
#include "manobra/planning/world_space.h"
#include "manobra/world/query.h"

namespace manobra::planning::feasibility {

using mission::Code;
using mission::Index;

namespace {

std::string budget_text(double first, double last, int attempts, const actions::LegSpec& leg) {
  return fmt::format(
      "TIME_LIMIT {:g} s: {} checks, {} iterations{}", last, leg.request.budget.max_checks,
      leg.request.budget.max_iterations,
      attempts > 1 ? fmt::format(", after {} attempts from {:g} s", attempts, first) : "");
}

}  // namespace

mission::Index Pass::next(const mission::Maneuver& m) const {
  Index fallback = mission::kNone;
  for (const Index ti : model_.transitions_of(m)) {
    const mission::TransitionNode& t = model_.transitions[ti];
    if (t.jump.kind == mission::Jump::Kind::None) continue;
    const Index to =
        t.jump.kind == mission::Jump::Kind::Maneuver ? t.jump.maneuver : mission::kNone;
    if (t.name == "done") return to;
    if (fallback == mission::kNone) fallback = to;
  }
  return fallback;
}

void Pass::walk() {
  for (const mission::Sequence& s : model_.sequences) {
    YawPose pose = binding_->flight().start();
    std::vector<bool> seen(model_.maneuvers.size(), false);
    bool going = true;
    for (Index mi = s.init; going && mi < seen.size() && !seen[mi];
         mi = next(model_.maneuvers[mi])) {
      seen[mi] = true;
      for (const Index ai : model_.actions_of(model_.maneuvers[mi])) {
        if (!fly(ai, pose)) {
          going = false;
          break;
        }
      }
    }
  }
}

std::optional<std::vector<actions::LegSpec>> Pass::legs_of(const mission::ActionNode& a, Kind kind,
                                                           const YawPose& from) const {
  const Params p(model_, a);
  const world::Aabb bounds = WorldSpace(binding_->world().checker()).bounds();
  const auto& points = binding_->flight().points();
  // X, Y, Z (the others from `from`) or TARGET, as the actions' goal_point.
  const auto goal_point = [&]() -> std::optional<Eigen::Vector3d> {
    if (p.written("TARGET")) {
      const auto target = p.text("TARGET");
      if (!target) return std::nullopt;
      if (!target->empty()) {
        const auto it = points.find(std::string(*target));
        if (it == points.end()) return std::nullopt;
        return it->second;
      }
    }
    Eigen::Vector3d g = from.position;
    bool any = false;
    const char* axes[3] = {"X", "Y", "Z"};
    for (int i = 0; i < 3; ++i) {
      if (p.dynamic(axes[i])) return std::nullopt;
      if (const auto v = p.number(axes[i])) g[i] = *v, any = true;
    }
    if (!any) return std::nullopt;
    return g;
  };
  for (const char* name : {"LENGTH", "CLIMB", "ANGLE", "RADIUS", "MAX_DEVIATION", "YAW", "POINTS",
                           "CLEARANCE_WEIGHT"}) {
    if (p.dynamic(name)) return std::nullopt;
  }
  std::vector<actions::LegSpec> legs;
  switch (kind) {
    case Kind::Goto: {
      const auto g = goal_point();
      if (!g) return std::nullopt;
      YawPose goal{*g, from.yaw};
      if (const auto yaw = p.number("YAW")) goal.yaw = *yaw * std::numbers::pi / 180.0;
      legs.push_back({actions::request_between(bounds, from, goal), std::nullopt});
      break;
    }
    case Kind::Tunnel: {
      std::optional<Eigen::Vector3d> g;
      if (const auto length = p.number("LENGTH"))
        g = from.position + Eigen::Vector3d(std::cos(from.yaw), std::sin(from.yaw), 0.0) * *length;
      else
        g = goal_point();
      if (!g) return std::nullopt;
      legs.push_back(
          actions::tunnel_leg(bounds, from, *g, p.number("CLEARANCE_WEIGHT").value_or(1.0)));
      break;
    }
    case Kind::Straight:
      legs.push_back(actions::straight_leg(bounds, from, p.number("LENGTH").value_or(0.0),
                                           p.number("CLIMB").value_or(0.0),
                                           p.number("MAX_DEVIATION").value_or(2.0)));
      break;
    case Kind::Curve: {
      const double radius =
          std::max(p.number("RADIUS").value_or(1.0), binding_->flight().vehicle().min_turn_radius);
      legs.push_back(actions::curve_leg(bounds, from, p.number("ANGLE").value_or(0.0), radius));
      break;
    }
    case Kind::Home:
      legs.push_back(
          {actions::request_between(bounds, from, binding_->flight().start()), std::nullopt});
      break;
    case Kind::Waypoints: {
      const auto text = p.text("POINTS");
      if (!text) return std::nullopt;
      const auto items = actions::parse_waypoints(*text, points);
      if (!items) return std::nullopt;
      YawPose at = from;
      for (const auto& item : *items) {
        const YawPose goal{item, from.yaw};
        legs.push_back({actions::request_between(bounds, at, goal), std::nullopt});
        at = goal;
      }
      break;
    }
    case Kind::Hover:
      break;
  }
  return legs;
}

bool Pass::fly(Index action, YawPose& pose) {
  const mission::ActionNode& a = model_.actions[action];
  const auto kind = kind_of(a.name);
  if (!kind || *kind == Kind::Hover) return true;
  auto legs = legs_of(a, *kind, pose);
  if (!legs) return false;  // its goal is not known before the run
  const Params p(model_, a);
  const bool ground = binding_->flight().vehicle().kind == world::VehicleKind::Ground;
  for (std::size_t i = 0; i < legs->size(); ++i) {
    actions::LegSpec& leg = (*legs)[i];
    const YawPose goal = leg.request.goal;
    LegCheck check;
    check.action = std::string(a.name);
    check.where = model_.location(a.where);
    check.from = leg.request.start;
    check.goal = goal;
    const std::string what = legs->size() > 1 ? fmt::format("leg {}'s goal", i + 1) : "the goal";
    if (!place(action, static_cast<int>(i), what, goal.position, goal.yaw)) return false;
    const double rise = goal.position.z() - leg.request.start.position.z();
    if (ground && std::abs(rise) > 1e-6) {
      error(Code::MAP, a,
            fmt::format("{}: a ground vehicle cannot climb: {} {} is {:.2f} m {} where it leaves "
                        "from",
                        a.name, what, world::format_point(goal.position), std::abs(rise),
                        rise > 0 ? "above" : "below"));
    }
    if (options_.plan && !options_.stop.stop_requested()) plan_leg(a, *kind, p, leg, check);
    out_.legs.push_back(std::move(check));
    pose = goal;
  }
  return true;
}

void Pass::plan_leg(const mission::ActionNode& a, Kind kind, const Params& p, actions::LegSpec& leg,
                    LegCheck& check) {
  const WorldSpace space(binding_->world().checker());
  check.planned = true;
  if (leg.direct && path_free(space, *leg.direct)) {
    check.direct = true;
    check.length = path_length(*leg.direct);
    return;
  }
  PlanRequest& r = leg.request;
  const std::string fallback(kind == Kind::Tunnel ? kDefaultOptimizingPlanner : kDefaultPlanner);
  r.planner = std::string(p.text("PLANNER").value_or(fallback));
  // The run's own budget: TIME_LIMIT (or its default for this leg), doubled per attempt while
  // the plans spend it.
  const double limit =
      p.number("TIME_LIMIT")
          .value_or(actions::default_time_limit(
              kind == Kind::Tunnel ? actions::kBaseTunnelTimeLimit : actions::kBaseTimeLimit, r,
              space.checker().resolution()));
  const int attempts = static_cast<int>(
      std::clamp(p.number("ATTEMPTS").value_or(2.0), 1.0, double{actions::kMaxAttempts}));
  PlanResult result;
  int attempt = 0;
  double spent = limit;
  while (attempt < attempts) {
    spent = actions::attempt_time_limit(limit, ++attempt);
    r.budget = actions::budget_for(spent);
    r.seed = plan_seed(options_.seed, ++plans_);
    result = plan(r, space, options_.stop);
    if (result.status != PlanStatus::NoSolution) break;
  }
  check.status = result.status;
  check.length = result.length;
  check.checks = result.checks;
  check.message = result.message;
  if (result.status == PlanStatus::Solved || result.status == PlanStatus::Stopped) return;
  const auto probe_text = [&](const YawPose& at) {
    world::ProbeOptions o;
    o.yaw = at.yaw;
    o.max_radius = options_.probe_radius;
    const world::Probe pr =
        world::probe(binding_->map(), binding_->world().checker(), at.position, o);
    return fmt::format("{} is {}; {}", world::format_point(at.position), world::describe_state(pr),
                       world::describe_fix(pr));
  };
  std::string why;
  switch (result.status) {
    case PlanStatus::NoSolution:
      why = fmt::format(
          "budget exhausted ({}) without reaching the goal; it may be unreachable "
          "within the map's free space (`manobra map info --vehicle V` counts its connected "
          "parts), or give a larger TIME_LIMIT or ATTEMPTS",
          budget_text(limit, spent, attempt, leg));
      break;
    case PlanStatus::InvalidStart:
      why = "start invalid: " + probe_text(r.start);
      break;
    case PlanStatus::InvalidGoal:
      why = "goal unreachable: " + probe_text(r.goal);
      break;
    default:
      why = result.message;
      break;
  }
  error(Code::MAP, a,
        fmt::format("{}: the leg from {} to {} cannot be planned: {}", a.name,
                    world::format_point(r.start.position), world::format_point(r.goal.position),
                    why));
}

}  // namespace manobra::planning::feasibility
