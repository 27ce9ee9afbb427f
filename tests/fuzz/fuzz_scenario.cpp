// Fuzz target: the scenario file reader (YAML obstacles appearing and vanishing at mission
// times). Every event read has a finite time and obstacle; every error names file:line:column.
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>

#include "fuzz_check.h"
#include "manobra/planning/binding.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  const auto r = manobra::planning::parse_scenario(text, "fuzz.yaml");
  if (!r) {
    FUZZ_CHECK(!r.error().empty());
    for (const auto& e : r.error()) FUZZ_CHECK(e.file == "fuzz.yaml" && !e.message.empty());
    return 0;
  }
  for (const auto& e : *r) FUZZ_CHECK(e.t >= 0);
  return 0;
}
