#include "manobra/world/leaves.h"

#include <algorithm>

#include "detail/map_impl.h"

namespace manobra::world {

std::vector<Cube> occupied_cubes(const Map& map, unsigned depth) {
  const auto& t = *detail::map_impl(map).tree;
  const unsigned d = std::clamp(depth, 1u, t.getTreeDepth());
  std::vector<Cube> out;
  for (auto it = t.begin_leafs(d), end = t.end_leafs(); it != end; ++it)
    if (t.isNodeOccupied(*it))
      out.push_back({Point(it.getX(), it.getY(), it.getZ()), it.getSize()});
  return out;
}

}  // namespace manobra::world
