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

double min_clearance(const SpaceQuery& query, const Path& path, double step) {
  double best = std::numeric_limits<double>::infinity();
  if (path.empty()) return best;
  best = query.clearance(path.front());
  for (std::size_t i = 1; i < path.size(); ++i) {
    const auto n = step_count((path[i].position - path[i - 1].position).norm(), step);
    if (!n) {  // a segment that cannot be walked counts as touching: never an over-estimate
      best = std::min({best, 0.0, query.clearance(path[i])});
      continue;
    }
    for (std::uint64_t k = 1; k <= *n; ++k) {
      const double t = static_cast<double>(k) / static_cast<double>(*n);
      best = std::min(best, query.clearance(interpolate(path[i - 1], path[i], t)));
    }
    if (*n == 0) best = std::min(best, query.clearance(path[i]));
  }
  return best;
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
