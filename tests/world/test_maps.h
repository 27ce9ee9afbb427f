// Where the tests find maps: shipped ones in maps/, real ones in ../shared/maps (optional).
#pragma once

#include <manobra/world/map.h>
#include <manobra/world/vehicle.h>

#include <filesystem>
#include <string>
#include <vector>

namespace manobra::world::test {

std::filesystem::path source_dir();
std::filesystem::path shared_maps_dir();
/// maps/*.bt shipped with the repository, sorted.
std::vector<std::filesystem::path> shipped_maps();
/// The real maps listed in ../shared/maps/SOURCES.md.
std::vector<std::string> shared_map_names();
/// A small map built in code: a 6 x 4 x 3 m room with a pillar, free inside, walls occupied.
Map room_map(double resolution = 0.1);
/// Three blocks in unobserved space over 1.6 x 1.6 x 1.2 m (a pillar, a slab, a bar), at any
/// resolution that divides 0.2 m: small enough to build at 5 mm.
Map blocks_map(double resolution);
/// A multirotor that is a sphere of radius `r` with no safety margin.
Vehicle sphere(double r, UnknownSpace unknown = UnknownSpace::Occupied);

}  // namespace manobra::world::test
