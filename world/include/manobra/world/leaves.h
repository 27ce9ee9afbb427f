// The occupied leaves of a map's octree, at its finest depth or coarser: what a viewer draws.
#pragma once

#include <vector>

#include "manobra/world/map.h"

namespace manobra::world {

/// One cube of the octree: its centre and edge length in metres.
struct Cube {
  Point centre = Point::Zero();
  double size = 0.0;
};

/// The occupied leaves of `map`, in the tree's order, no deeper than `depth` (clamped to 1 and
/// the tree's depth): at a coarser depth one cube stands for the 8^k finer ones under it, and
/// is occupied when any of them is (OctoMap keeps the maximum in inner nodes).
std::vector<Cube> occupied_cubes(const Map& map, unsigned depth);

}  // namespace manobra::world
