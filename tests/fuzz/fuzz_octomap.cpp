// Fuzz target: the OctoMap loader (.bt binary and .ot full files, from bytes in memory; a file
// on disk goes through the same reader after one read). Every loaded map is queried (stats,
// bounds, occupancy, a short ray) and written back in both formats; the written bytes must load
// again and write back to the very same bytes.
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>

#include "fuzz_check.h"
#include "manobra/world/map.h"

namespace {

using manobra::world::Map;
using manobra::world::MapFormat;

void round_trip(const Map& map, MapFormat format) {
  const std::string bytes = map.to_bytes(format);
  auto again = Map::from_bytes(bytes, "round_trip");
  if (!again) std::fprintf(stderr, "%s\n", again.error().text().c_str());
  FUZZ_CHECK(again.has_value());
  FUZZ_CHECK(again->to_bytes(format) == bytes);
  const auto a = map.stats(), b = again->stats();
  FUZZ_CHECK(a.occupied_leaves == b.occupied_leaves && a.free_leaves == b.free_leaves);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace manobra::world;
  const std::string_view bytes(reinterpret_cast<const char*>(data), size);
  auto map = Map::from_bytes(bytes, "fuzz.bt");
  if (!map) {
    FUZZ_CHECK(map.error().file == "fuzz.bt" && !map.error().message.empty());
    return 0;
  }
  const MapStats s = map->stats();
  FUZZ_CHECK(s.resolution > 0 && s.unknown_voxels <= s.total_voxels);
  const Aabb box = map->bounds();
  if (!box.empty()) {
    FUZZ_CHECK(box.min.allFinite() && box.max.allFinite());
    (void)map->occupancy(box.center());
    (void)map->occupancy(box.min);
    const RayHit hit =
        map->cast_ray(box.min, box.max - box.min, 20 * s.resolution, UnknownSpace::Free);
    FUZZ_CHECK(hit.distance >= 0 && hit.point.allFinite());
  }
  round_trip(*map, MapFormat::Binary);
  round_trip(*map, MapFormat::Full);
  return 0;
}
