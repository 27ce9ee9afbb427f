// Occupancy projections of a run's picture (no drawing here): top-down and along the path.
#include <algorithm>
#include <cmath>
#include <utility>

#include "manobra/planning/picture.h"

namespace manobra::planning {
namespace {

/// Lowest and highest point of every path and the start: the band the vehicle flew in.
std::pair<double, double> path_heights(const PictureInput& in) {
  double lo = in.start.position.z(), hi = lo;
  for (const auto* set : {&in.planned, &in.flown}) {
    for (const PicturePath& p : *set) {
      for (const auto& q : p.points) lo = std::min(lo, q.z()), hi = std::max(hi, q.z());
    }
  }
  return {lo, hi};
}

/// Shades of the top view: what lies below the band, and the band's lowest voxels.
constexpr double kBelowBand = 0.06;
constexpr double kBandFloor = 0.25;

bool occupied(const world::CollisionChecker& c, const Eigen::Vector3d& p) {
  return c.occupancy(p) == world::Occupancy::Occupied;
}

}  // namespace

Projection project_top(const PictureInput& in, int max_cells) {
  Projection out;
  if (!in.map || max_cells < 1) return out;
  const world::CollisionChecker& c = *in.map;
  const world::Aabb b = c.bounds();
  if (b.empty()) return out;
  const double res = c.resolution();
  const Eigen::Vector3d size = b.size();
  const double cell = std::max(res, std::max(size.x(), size.y()) / max_cells);
  out.width = std::max(1, static_cast<int>(std::ceil(size.x() / cell - 1e-9)));
  out.height = std::max(1, static_cast<int>(std::ceil(size.y() / cell - 1e-9)));
  out.x0 = b.min.x();
  out.y0 = b.min.y();
  out.cell_x = out.cell_y = cell;
  // The band the vehicle flew in, widened by its own size (at least half a metre) on each side:
  // a ceiling, lintels or lamps above it and the floor below it do not hide what it flew past.
  const auto [lo, hi] = path_heights(in);
  const double margin = std::max({0.5, 2.0 * c.shape().bounding_radius(), 2.0 * res});
  out.cut = std::clamp(hi + margin, b.min.z() + res, b.max.z());
  out.band_low = std::clamp(lo - margin, b.min.z(), out.cut - res);
  const double span = std::max(out.cut - out.band_low, res);
  // Voxel rows from the cut down to the map's floor: a count known before the walk.
  const auto rows = static_cast<long>(std::ceil((out.cut - b.min.z()) / res - 1e-9));
  out.value.assign(static_cast<std::size_t>(out.width) * out.height, -1.0f);
  for (int j = 0; j < out.height; ++j) {
    for (int i = 0; i < out.width; ++i) {
      const double x = out.x0 + (i + 0.5) * cell, y = out.y0 + (j + 0.5) * cell;
      const long k = c.first_occupied_below(x, y, out.cut, rows);
      if (k < 0) continue;
      const double z = out.cut - (static_cast<double>(k) + 0.5) * res;
      // In the band: shaded by height there; below it (the floor): the lightest shade.
      out.value[static_cast<std::size_t>(j) * out.width + i] =
          z >= out.band_low
              ? static_cast<float>(std::clamp(
                    kBandFloor + (1.0 - kBandFloor) * (z - out.band_low) / span, kBandFloor, 1.0))
              : static_cast<float>(kBelowBand);
    }
  }
  return out;
}

std::vector<Eigen::Vector3d> side_spine(const PictureInput& in) {
  std::vector<Eigen::Vector3d> spine;
  const auto take = [&spine](const std::vector<PicturePath>& set) {
    for (const PicturePath& p : set) {
      for (const auto& q : p.points) {
        if (spine.empty() || (spine.back() - q).norm() > 1e-6) spine.push_back(q);
      }
    }
  };
  take(in.flown);
  if (spine.size() < 2) {
    spine.clear();
    take(in.planned);
  }
  return spine;
}

Projection project_side(const PictureInput& in, const std::vector<Eigen::Vector3d>& spine,
                        int max_cells) {
  Projection out;
  if (!in.map || spine.size() < 2 || max_cells < 1) return out;
  const world::CollisionChecker& c = *in.map;
  const world::Aabb b = c.bounds();
  const double res = c.resolution();
  std::vector<double> s(spine.size(), 0.0);
  for (std::size_t i = 1; i < spine.size(); ++i) s[i] = s[i - 1] + (spine[i] - spine[i - 1]).norm();
  const double length = s.back();
  if (!(length > 0.0)) return out;
  out.cell_x = std::max(res, length / max_cells);
  out.cell_y = std::max(res, b.size().z() / max_cells);
  out.width = std::max(1, static_cast<int>(std::ceil(length / out.cell_x)));
  out.height = std::max(1, static_cast<int>(std::ceil(b.size().z() / out.cell_y - 1e-9)));
  out.x0 = 0.0;
  out.y0 = b.min.z();
  out.value.assign(static_cast<std::size_t>(out.width) * out.height, -1.0f);
  const double band = 1.0;  // metres either side of the path
  const int lateral = std::max(1, static_cast<int>(std::round(band / res)));
  Eigen::Vector2d tangent(1, 0);
  std::size_t seg = 1;
  for (int i = 0; i < out.width; ++i) {
    const double at = std::min((i + 0.5) * out.cell_x, length);
    while (seg + 1 < spine.size() && s[seg] < at) ++seg;
    const double len = s[seg] - s[seg - 1];
    const double f = len > 0 ? (at - s[seg - 1]) / len : 0.0;
    const Eigen::Vector3d p = spine[seg - 1] + f * (spine[seg] - spine[seg - 1]);
    const Eigen::Vector2d d = (spine[seg] - spine[seg - 1]).head<2>();
    if (d.norm() > 1e-6) tangent = d.normalized();
    const Eigen::Vector3d normal(-tangent.y(), tangent.x(), 0.0);
    for (int j = 0; j < out.height; ++j) {
      const double z = out.y0 + (j + 0.5) * out.cell_y;
      float shade = -1.0f;
      for (int k = 0; k <= lateral && shade < 0; ++k) {
        for (const int sign : {1, -1}) {
          const Eigen::Vector3d q = Eigen::Vector3d(p.x(), p.y(), z) + sign * k * res * normal;
          if (b.contains(q) && occupied(c, q)) {
            shade = static_cast<float>(1.0 - 0.75 * k / lateral);
            break;
          }
        }
      }
      out.value[static_cast<std::size_t>(j) * out.width + i] = shade;
    }
  }
  return out;
}

}  // namespace manobra::planning
