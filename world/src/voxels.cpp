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

const Mask kNoSurface{};

std::shared_ptr<const Mask> blockMask(const Grid& g, const Field& f, int bx, int by, int bz) {
  const std::uint8_t* d = f.data[static_cast<std::size_t>(g.blockIndex(bx, by, bz))];
  if (std::find(d, d + kBlockCells, std::uint8_t{0}) == d + kBlockCells) return nullptr;
  const auto freeAt = [&](int x, int y, int z) {
    if (x < 0 || y < 0 || z < 0 || x >= g.n.x() || y >= g.n.y() || z >= g.n.z()) return true;
    return f.at(g, x, y, z) != 0;
  };
  Mask m{};
  bool any = false;
  for (int lz = 0; lz < kBlockSide; ++lz)
    for (int ly = 0; ly < kBlockSide; ++ly)
      for (int lx = 0; lx < kBlockSide; ++lx) {
        const int x = bx * kBlockSide + lx, y = by * kBlockSide + ly, z = bz * kBlockSide + lz;
        if (x >= g.n.x() || y >= g.n.y() || z >= g.n.z()) continue;  // past the grid's end
        if (d[Grid::cellInBlock(lx, ly, lz)] != 0) continue;
        if (freeAt(x - 1, y, z) || freeAt(x + 1, y, z) || freeAt(x, y - 1, z) ||
            freeAt(x, y + 1, z) || freeAt(x, y, z - 1) || freeAt(x, y, z + 1)) {
          m[static_cast<std::size_t>(lz)] |= std::uint64_t{1} << (lx + kBlockSide * ly);
          any = true;
        }
      }
  return any ? std::make_shared<const Mask>(m) : nullptr;
}

// Bits of the cells [a, b] (block-local, inclusive) of one row, and of rows [a, b] of a layer.
std::uint64_t rowBits(int a, int b) {
  return ((std::uint64_t{2} << b) - (std::uint64_t{1} << a)) & 0xFF;
}
std::uint64_t layerBits(int xa, int xb, int ya, int yb) {
  const std::uint64_t upTo =
      yb == kBlockSide - 1 ? ~std::uint64_t{0} : (std::uint64_t{1} << (8 * (yb + 1))) - 1;
  const std::uint64_t from = ~((std::uint64_t{1} << (8 * ya)) - 1);
  return (rowBits(xa, xb) * 0x0101010101010101ULL) & upTo & from;
}

}  // namespace

void updateMasks(const Grid& g, Field& field, const Eigen::Vector3i& lo,
                 const Eigen::Vector3i& hi) {
  const auto blocks = field.data.size();
  if (field.masks.size() != blocks) {
    field.masks.assign(blocks, nullptr);
    field.surface.assign(blocks, kNoSurface.data());
  }
  Eigen::Vector3i blo, bhi;
  for (int a = 0; a < 3; ++a) {
    blo[a] = std::max(lo[a], 0) >> kBlockBits;
    bhi[a] = std::min(std::min(hi[a], g.n[a] - 1) >> kBlockBits, g.nb[a] - 1);
  }
  for (int bz = blo.z(); bz <= bhi.z(); ++bz)
    for (int by = blo.y(); by <= bhi.y(); ++by)
      for (int bx = blo.x(); bx <= bhi.x(); ++bx) {
        const auto bi = static_cast<std::size_t>(g.blockIndex(bx, by, bz));
        field.masks[bi] = blockMask(g, field, bx, by, bz);
        field.surface[bi] = field.masks[bi] ? field.masks[bi]->data() : kNoSurface.data();
      }
}

double nearestSurfaceSq(const Grid& g, const Field& field, const Eigen::Vector3d& f, double reach,
                        double stopBelow) {
  constexpr int kMaxSpan = 160;
  std::array<int, 3> lo{}, hi{};
  for (int a = 0; a < 3; ++a) {
    const auto s = static_cast<std::size_t>(a);
    lo[s] = std::max(0, static_cast<int>(std::floor(f[a] - reach)) - 1);
    hi[s] = std::min(g.n[a] - 1, static_cast<int>(std::floor(f[a] + reach)));
    if (lo[s] > hi[s]) return std::numeric_limits<double>::infinity();
    if (hi[s] - lo[s] >= kMaxSpan) return -1.0;  // too large to enumerate: the caller asks FCL
  }
  // Squared distance along each axis from f to the cells of the window.
  std::array<std::array<double, kMaxSpan>, 3> axis;  // only [0, hi - lo] is written and read
  for (std::size_t a = 0; a < 3; ++a)
    for (int c = lo[a]; c <= hi[a]; ++c) {
      const double gap =
          std::max({0.0, c - f[static_cast<int>(a)], f[static_cast<int>(a)] - c - 1});
      axis[a][static_cast<std::size_t>(c - lo[a])] = gap * gap;
    }
  double best = std::numeric_limits<double>::infinity();
  const double reachSq = reach * reach;
  for (int z = lo[2]; z <= hi[2]; ++z) {
    const double dz = axis[2][static_cast<std::size_t>(z - lo[2])];
    if (dz > reachSq || dz >= best) continue;
    const int bz = z >> kBlockBits, lz = z & (kBlockSide - 1);
    for (int by = lo[1] >> kBlockBits; by <= hi[1] >> kBlockBits; ++by) {
      const int ya = std::max(lo[1] - by * kBlockSide, 0);
      const int yb = std::min(hi[1] - by * kBlockSide, kBlockSide - 1);
      for (int bx = lo[0] >> kBlockBits; bx <= hi[0] >> kBlockBits; ++bx) {
        const int xa = std::max(lo[0] - bx * kBlockSide, 0);
        const int xb = std::min(hi[0] - bx * kBlockSide, kBlockSide - 1);
        std::uint64_t w = field.surface[static_cast<std::size_t>(g.blockIndex(bx, by, bz))]
                                       [static_cast<std::size_t>(lz)];
        if (w == 0) continue;
        w &= layerBits(xa, xb, ya, yb);
        while (w != 0) {
          const int bit = std::countr_zero(w);
          w &= w - 1;
          const int x = bx * kBlockSide + (bit & (kBlockSide - 1));
          const int y = by * kBlockSide + (bit >> kBlockBits);
          const double d = axis[0][static_cast<std::size_t>(x - lo[0])] +
                           axis[1][static_cast<std::size_t>(y - lo[1])] + dz;
          if (d < best) {
            best = d;
            if (best < stopBelow) return best;
          }
        }
      }
    }
  }
  return best;
}

}  // namespace manobra::world::detail
