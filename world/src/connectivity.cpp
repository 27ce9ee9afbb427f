// Free-space connectivity: flood fill over a lattice of points where the vehicle fits.
#include "manobra/world/connectivity.h"

#include <algorithm>
#include <cmath>
#include <deque>
#include <vector>

namespace manobra::world {
namespace {

/// Points per axis over `bounds` at `step` (at least one on every non-empty axis).
Eigen::Vector3i lattice_size(const Aabb& bounds, double step) {
  Eigen::Vector3i n;
  for (int a = 0; a < 3; ++a) {
    const double span = bounds.max[a] - bounds.min[a];
    n[a] = std::max(1, static_cast<int>(std::floor(span / step + 1e-9)));
  }
  return n;
}

std::uint64_t count(const Eigen::Vector3i& n) {
  return std::uint64_t(n.x()) * std::uint64_t(n.y()) * std::uint64_t(n.z());
}

}  // namespace

Connectivity free_connectivity(const CollisionChecker& checker, std::uint64_t max_points) {
  Connectivity out;
  const Aabb bounds = checker.bounds();
  const double res = checker.resolution();
  if (bounds.empty() || !(res > 0.0)) return out;
  max_points = std::clamp<std::uint64_t>(max_points, 1, kMaxConnectivityPoints);
  // The factor grows until the lattice fits the cap; at most cbrt(cells) tries.
  int factor = 1;
  Eigen::Vector3i n = lattice_size(bounds, res);
  while (count(n) > max_points) {
    ++factor;
    n = lattice_size(bounds, res * factor);
  }
  out.step = res * factor;
  out.points = n;
  out.fine = out.step <= std::max(res, checker.shape().bounding_radius()) + 1e-9;
  const std::uint64_t total = count(n);
  const auto point_at = [&](std::uint64_t i) {
    const auto x = static_cast<int>(i % std::uint64_t(n.x()));
    const auto y = static_cast<int>((i / std::uint64_t(n.x())) % std::uint64_t(n.y()));
    const auto z = static_cast<int>(i / (std::uint64_t(n.x()) * std::uint64_t(n.y())));
    return Point(bounds.min.x() + (x + 0.5) * out.step, bounds.min.y() + (y + 0.5) * out.step,
                 bounds.min.z() + (z + 0.5) * out.step);
  };
  std::vector<bool> free(total), seen(total);
  for (std::uint64_t i = 0; i < total; ++i) {
    free[i] = checker.check(Pose::from_yaw(point_at(i), 0.0)) == Validity::Free;
    out.free += free[i] ? 1 : 0;
  }
  out.checked = total;
  const std::int64_t sx = 1, sy = n.x(), sz = std::int64_t{n.x()} * n.y();
  std::deque<std::uint64_t> queue;  // each point enters once: at most `total` in all
  for (std::uint64_t start = 0; start < total; ++start) {
    if (!free[start] || seen[start]) continue;
    ++out.components;
    std::uint64_t size = 0;
    Aabb box;
    box.min = box.max = point_at(start);
    seen[start] = true;
    queue.push_back(start);
    while (!queue.empty()) {
      const std::uint64_t i = queue.front();
      queue.pop_front();
      ++size;
      const Point p = point_at(i);
      box.min = box.min.cwiseMin(p);
      box.max = box.max.cwiseMax(p);
      const auto x = static_cast<int>(i % std::uint64_t(n.x()));
      const auto y = static_cast<int>((i / std::uint64_t(n.x())) % std::uint64_t(n.y()));
      const auto z = static_cast<int>(i / std::uint64_t(sz));
      const auto visit = [&](bool inside, std::int64_t offset) {
        if (!inside) return;
        const auto j = static_cast<std::uint64_t>(static_cast<std::int64_t>(i) + offset);
        if (!free[j] || seen[j]) return;
        seen[j] = true;
        queue.push_back(j);
      };
      visit(x > 0, -sx);
      visit(x + 1 < n.x(), sx);
      visit(y > 0, -sy);
      visit(y + 1 < n.y(), sy);
      visit(z > 0, -sz);
      visit(z + 1 < n.z(), sz);
    }
    if (size > out.largest) {
      out.largest = size;
      out.largest_extent = box;
    }
  }
  return out;
}

}  // namespace manobra::world
