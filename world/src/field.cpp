// The compact distance field: for each cell, the exact Euclidean distance from its centre to the
// nearest occupied voxel's box (a separable, linear-time transform after Felzenszwalb and
// Huttenlocher), quantised down to 1/8 voxel in one byte, truncated, stored in 8x8x8 blocks;
// uniform blocks (deep in free space or rock) share one copy.
#include <algorithm>
#include <cmath>
#include <limits>

#include "detail/snapshot.h"

namespace manobra::world::detail {
namespace {

// One pass of the box-distance transform along a row, in half-cell units. A site q's cost at
// cell p is f[q] + H(p - q) with H(0) = 0 and H(d) = (2|d| - 1)^2 otherwise: the squared
// distance, in half cells, from a cell centre to the nearest face of a voxel |d| cells away. On
// each side that is the parabola (y - 2q)^2 at y = 2p -+ 1, so one lower envelope of the
// parabolas centred at 2q (Felzenszwalb-Huttenlocher), evaluated at the odd points, gives
// out[p] = min(f[p], E(2p - 1), E(2p + 1)) exactly.
void envelope(const std::int64_t* f, std::int64_t* out, int n, std::int64_t inf, int* v,
              double* z) {
  int k = -1;
  for (int q = 0; q < n; ++q) {
    if (f[q] >= inf) continue;
    if (k < 0) {
      k = 0;
      v[0] = q;
      z[0] = -std::numeric_limits<double>::infinity();
      z[1] = std::numeric_limits<double>::infinity();
      continue;
    }
    double s = 0.0;
    while (true) {
      const int p = v[k];
      s = (static_cast<double>(f[q] + 4 * std::int64_t{q} * q) -
           static_cast<double>(f[p] + 4 * std::int64_t{p} * p)) /
          (4.0 * (q - p));
      if (s > z[k]) break;
      --k;
    }
    ++k;
    v[k] = q;
    z[k] = s;
    z[k + 1] = std::numeric_limits<double>::infinity();
  }
  if (k < 0) {
    std::fill(out, out + n, inf);
    return;
  }
  int j = 0;
  std::int64_t left = inf;  // E(2p - 1)
  for (int q = 0; q <= n; ++q) {
    const double y = 2.0 * q - 1.0;
    while (z[j + 1] < y) ++j;
    const std::int64_t dy = 2 * std::int64_t{q} - 1 - 2 * std::int64_t{v[j]};
    const std::int64_t right = std::min(inf, dy * dy + f[v[j]]);  // E(2q - 1)
    if (q > 0) out[q - 1] = std::min({f[q - 1], left, right});
    left = right;
  }
}

}  // namespace

void distance_transform(std::vector<Squared>& d, const Eigen::Vector3i& n, Squared inf,
                        const std::stop_token& stop) {
  const int longest = n.maxCoeff();
  std::vector<std::int64_t> f(static_cast<std::size_t>(longest)), out(f.size());
  std::vector<int> v(f.size());
  std::vector<double> z(f.size() + 1);
  const std::array<std::int64_t, 3> stride{1, n.x(), std::int64_t{n.x()} * n.y()};
  for (int axis = 0; axis < 3; ++axis) {
    const int len = n[axis];
    const int a = (axis + 1) % 3, b = (axis + 2) % 3;
    for (int j = 0; j < n[b]; ++j) {
      if (stop.stop_requested()) return;
      for (int i = 0; i < n[a]; ++i) {
        const std::int64_t start =
            i * stride[static_cast<std::size_t>(a)] + j * stride[static_cast<std::size_t>(b)];
        const std::int64_t step = stride[static_cast<std::size_t>(axis)];
        for (int q = 0; q < len; ++q)
          f[static_cast<std::size_t>(q)] = d[static_cast<std::size_t>(start + q * step)];
        envelope(f.data(), out.data(), len, inf, v.data(), z.data());
        for (int q = 0; q < len; ++q)
          d[static_cast<std::size_t>(start + q * step)] =
              static_cast<Squared>(out[static_cast<std::size_t>(q)]);
      }
    }
  }
}

Squared squared_cap(int clamp_units) {
  const int half_cells = 2 * (clamp_units / kUnitsPerCell + 2);
  return static_cast<Squared>(half_cells * half_cells);
}

std::uint8_t quantize(Squared sq, int clamp_units) {
  if (sq >= squared_cap(clamp_units)) return static_cast<std::uint8_t>(clamp_units);
  const double units = std::floor(std::sqrt(static_cast<double>(sq)) * (kUnitsPerCell / 2));
  return static_cast<std::uint8_t>(std::min<double>(units, clamp_units));
}

std::shared_ptr<const Field> build_field(const Grid& g, std::vector<Squared>& d, int clamp_units,
                                         const std::vector<std::shared_ptr<const Block>>& uniform,
                                         const std::stop_token& stop) {
  distance_transform(d, g.n, squared_cap(clamp_units), stop);
  if (stop.stop_requested()) return nullptr;
  auto field = std::make_shared<Field>();
  const auto blocks = static_cast<std::size_t>(g.nb.x()) * g.nb.y() * g.nb.z();
  field->blocks.resize(blocks);
  field->data.resize(blocks);
  field->low.resize(blocks * 8);
  Block block;
  for (int bz = 0; bz < g.nb.z(); ++bz) {
    if (stop.stop_requested()) return nullptr;
    for (int by = 0; by < g.nb.y(); ++by)
      for (int bx = 0; bx < g.nb.x(); ++bx) {
        // Cells past the grid's end (partial blocks) repeat the last cell's value.
        for (int cz = 0; cz < kBlockSide; ++cz)
          for (int cy = 0; cy < kBlockSide; ++cy)
            for (int cx = 0; cx < kBlockSide; ++cx) {
              const int x = std::min(bx * kBlockSide + cx, g.n.x() - 1);
              const int y = std::min(by * kBlockSide + cy, g.n.y() - 1);
              const int z = std::min(bz * kBlockSide + cz, g.n.z() - 1);
              const std::size_t i =
                  static_cast<std::size_t>(x) +
                  static_cast<std::size_t>(g.n.x()) *
                      (static_cast<std::size_t>(y) +
                       static_cast<std::size_t>(g.n.y()) * static_cast<std::size_t>(z));
              block[static_cast<std::size_t>(Grid::cell_in_block(cx, cy, cz))] =
                  quantize(d[i], clamp_units);
            }
        const auto bi = static_cast<std::size_t>(g.block_index(bx, by, bz));
        const bool same =
            std::all_of(block.begin(), block.end(), [&](std::uint8_t x) { return x == block[0]; });
        field->blocks[bi] = same ? uniform[block[0]] : std::make_shared<const Block>(block);
        field->data[bi] = field->blocks[bi]->data();
        field->set_low(bi, block);
      }
  }
  return field;
}

void obstacle_cells(const Grid& g, const Obstacle& o, Eigen::Vector3i& lo, Eigen::Vector3i& hi) {
  const Eigen::Vector3d half = o.kind == Obstacle::Kind::Box ? Eigen::Vector3d(o.size / 2.0)
                                                             : Eigen::Vector3d::Constant(o.radius);
  const Eigen::Vector3d a = ((o.center - half - g.origin) * g.inv).array() - 1.0;
  const Eigen::Vector3d b = (o.center + half - g.origin) * g.inv;
  for (int i = 0; i < 3; ++i) {
    lo[i] = static_cast<int>(std::max(-1.0, std::ceil(a[i] - 1e-9)));
    hi[i] = static_cast<int>(std::min<double>(g.n[i], std::floor(b[i] + 1e-9)));
  }
  lo = lo.cwiseMax(0);
  hi = hi.cwiseMin(g.n - Eigen::Vector3i::Ones());
}

bool obstacle_touches(const Grid& g, const Obstacle& o, int x, int y, int z) {
  const Point c = g.center(x, y, z);
  const double h = g.res / 2.0;
  if (o.kind == Obstacle::Kind::Box) {
    const Eigen::Vector3d gap = ((c - o.center).cwiseAbs() - o.size / 2.0).array() - h;
    return (gap.array() <= 1e-9).all();
  }
  const Eigen::Vector3d gap = ((c - o.center).cwiseAbs().array() - h).max(0.0);
  return gap.norm() <= o.radius + 1e-9;
}

}  // namespace manobra::world::detail
