#include "test_maps.h"

#include <algorithm>

namespace manobra::world::test {

std::filesystem::path source_dir() {
  return MANOBRA_SOURCE_DIR;
}
std::filesystem::path shared_maps_dir() {
  return source_dir() / ".." / "shared" / "maps";
}

std::vector<std::filesystem::path> shipped_maps() {
  std::vector<std::filesystem::path> out;
  for (const auto& e : std::filesystem::directory_iterator(source_dir() / "maps"))
    if (e.path().extension() == ".bt") out.push_back(e.path());
  std::sort(out.begin(), out.end());
  return out;
}

std::vector<std::string> shared_map_names() {
  return {"geb079", "mbzirc_challenge3", "manufacturing", "maze", "pipes"};
}

Map room_map(double resolution) {
  Map map(resolution);
  map.set_box(Aabb{Point(0, 0, 0), Point(6, 4, 3)}, Occupancy::Occupied);
  map.set_box(Aabb{Point(0.2, 0.2, 0.2), Point(5.8, 3.8, 2.8)}, Occupancy::Free);
  map.set_box(Aabb{Point(2.8, 1.8, 0.2), Point(3.2, 2.2, 2.8)}, Occupancy::Occupied);  // pillar
  map.prune();
  return map;
}

Map blocks_map(double resolution) {
  Map map(resolution);
  map.set_box(Aabb{Point(0.6, 0.6, 0.0), Point(0.8, 0.8, 1.2)}, Occupancy::Occupied);
  map.set_box(Aabb{Point(0.0, 1.2, 0.4), Point(0.4, 1.6, 0.6)}, Occupancy::Occupied);
  map.set_box(Aabb{Point(1.2, 0.0, 0.8), Point(1.6, 0.6, 1.2)}, Occupancy::Occupied);
  map.prune();
  return map;
}

Vehicle sphere(double r, UnknownSpace unknown) {
  Vehicle v = Vehicle::defaults(VehicleKind::Multirotor);
  v.shape = Shape::sphere(r);
  v.safety_margin = 0.0;
  v.unknown = unknown;
  return v;
}

}  // namespace manobra::world::test
