#include "manobra/planning/geometry.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include "detail/cover.h"
#include "manobra/planning/space_query.h"
#include "manobra/world/collision.h"

namespace manobra::planning {

bool plannable(const world::Aabb& box) {
  return (box.min.array() < box.max.array()).all() && box.min.allFinite() && box.max.allFinite();
}

double path_length(const Path& path) {
  double total = 0.0;
  for (std::size_t i = 1; i < path.size(); ++i) {
    total += (path[i].position - path[i - 1].position).norm();
  }
  return total;
}

double angle_diff(double from, double to) {
  double d = std::remainder(to - from, 2.0 * std::numbers::pi);
  if (d <= -std::numbers::pi) d += 2.0 * std::numbers::pi;
  return d;
}

std::optional<std::uint64_t> step_count(double length, double step) {
  if (!(length >= 0.0) || !(step > 0.0)) return std::nullopt;
  const double n = std::ceil(length / step);
  if (!(n <= static_cast<double>(world::kMaxSegmentSteps))) return std::nullopt;
  return static_cast<std::uint64_t>(n);
}

YawPose interpolate(const YawPose& a, const YawPose& b, double t) {
  YawPose p;
  p.position = a.position + t * (b.position - a.position);
  p.yaw = std::remainder(a.yaw + t * angle_diff(a.yaw, b.yaw), 2.0 * std::numbers::pi);
  return p;
}

bool SpaceQuery::segment_free(const YawPose& a, const YawPose& b) const {
  const double length = (b.position - a.position).norm();
  if (!std::isfinite(length)) return false;  // never certified free
  const auto at = [&](double t) { return clearance(interpolate(a, b, t)); };
  return detail::cover(at, length, clearance(a), resolution()).free;
}

namespace {
/// Calls `visit` on the vertices and the samples every `step` along a polyline; false when a
/// segment cannot be walked (it is skipped but for its end).
template <typename Visit>
bool for_each_sample(const Path& path, double step, Visit&& visit) {
  bool walked = true;
  visit(path.front());
  for (std::size_t i = 1; i < path.size(); ++i) {
    const auto n = step_count((path[i].position - path[i - 1].position).norm(), step);
    if (!n || *n == 0) {
      walked = walked && n.has_value();
      visit(path[i]);
      continue;
    }
    for (std::uint64_t k = 1; k <= *n; ++k)
      visit(interpolate(path[i - 1], path[i], static_cast<double>(k) / static_cast<double>(*n)));
  }
  return walked;
}
}  // namespace

double min_clearance(const SpaceQuery& query, const Path& path, double step) {
  if (path.empty()) return std::numeric_limits<double>::infinity();
  // First the least cheap bound and its sample, measured; then every sample whose bound lies
  // below the least measured (a measured value is never below its bound).
  double least = std::numeric_limits<double>::infinity();
  YawPose at = path.front();
  const bool walked = for_each_sample(path, step, [&](const YawPose& p) {
    const double c = query.clearance(p);
    if (c < least) least = c, at = p;
  });
  double best = std::max(least, query.measured_clearance(at));
  for_each_sample(path, step, [&](const YawPose& p) {
    const double c = query.clearance(p);
    if (c < best) best = std::min(best, std::max(c, query.measured_clearance(p)));
  });
  // A segment that cannot be walked counts as touching: never an over-estimate.
  return walked ? best : std::min(best, 0.0);
}

bool path_free(const SpaceQuery& query, const Path& path) {
  if (path.empty()) return true;
  if (!query.pose_free(path.front())) return false;
  for (std::size_t i = 1; i < path.size(); ++i) {
    if (!query.segment_free(path[i - 1], path[i])) return false;
  }
  return true;
}

}  // namespace manobra::planning
