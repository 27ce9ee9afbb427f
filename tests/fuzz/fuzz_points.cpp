// Fuzz target: the named-points sidecar reader (maps/*.points.json). Every point read is
// finite; every error names the file.
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "fuzz_check.h"
#include "manobra/planning/binding.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  const auto r = manobra::planning::parse_points(text, "fuzz.points.json");
  if (!r) {
    FUZZ_CHECK(r.error().starts_with("fuzz.points.json: "));
    return 0;
  }
  for (const auto& [name, p] : *r) FUZZ_CHECK(p.allFinite());
  return 0;
}
