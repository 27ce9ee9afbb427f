// curve / curva: turn by ANGLE degrees (positive left) on RADIUS, never tighter than the
// vehicle's minimum turn radius. The arc when free; otherwise a curvature-feasible (Dubins +
// altitude) path to the arc's end pose.
//   <MAC="curve" ANGLE="90" RADIUS="3" SPEED="1">
#include <algorithm>
#include <cmath>
#include <numbers>

#include "actions/fly.h"

namespace manobra::planning::actions {
namespace {

/// The most points a curve's arc is drawn with: ten turns at one point per 2π/1000 rad.
constexpr std::uint64_t kMaxArcPoints = 10'000;

class CurveAction final : public FlyAction {
  tl::expected<LegSpec, std::string> make_leg(mission::Context& ctx, Flight& flight) override {
    const YawPose& from = flight.pose();
    const double angle = ctx.param_number("ANGLE").value_or(0.0) * std::numbers::pi / 180.0;
    const double radius =
        std::max(ctx.param_number("RADIUS").value_or(1.0), flight.vehicle().min_turn_radius);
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
    LegSpec leg{request_to(flight, path.back()), path};
    leg.request.space = SpaceKind::DubinsAltitude;
    leg.request.turn_radius = radius;
    return leg;
  }
};

}  // namespace

MANOBRA_PLANNING_ACTION(curve) {
  mission::ActionEntry e;
  e.name = "curve";
  e.aliases = {"curva"};
  e.description = "turn by ANGLE degrees (positive left) on RADIUS";
  e.params = fly_params();
  e.params.push_back(param::number("ANGLE", "deg", std::nullopt, "turn, positive left",
                                   -limits::kMaxAngle, limits::kMaxAngle)
                         .required());
  e.params.push_back(param::number("RADIUS", "m", 2, "turn radius (at least the vehicle's)", 0.01,
                                   limits::kMaxDistance));
  e.factory = [] { return std::make_unique<CurveAction>(); };
  return e;
}

}  // namespace manobra::planning::actions
