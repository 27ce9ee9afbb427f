// The place query (query.h): state at a point, then a bounded shell search for the nearest fit.
#include "manobra/world/query.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "manobra/world/ground.h"

namespace manobra::world {
namespace {

bool on_ground(const CollisionChecker& checker) {
  return checker.vehicle().kind == VehicleKind::Ground;
}

/// A ground vehicle stands on the floor there; any other vehicle needs none.
bool supported(const CollisionChecker& checker, const Point& q, double yaw) {
  return !on_ground(checker) || ground_contact(checker, Pose::from_yaw(q, yaw)).supported;
}

bool fits(const CollisionChecker& checker, const Aabb& bounds, const Point& q, double yaw) {
  return bounds.contains(q) && checker.check(Pose::from_yaw(q, yaw)) == Validity::Free &&
         supported(checker, q, yaw);
}

PlaceState state_at(const CollisionChecker& checker, const Aabb& bounds, const Probe& out,
                    double yaw) {
  if (!bounds.contains(out.point)) return PlaceState::Outside;
  if (out.occupancy == Occupancy::Occupied || checker.occupancy(out.point) == Occupancy::Occupied)
    return out.occupancy == Occupancy::Unknown ? PlaceState::Unknown : PlaceState::Occupied;
  if (checker.check(Pose::from_yaw(out.point, yaw)) != Validity::Free) return PlaceState::TooClose;
  return supported(checker, out.point, yaw) ? PlaceState::Fits : PlaceState::NoFloor;
}

/// The distance from `p` to the nearest cell the checker calls occupied, exact (to the cells'
/// boxes) within `needed` plus a cell; beyond, the field's lower bound but at least that far.
double clearance_at(const CollisionChecker& checker, const Point& p, double needed) {
  const double res = checker.resolution();
  const double reach = needed + res;
  const int n = static_cast<int>(std::ceil(reach / res));
  if (n > 50) return checker.distance(p);  // a vehicle of more than 50 cells: the field's bound
  const Eigen::Vector3d cell = (p / res).array().floor().matrix();
  double best = std::numeric_limits<double>::infinity();
  for (int i = -n; i <= n; ++i) {
    for (int j = -n; j <= n; ++j) {
      for (int l = -n; l <= n; ++l) {
        const Point c = (cell + Eigen::Vector3d(i + 0.5, j + 0.5, l + 0.5)) * res;
        const double d = ((p - c).cwiseAbs().array() - res / 2).max(0.0).matrix().norm();
        if (d >= best || d > reach) continue;
        if (checker.occupancy(c) == Occupancy::Occupied) best = d;
      }
    }
  }
  return std::isfinite(best) ? best : std::max(checker.distance(p), reach);
}

/// Walks cubic shells of cells of side `step` about the point clamped into the bounds, nearest
/// shells first, until no later shell can hold anything nearer than the best found.
void search_shells(const Map& map, const CollisionChecker& checker, const Aabb& bounds,
                   const ProbeOptions& options, double step, Probe& out, bool& free_seen,
                   bool& unknown_seen) {
  const Point centre = out.point.cwiseMax(bounds.min).cwiseMin(bounds.max);
  const double offset = (centre - out.point).norm();
  const double radius = std::isfinite(options.max_radius) ? std::max(0.0, options.max_radius) : 0.0;
  const int shells = std::min(ProbeOptions::kMaxShells, static_cast<int>(std::ceil(radius / step)));
  out.searched_radius = shells * step;
  double best = 0.0;
  for (int k = 0; k <= shells; ++k) {
    if (out.nearest && k * step - offset >= best) break;
    for (int i = -k; i <= k; ++i) {
      for (int j = -k; j <= k; ++j) {
        for (int l = -k; l <= k; ++l) {
          if (std::max({std::abs(i), std::abs(j), std::abs(l)}) != k) continue;
          const Point q = centre + step * Eigen::Vector3d(i, j, l);
          if (!bounds.contains(q)) continue;
          ++out.cells_searched;
          const Occupancy known = map.occupancy(q);
          free_seen |= known == Occupancy::Free;
          unknown_seen |= known == Occupancy::Unknown;
          const double d = (q - out.point).norm();
          if (out.nearest && d >= best) continue;
          if (checker.occupancy(q) == Occupancy::Occupied) continue;
          if (!fits(checker, bounds, q, options.yaw)) continue;
          out.nearest = q;
          best = d;
        }
      }
    }
  }
  out.nearest_distance = best;
}

/// At the map's resolution out to kMaxShells cells first; then, when nothing was found and the
/// radius reaches farther, in coarser cells out to it.
void search_nearest(const Map& map, const CollisionChecker& checker, const Aabb& bounds,
                    const ProbeOptions& options, Probe& out) {
  bool free_seen = false, unknown_seen = false;
  const double fine = checker.resolution();
  search_shells(map, checker, bounds, options, fine, out, free_seen, unknown_seen);
  const double coarse = options.max_radius / ProbeOptions::kMaxShells;
  if (!out.nearest && coarse > fine)
    search_shells(map, checker, bounds, options, coarse, out, free_seen, unknown_seen);
  out.unknown_free_would_help =
      !out.nearest && out.policy == UnknownSpace::Occupied && !free_seen && unknown_seen;
}

}  // namespace

std::string_view to_string(PlaceState state) {
  switch (state) {
    case PlaceState::Fits:
      return "free";
    case PlaceState::Outside:
      return "outside";
    case PlaceState::Occupied:
      return "occupied";
    case PlaceState::Unknown:
      return "unknown";
    case PlaceState::TooClose:
      return "too_close";
    case PlaceState::NoFloor:
      return "no_floor";
  }
  return "outside";
}

Probe probe(const Map& map, const CollisionChecker& checker, const Point& p,
            const ProbeOptions& options) {
  Probe out;
  out.point = p;
  out.policy = checker.unknown_space();
  out.needed = checker.shape().bounding_radius();
  const Aabb bounds = checker.bounds();
  out.bounds = bounds;
  if (!p.allFinite()) {
    out.outside_by = Eigen::Vector3d::Constant(std::numeric_limits<double>::infinity());
    out.outside_distance = std::numeric_limits<double>::infinity();
    return out;
  }
  out.outside_by = (bounds.min - p).cwiseMax(p - bounds.max).cwiseMax(0.0);
  out.outside_distance = out.outside_by.norm();
  out.occupancy = bounds.contains(p) ? map.occupancy(p) : Occupancy::Unknown;
  out.clearance = bounds.contains(p) ? clearance_at(checker, p, out.needed) : 0.0;
  out.state = state_at(checker, bounds, out, options.yaw);
  if (on_ground(checker) && bounds.contains(p)) {
    out.support_reach = support_reach(checker);
    out.floor_top = ground_contact(checker, Pose::from_yaw(p, options.yaw)).floor_top;
    if (out.floor_top) out.ride_height = ride_height(checker, *out.floor_top);
  }
  if (out.state != PlaceState::Fits) search_nearest(map, checker, bounds, options, out);
  return out;
}

std::vector<Point> sample_free(const CollisionChecker& checker, std::size_t n, std::uint64_t seed,
                               double min_separation) {
  n = std::min(n, kMaxSamples);
  const Aabb bounds = checker.bounds();
  std::vector<Point> out;
  if (bounds.empty() || n == 0) return out;
  std::uint64_t state = seed;
  const auto unit = [&state] {  // SplitMix64: the same numbers on every platform
    std::uint64_t z = (state += 0x9E3779B97F4A7C15ull);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    return static_cast<double>((z ^ (z >> 31)) >> 11) * 0x1.0p-53;
  };
  const double separation = std::isfinite(min_separation) ? std::max(0.0, min_separation) : 0.0;
  for (std::size_t tries = 0; tries < n * kTriesPerSample && out.size() < n; ++tries) {
    Point q;
    for (int i = 0; i < 3; ++i) {  // to the millimetre, as the points file keeps it
      q[i] = bounds.min[i] + unit() * (bounds.max[i] - bounds.min[i]);
      q[i] = std::round(q[i] * 1000.0) / 1000.0;
    }
    if (on_ground(checker)) {
      // A ground vehicle's place is on the floor under the sampled point, at its ride height.
      const auto top = ground_contact(checker, Pose::from_yaw(q, 0.0)).floor_top;
      if (!top) continue;
      q.z() = std::ceil(ride_height(checker, *top) * 1000.0) / 1000.0;
    }
    if (!fits(checker, bounds, q, 0.0)) continue;
    const bool apart = std::all_of(out.begin(), out.end(),
                                   [&](const Point& o) { return (o - q).norm() >= separation; });
    if (apart) out.push_back(q);
  }
  return out;
}

std::string format_point(const Point& p) {
  return fmt::format("({:.2f}, {:.2f}, {:.2f})", p.x(), p.y(), p.z());
}

std::string describe_state(const Probe& probe) {
  switch (probe.state) {
    case PlaceState::Fits:
      return "free";
    case PlaceState::Outside: {
      std::string axes;
      const char* names[3] = {"x", "y", "z"};
      for (int i = 0; i < 3; ++i) {
        if (probe.outside_by[i] <= 0.0) continue;
        const bool below = probe.point[i] < probe.bounds.min[i];
        axes += fmt::format("{}{} {}{:.2f} m", axes.empty() ? "" : ", ", names[i],
                            below ? "-" : "+", probe.outside_by[i]);
      }
      return fmt::format("outside the map's bounds by {:.2f} m ({})", probe.outside_distance, axes);
    }
    case PlaceState::Occupied:
      return "occupied";
    case PlaceState::Unknown:
      return "in unknown space (the vehicle treats unknown space as occupied)";
    case PlaceState::TooClose:
      return fmt::format("too close to an obstacle: clearance {:.2f} m, needs {:.2f} m",
                         probe.clearance, probe.needed);
    case PlaceState::NoFloor: {
      std::string text = fmt::format(
          "not on the floor: nothing holds the ground vehicle up within {:.2f} m below its "
          "footprint (a hole, an edge, or too high above the floor)",
          probe.support_reach);
      if (probe.ride_height)
        text += fmt::format("; the floor below is at z {:.2f} m, where it rides at z {:.2f} m",
                            // rounded first: a floor at z 0 never reads "-0.00"
                            std::round(probe.floor_top.value_or(0.0) * 100.0) / 100.0 + 0.0,
                            *probe.ride_height);
      return text;
    }
  }
  return "outside the map's bounds";
}

std::string describe_fix(const Probe& probe) {
  if (probe.state == PlaceState::Fits) return {};
  if (probe.nearest) {
    return fmt::format("nearest free place for the vehicle: {}, {:.2f} m away",
                       format_point(*probe.nearest), probe.nearest_distance);
  }
  std::string text =
      fmt::format("no free place for the vehicle within {:.2f} m", probe.searched_radius);
  if (probe.unknown_free_would_help)
    text +=
        "; the map has no free voxels around: a vehicle with `unknown: free` may use its "
        "unknown space";
  return text;
}

}  // namespace manobra::world
