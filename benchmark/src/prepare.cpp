// Preparing a bench problem: world, start, the action's goal and request; planners and their
// settings checked on a real instance before any run starts.
#include <dlfcn.h>
#include <fmt/format.h>

#include <cmath>
#include <map>
#include <numbers>

#include "internal.h"
#include "manobra/planning/binding.h"
#include "manobra/planning/ompl/ompl_space.h"
#include "manobra/planning/ompl/planner_factory.h"
#include "manobra/planning/planners.h"
#include "manobra/world/map.h"
#include "manobra/world/query.h"
#include "manobra/world/vehicle.h"

namespace manobra::benchmark::detail {

using planning::parse_pose;
using planning::planner_names;

namespace fs = std::filesystem;
namespace ob = ompl::base;

namespace {

/// Budget units per second of time limit, as the planning actions count their TIME_LIMIT.
constexpr double kChecksPerSecond = 100'000;
constexpr double kIterationsPerSecond = 5'000;

support::LocatedError at(const Spec& spec, support::Mark where, std::string message) {
  return support::LocatedError{spec.file, where.line, where.column, std::move(message)};
}

std::optional<double> number(const Problem& p, std::string_view key) {
  for (const auto& a : p.params)
    if (a.key == key) return std::stod(a.value);
  return std::nullopt;
}

const ActionParam* param(const Problem& p, std::string_view key) {
  for (const auto& a : p.params)
    if (a.key == key) return &a;
  return nullptr;
}

using Points = std::map<std::string, Eigen::Vector3d>;

std::string known_points(const Points& points) {
  std::string out;
  for (const auto& [name, _] : points) out += (out.empty() ? "" : ", ") + name;
  return out.empty() ? "the map has no sidecar .points.json" : "known: " + out;
}

/// X, Y, Z (the others from `from`) or TARGET; nullopt with an error when neither is given.
std::optional<Eigen::Vector3d> goal_point(const Spec& spec, const Problem& p, const Points& points,
                                          const Eigen::Vector3d& from,
                                          support::LocatedErrors& errors) {
  if (const ActionParam* t = param(p, "TARGET")) {
    const auto it = points.find(t->value);
    if (it == points.end()) {
      errors.push_back(at(spec, t->where,
                          fmt::format("TARGET \"{}\" is not a named point of {} ({})", t->value,
                                      p.map, known_points(points))));
      return std::nullopt;
    }
    return it->second;
  }
  Eigen::Vector3d g = from;
  bool any = false;
  const char* names[3] = {"X", "Y", "Z"};
  for (int i = 0; i < 3; ++i)
    if (auto v = number(p, names[i])) {
      g[i] = *v;
      any = true;
    }
  if (!any) {
    errors.push_back(at(spec, p.where, fmt::format("{} needs X, Y, Z or TARGET", p.action)));
    return std::nullopt;
  }
  return g;
}

Eigen::Vector3d ahead(const YawPose& from, double length) {
  return from.position + Eigen::Vector3d(std::cos(from.yaw), std::sin(from.yaw), 0.0) * length;
}

}  // namespace

tl::expected<PlannerSource, std::string> PlannerSource::open(
    const std::vector<std::string>& plugins) {
  PlannerSource s;
  for (const auto& file : plugins) {
    void* h = ::dlopen(file.c_str(), RTLD_NOW | RTLD_LOCAL);
    if (h == nullptr) return tl::unexpected(fmt::format("plugin {}: {}", file, ::dlerror()));
    void* sym = ::dlsym(h, kPluginSymbol);
    if (sym == nullptr)
      return tl::unexpected(fmt::format("plugin {}: no {} function", file, kPluginSymbol));
    s.factories_.push_back(reinterpret_cast<PluginFactory>(sym));
  }
  return s;
}

ob::PlannerPtr PlannerSource::make(const std::string& name,
                                   const ob::SpaceInformationPtr& si) const {
  if (auto p = planning::detail::make_planner(name, si)) return p;
  for (const PluginFactory f : factories_) {
    ob::PlannerPtr out;
    f(name.c_str(), si, out);
    if (out) return out;
  }
  return nullptr;
}

tl::expected<Prepared, support::LocatedErrors> prepare(const Spec& spec, const Problem& problem,
                                                       const world::CacheOptions& cache,
                                                       std::vector<std::string>& warnings) {
  support::LocatedErrors errors;
  const auto fail = [&](support::Mark where, std::string message) {
    errors.push_back(at(spec, where, std::move(message)));
    return tl::unexpected(errors);
  };
  world::Vehicle vehicle;
  if (auto kind = world::parse_vehicle_kind(problem.vehicle)) {
    vehicle = world::Vehicle::defaults(*kind);
  } else {
    auto loaded = world::load_vehicle(problem.vehicle);
    if (!loaded)
      return fail(problem.where, "vehicle: " + support::format_error(loaded.error().front()));
    vehicle = *loaded;
  }
  auto points = planning::read_points(problem.map);
  if (!points) return fail(problem.map_where, points.error());
  auto w = world::open_world(problem.map, vehicle, cache);
  if (!w) return fail(problem.map_where, w.error());
  for (const auto& warning : w->report.warnings) warnings.push_back(problem.map + ": " + warning);
  const std::shared_ptr<const world::Map> shared_map = w->map;

  Prepared out;
  out.problem = &problem;
  out.world = std::make_unique<world::World>(std::move(w->world));
  out.space = std::make_unique<WorldSpace>(
      out.world->checker(), 0.0,
      problem.checker == Checker::Field ? Checking::Field : Checking::FclOnly);

  YawPose start;
  if (const auto it = points->find(problem.start); it != points->end()) {
    start.position = it->second;
  } else if (auto pose = parse_pose(problem.start)) {
    start = *pose;
  } else if (problem.start.find(',') == std::string::npos) {
    return fail(problem.start_where,
                fmt::format("start \"{}\" is not a named point of {} ({})", problem.start,
                            problem.map, known_points(*points)));
  } else {
    return fail(problem.start_where, "start: " + pose.error());
  }

  PlanRequest& r = out.request;
  r.bounds = out.space->bounds();
  r.start = start;
  r.goal = start;
  const std::string& a = problem.action;
  if (a == "goto") {
    auto g = goal_point(spec, problem, *points, start.position, errors);
    if (!g) return tl::unexpected(errors);
    r.goal.position = *g;
    if (auto yaw = number(problem, "YAW")) r.goal.yaw = *yaw * std::numbers::pi / 180.0;
  } else if (a == "straight") {
    r.goal.position = ahead(start, number(problem, "LENGTH").value_or(0.0));
    r.goal.position.z() += number(problem, "CLIMB").value_or(0.0);
    r.max_deviation = number(problem, "MAX_DEVIATION").value_or(2.0);
    if (!(*r.max_deviation > 0))
      return fail(param(problem, "MAX_DEVIATION")->where, "MAX_DEVIATION must be greater than 0");
  } else if (a == "curve") {
    const double angle = number(problem, "ANGLE").value_or(0.0) * std::numbers::pi / 180.0;
    const double radius =
        std::max(number(problem, "RADIUS").value_or(1.0), vehicle.min_turn_radius);
    if (!(radius > 0)) return fail(problem.where, "curve needs a RADIUS greater than 0");
    const double side = angle >= 0.0 ? 1.0 : -1.0;
    const Eigen::Vector3d left(-std::sin(start.yaw), std::cos(start.yaw), 0.0);
    const Eigen::Vector3d centre = start.position + side * radius * left;
    const double yaw = start.yaw + angle;
    r.goal.position = centre - side * radius * Eigen::Vector3d(-std::sin(yaw), std::cos(yaw), 0.0);
    r.goal.position.z() = start.position.z();
    r.goal.yaw = std::remainder(yaw, 2.0 * std::numbers::pi);
    r.space = SpaceKind::DubinsAltitude;
    r.turn_radius = radius;
  } else if (a == "tunnel") {
    if (auto length = number(problem, "LENGTH")) {
      r.goal.position = ahead(start, *length);
    } else {
      auto g = goal_point(spec, problem, *points, start.position, errors);
      if (!g) return tl::unexpected(errors);
      r.goal.position = *g;
    }
    r.objective = Objective::ClearanceAndLength;
    r.clearance_weight = number(problem, "CLEARANCE_WEIGHT").value_or(1.0);
  }
  r.budget.max_checks =
      spec.max_checks != 0
          ? spec.max_checks
          : static_cast<std::uint64_t>(std::ceil(spec.time_limit * kChecksPerSecond));
  r.budget.max_iterations =
      spec.max_iterations != 0
          ? spec.max_iterations
          : static_cast<std::uint64_t>(std::ceil(spec.time_limit * kIterationsPerSecond));
  r.budget.wall_seconds = spec.time_limit;

  const auto pos = [](const YawPose& p) {
    return fmt::format("({:g}, {:g}, {:g})", p.position.x(), p.position.y(), p.position.z());
  };
  // What is wrong at a refused place, and the fix, as `run` and `check` say it (world/query.h).
  const auto why = [&](const YawPose& p) {
    world::ProbeOptions o;
    o.yaw = p.yaw;
    const world::Probe probe = world::probe(*shared_map, out.world->checker(), p.position, o);
    if (probe.state == world::PlaceState::Fits) return std::string("in collision for this vehicle");
    return world::describe_state(probe) + "; " + world::describe_fix(probe);
  };
  if (!r.bounds.contains(r.start.position) || !out.space->pose_free(r.start))
    return fail(problem.start_where, fmt::format("the start {} is {}", pos(r.start), why(r.start)));
  if (!r.bounds.contains(r.goal.position) || !out.space->pose_free(r.goal))
    return fail(problem.where, fmt::format("the {} goal {} is {}", a, pos(r.goal), why(r.goal)));
  return out;
}

support::LocatedErrors check_planner(const Spec& spec, const Prepared& p, const PlannerSource& src,
                                     const PlannerConfig& c, Properties& common) {
  support::LocatedErrors errors;
  auto si = std::make_shared<ob::SpaceInformation>(planning::detail::make_space(p.request));
  auto planner = src.make(c.planner, si);
  if (!planner) {
    std::string known;
    for (const auto& n : planner_names()) known += (known.empty() ? "" : ", ") + n;
    errors.push_back(at(spec, c.where,
                        fmt::format("unknown planner \"{}\" (known: {}, or one of the spec's "
                                    "plugins)",
                                    c.planner, known)));
    return errors;
  }
  for (const Setting& s : c.settings) {
    if (!planner->params().hasParam(s.key)) {
      std::vector<std::string> names;
      planner->params().getParamNames(names);
      std::string known;
      for (const auto& n : names) known += (known.empty() ? "" : ", ") + n;
      errors.push_back(at(spec, s.where,
                          fmt::format("{} has no setting \"{}\" (known: {})", c.planner, s.key,
                                      known.empty() ? "none" : known)));
    } else {
      std::string why;
      try {
        if (!planner->params().setParam(s.key, s.value)) why = "refused";
      } catch (const std::exception& e) {
        why = e.what();
      }
      if (!why.empty())
        errors.push_back(
            at(spec, s.where,
               fmt::format("{} refused {} = \"{}\" ({})", c.planner, s.key, s.value, why)));
    }
  }
  planner->params().getParams(common);
  si->params().getParams(common);
  return errors;
}

Properties experiment_parameters(const Spec& spec, const Prepared& p) {
  Properties out;
  out["problem STRING"] = p.problem->name;
  out["map STRING"] = fs::path(p.problem->map).filename().string();
  out["vehicle STRING"] = p.problem->vehicle;
  out["action STRING"] = p.problem->action;
  out["budget_checks INTEGER"] = std::to_string(p.request.budget.max_checks);
  out["budget_iterations INTEGER"] = std::to_string(p.request.budget.max_iterations);
  out["spec_seed INTEGER"] = std::to_string(spec.seed);
  return out;
}

}  // namespace manobra::benchmark::detail
