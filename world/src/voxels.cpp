// Surface voxels of the distance field and the exact distance from a point to the nearest one:
// the band test that decides most poses the field leaves open, before FCL.
#include <algorithm>
#include <array>
#include <bit>
#include <cmath>
#include <limits>

#include "detail/snapshot.h"

namespace manobra::world::detail {
namespace {

// Writes the surface bits of block (bx, by, bz) into its eight layer words at `out`.
void block_mask(const Grid& g, const Field& f, int bx, int by, int bz, std::uint64_t* out) {
  const std::uint8_t* d = f.data[static_cast<std::size_t>(g.block_index(bx, by, bz))];
  if (std::find(d, d + kBlockCells, std::uint8_t{0}) == d + kBlockCells) return;
  const auto free_at = [&](int x, int y, int z) {
    if (x < 0 || y < 0 || z < 0 || x >= g.n.x() || y >= g.n.y() || z >= g.n.z()) return true;
    return f.at(g, x, y, z) != 0;
  };
  for (int lz = 0; lz < kBlockSide; ++lz)
    for (int ly = 0; ly < kBlockSide; ++ly)
      for (int lx = 0; lx < kBlockSide; ++lx) {
        const int x = bx * kBlockSide + lx, y = by * kBlockSide + ly, z = bz * kBlockSide + lz;
        if (x >= g.n.x() || y >= g.n.y() || z >= g.n.z()) continue;  // past the grid's end
        if (d[Grid::cell_in_block(lx, ly, lz)] != 0) continue;
        if (free_at(x - 1, y, z) || free_at(x + 1, y, z) || free_at(x, y - 1, z) ||
            free_at(x, y + 1, z) || free_at(x, y, z - 1) || free_at(x, y, z + 1))
          out[lz] |= std::uint64_t{1} << (lx + kBlockSide * ly);
      }
}

// Bits of the cells [a, b] (block-local, inclusive) of one row, and of rows [a, b] of a layer.
std::uint64_t row_bits(int a, int b) {
  return ((std::uint64_t{2} << b) - (std::uint64_t{1} << a)) & 0xFF;
}
std::uint64_t layer_bits(int xa, int xb, int ya, int yb) {
  const std::uint64_t up_to =
      yb == kBlockSide - 1 ? ~std::uint64_t{0} : (std::uint64_t{1} << (8 * (yb + 1))) - 1;
  const std::uint64_t from = ~((std::uint64_t{1} << (8 * ya)) - 1);
  return (row_bits(xa, xb) * 0x0101010101010101ULL) & up_to & from;
}

}  // namespace

std::vector<std::uint64_t> surface_masks(const Grid& g, const Field& field) {
  std::vector<std::uint64_t> out(field.data.size() * kBlockSide, 0);
  for (int bz = 0; bz < g.nb.z(); ++bz)
    for (int by = 0; by < g.nb.y(); ++by)
      for (int bx = 0; bx < g.nb.x(); ++bx)
        block_mask(g, field, bx, by, bz,
                   out.data() + static_cast<std::size_t>(g.block_index(bx, by, bz)) * kBlockSide);
  return out;
}

double nearest_surface_sq(const Grid& g, const std::uint64_t* surface, const Eigen::Vector3d& f,
                          double reach, double stop_below) {
  constexpr int kMaxSpan = 160;
  std::array<int, 3> lo{}, hi{};
  for (int a = 0; a < 3; ++a) {
    const auto s = static_cast<std::size_t>(a);
    // Cell c's box [c, c + 1] comes within `reach` of f[a] along the axis for c in [lo, hi].
    lo[s] = std::max(0, static_cast<int>(std::ceil(f[a] - reach)) - 1);
    hi[s] = std::min(g.n[a] - 1, static_cast<int>(std::floor(f[a] + reach)));
    if (lo[s] > hi[s]) return std::numeric_limits<double>::infinity();
    if (hi[s] - lo[s] >= kMaxSpan) return -1.0;  // too large to enumerate: the caller asks FCL
  }
  // Squared distance along each axis from f to the cells of the window (falls, then rises).
  std::array<std::array<double, kMaxSpan>, 3> axis;  // only [0, hi - lo] is written and read
  for (std::size_t a = 0; a < 3; ++a)
    for (int c = lo[a]; c <= hi[a]; ++c) {
      const double gap =
          std::max({0.0, c - f[static_cast<int>(a)], f[static_cast<int>(a)] - c - 1});
      axis[a][static_cast<std::size_t>(c - lo[a])] = gap * gap;
    }
  // The cells [a, b] of an axis within `room` (squared) of f along it.
  const auto range = [&](std::size_t a, double room, int& from, int& to) {
    from = lo[a];
    to = hi[a];
    while (from <= to && axis[a][static_cast<std::size_t>(from - lo[a])] > room) ++from;
    while (to >= from && axis[a][static_cast<std::size_t>(to - lo[a])] > room) --to;
    return from <= to;
  };
  double best = std::numeric_limits<double>::infinity();
  const double reach_sq = reach * reach;
  // Layers from the position's own outwards, so that a collision is usually found early.
  const int zc = std::clamp(static_cast<int>(std::floor(f.z())), lo[2], hi[2]);
  for (int k = 0; k <= 2 * (hi[2] - lo[2]) + 1; ++k) {
    const int z = (k & 1) != 0 ? zc + (k + 1) / 2 : zc - k / 2;
    if (z < lo[2] || z > hi[2]) continue;
    const double dz = axis[2][static_cast<std::size_t>(z - lo[2])];
    const double room = std::min(reach_sq, best) - dz;
    int y0 = 0, y1 = 0, x0 = 0, x1 = 0;
    if (room < 0.0 || !range(1, room, y0, y1) || !range(0, room, x0, x1)) continue;
    const int bz = z >> kBlockBits, lz = z & (kBlockSide - 1);
    for (int by = y0 >> kBlockBits; by <= y1 >> kBlockBits; ++by) {
      const int ya = std::max(y0 - by * kBlockSide, 0);
      const int yb = std::min(y1 - by * kBlockSide, kBlockSide - 1);
      for (int bx = x0 >> kBlockBits; bx <= x1 >> kBlockBits; ++bx) {
        std::uint64_t w = surface[static_cast<std::size_t>(g.block_index(bx, by, bz)) * kBlockSide +
                                  static_cast<std::size_t>(lz)];
        if (w == 0) continue;
        const int xa = std::max(x0 - bx * kBlockSide, 0);
        const int xb = std::min(x1 - bx * kBlockSide, kBlockSide - 1);
        w &= layer_bits(xa, xb, ya, yb);
        while (w != 0) {
          const int bit = std::countr_zero(w);
          w &= w - 1;
          const int x = bx * kBlockSide + (bit & (kBlockSide - 1));
          const int y = by * kBlockSide + (bit >> kBlockBits);
          const double d = axis[0][static_cast<std::size_t>(x - lo[0])] +
                           axis[1][static_cast<std::size_t>(y - lo[1])] + dz;
          if (d < best) {
            best = d;
            if (best < stop_below) return best;
          }
        }
      }
    }
  }
  return best;
}

}  // namespace manobra::world::detail
