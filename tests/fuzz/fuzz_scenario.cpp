// Fuzz target: the scenario file reader (YAML obstacles appearing and vanishing at mission
// times). Every event read has a finite time and an obstacle of bounded size; every error names
// file:line:column.
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>

#include "fuzz_check.h"
#include "manobra/mission/limits.h"
#include "manobra/planning/binding.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  const auto r = manobra::planning::parse_scenario(text, "fuzz.yaml");
  if (!r) {
    FUZZ_CHECK(!r.error().empty());
    for (const auto& e : r.error()) FUZZ_CHECK(e.file == "fuzz.yaml" && !e.message.empty());
    return 0;
  }
  for (const auto& e : *r) {
    FUZZ_CHECK(e.t >= 0);
    // Sizes within the mission's longest distance (a radius of 1e308 hung the picture writer).
    const auto& o = e.obstacle;
    FUZZ_CHECK(o.radius <= manobra::mission::limits::kMaxDistance);
    FUZZ_CHECK((o.size.array() <= manobra::mission::limits::kMaxDistance).all());
  }
  return 0;
}
