#include "actions/legs.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace manobra::planning::actions {
namespace {

/// The most points a curve's arc is drawn with: ten turns at one point per 2π/1000 rad.
constexpr std::uint64_t kMaxArcPoints = 10'000;

}  // namespace

Budget budget_for(double time_limit) {
  Budget b;
  b.max_checks = static_cast<std::uint64_t>(std::ceil(time_limit * kChecksPerSecond));
  b.max_iterations = static_cast<std::uint64_t>(std::ceil(time_limit * kIterationsPerSecond));
  return b;
}

double default_time_limit(double base, const PlanRequest& request, double resolution) {
  const double distance = (request.goal.position - request.start.position).norm();
  if (!(resolution > 0.0) || !std::isfinite(distance)) return base;
  const double voxels = distance / resolution;
  // To the hundredth of a second, so that messages and traces read as a mission would write it.
  const double scaled = std::ceil(base * voxels / kVoxelsPerSecond * 100.0 - 1e-9) / 100.0;
  return std::clamp(scaled, base, kMaxDefaultTimeLimit);
}

double attempt_time_limit(double time_limit, int attempt) {
  const int doublings = std::clamp(attempt, 1, kMaxAttempts) - 1;
  return std::min(time_limit * std::ldexp(1.0, doublings), 600.0);
}

PlanRequest request_between(const world::Aabb& bounds, const YawPose& from, const YawPose& goal) {
  PlanRequest r;
  r.bounds = bounds;
  r.start = from;
  r.goal = goal;
  return r;
}

LegSpec straight_leg(const world::Aabb& bounds, const YawPose& from, double length, double climb,
                     double max_deviation) {
  YawPose goal = from;
  goal.position += Eigen::Vector3d(std::cos(from.yaw), std::sin(from.yaw), 0.0) * length;
  goal.position.z() += climb;
  LegSpec leg{request_between(bounds, from, goal), Path{from, goal}};
  leg.request.max_deviation = max_deviation;
  return leg;
}

LegSpec curve_leg(const world::Aabb& bounds, const YawPose& from, double angle_degrees,
                  double radius) {
  const double angle = angle_degrees * std::numbers::pi / 180.0;
  const double side = angle >= 0.0 ? 1.0 : -1.0;
  const Eigen::Vector3d left(-std::sin(from.yaw), std::cos(from.yaw), 0.0);
  const Eigen::Vector3d centre = from.position + side * radius * left;
  const double arc = std::abs(angle) * radius;
  // A point every 0.1 m, at most kMaxArcPoints in all (the schema bounds ANGLE and RADIUS; at
  // the cap a point is every 2π/1000 rad at most, within 5 cm of the arc at 10 km radius).
  const auto n =
      std::clamp<std::uint64_t>(step_count(arc, 0.1).value_or(kMaxArcPoints), 1, kMaxArcPoints);
  Path path;
  path.reserve(n + 1);
  for (std::uint64_t k = 0; k <= n; ++k) {
    const double a = angle * static_cast<double>(k) / static_cast<double>(n);
    const double yaw = from.yaw + a;
    YawPose p;
    p.position = centre - side * radius * Eigen::Vector3d(-std::sin(yaw), std::cos(yaw), 0.0);
    p.position.z() = from.position.z();
    p.yaw = std::remainder(yaw, 2.0 * std::numbers::pi);
    path.push_back(p);
  }
  LegSpec leg{request_between(bounds, from, path.back()), path};
  leg.request.space = SpaceKind::DubinsAltitude;
  leg.request.turn_radius = radius;
  return leg;
}

LegSpec tunnel_leg(const world::Aabb& bounds, const YawPose& from, const Eigen::Vector3d& goal,
                   double clearance_weight) {
  LegSpec leg{request_between(bounds, from, YawPose{goal, from.yaw}), std::nullopt};
  leg.request.objective = Objective::ClearanceAndLength;
  leg.request.clearance_weight = clearance_weight;
  return leg;
}

}  // namespace manobra::planning::actions
