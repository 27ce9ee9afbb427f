#include "test_maps.h"

#include <algorithm>

namespace manobra::world::test {

std::filesystem::path sourceDir() {
  return MANOBRA_SOURCE_DIR;
}
std::filesystem::path sharedMapsDir() {
  return sourceDir() / ".." / "shared" / "maps";
}

std::vector<std::filesystem::path> shippedMaps() {
  std::vector<std::filesystem::path> out;
  for (const auto& e : std::filesystem::directory_iterator(sourceDir() / "maps"))
    if (e.path().extension() == ".bt") out.push_back(e.path());
  std::sort(out.begin(), out.end());
  return out;
}

std::vector<std::string> sharedMapNames() {
  return {"geb079", "mbzirc_challenge3", "manufacturing", "maze", "pipes"};
}

Map roomMap(double resolution) {
  Map map(resolution);
  map.setBox(Aabb{Point(0, 0, 0), Point(6, 4, 3)}, Occupancy::occupied);
  map.setBox(Aabb{Point(0.2, 0.2, 0.2), Point(5.8, 3.8, 2.8)}, Occupancy::free);
  map.setBox(Aabb{Point(2.8, 1.8, 0.2), Point(3.2, 2.2, 2.8)}, Occupancy::occupied);  // pillar
  map.prune();
  return map;
}

}  // namespace manobra::world::test
