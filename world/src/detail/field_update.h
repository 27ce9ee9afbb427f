// Local recomputation of the distance field (template body of update_field).
#pragma once

#include <algorithm>

#include "detail/snapshot.h"

namespace manobra::world::detail {

template <class Occ>
std::shared_ptr<const Field> update_field(const Grid& g, const Field& field, Eigen::Vector3i lo,
                                          Eigen::Vector3i hi, int clamp_units,
                                          const Occ& occupied) {
  auto out = std::make_shared<Field>(field);
  const int reach = clamp_units / kUnitsPerCell + 2;  // cells that can influence a cell in the box
  lo = lo.cwiseMax(0);
  hi = hi.cwiseMin(g.n - Eigen::Vector3i::Ones());
  if ((lo.array() > hi.array()).any()) return out;
  const Eigen::Vector3i wlo = (lo.array() - reach).max(0);
  const Eigen::Vector3i whi = (hi.array() + reach).min(g.n.array() - 1);
  const Eigen::Vector3i wn = whi - wlo + Eigen::Vector3i::Ones();
  const Squared inf = squared_cap(clamp_units);
  std::vector<Squared> d(static_cast<std::size_t>(wn.x()) * wn.y() * wn.z());
  std::size_t i = 0;
  for (int z = wlo.z(); z <= whi.z(); ++z)
    for (int y = wlo.y(); y <= whi.y(); ++y)
      for (int x = wlo.x(); x <= whi.x(); ++x) d[i++] = occupied(x, y, z) ? 0 : inf;
  distance_transform(d, wn, inf);
  for (int bz = lo.z() >> kBlockBits; bz <= hi.z() >> kBlockBits; ++bz)
    for (int by = lo.y() >> kBlockBits; by <= hi.y() >> kBlockBits; ++by)
      for (int bx = lo.x() >> kBlockBits; bx <= hi.x() >> kBlockBits; ++bx) {
        const auto bi = static_cast<std::size_t>(g.block_index(bx, by, bz));
        auto block = std::make_shared<Block>(*out->blocks[bi]);
        for (int z = std::max(lo.z(), bz * kBlockSide);
             z <= std::min(hi.z(), bz * kBlockSide + kBlockSide - 1); ++z)
          for (int y = std::max(lo.y(), by * kBlockSide);
               y <= std::min(hi.y(), by * kBlockSide + kBlockSide - 1); ++y)
            for (int x = std::max(lo.x(), bx * kBlockSide);
                 x <= std::min(hi.x(), bx * kBlockSide + kBlockSide - 1); ++x) {
              const std::size_t w =
                  static_cast<std::size_t>(x - wlo.x()) +
                  static_cast<std::size_t>(wn.x()) *
                      (static_cast<std::size_t>(y - wlo.y()) +
                       static_cast<std::size_t>(wn.y()) * static_cast<std::size_t>(z - wlo.z()));
              (*block)[static_cast<std::size_t>(Grid::cell_in_block(x, y, z))] =
                  quantize(d[w], clamp_units);
            }
        out->data[bi] = block->data();
        out->set_low(bi, *block);
        out->blocks[bi] = std::move(block);
      }
  return out;
}

}  // namespace manobra::world::detail
