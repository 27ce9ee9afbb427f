// Fuzz target: the named-points sidecar reader (maps/*.points.json), and the other texts a run's
// binding reads (--event and --start). Every point, pose and event read is finite (event times
// >= 0); every sidecar error names the file.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>

#include "fuzz_check.h"
#include "manobra/planning/binding.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace manobra::planning;
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  const auto r = parse_points(text, "fuzz.points.json");
  if (!r) {
    FUZZ_CHECK(r.error().starts_with("fuzz.points.json: "));
  } else {
    for (const auto& [name, p] : *r) FUZZ_CHECK(p.allFinite());
  }
  if (size > 512) return 0;  // command-line texts are short
  const std::string arg(text);
  if (const auto pose = parse_pose(arg)) {
    FUZZ_CHECK(pose->position.allFinite() && std::isfinite(pose->yaw));
  }
  if (const auto e = parse_event(arg)) {
    FUZZ_CHECK(e->t >= 0 && e->obstacle.center.allFinite() && e->obstacle.size.allFinite());
  }
  return 0;
}
