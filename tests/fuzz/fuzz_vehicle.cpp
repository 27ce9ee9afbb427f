// Fuzz target: the vehicle spec reader (YAML). A vehicle read has finite, non-negative limits
// (speed and rates positive) and a shape whose collision radii make sense; an error has a position
// and a message.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "fuzz_check.h"
#include "manobra/world/vehicle.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace manobra::world;
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  const auto v = parse_vehicle(text, "fuzz.yaml");
  if (!v) {
    FUZZ_CHECK(!v.error().empty());
    for (const auto& e : v.error()) {
      FUZZ_CHECK(e.file == "fuzz.yaml" && e.line >= 0 && e.column >= 0 && !e.message.empty());
      FUZZ_CHECK(!manobra::support::format_error(e).empty());
    }
    return 0;
  }
  for (const double x : {v->max_speed, v->climb_rate, v->dive_rate, v->min_turn_radius,
                         v->safety_margin, v->shape.radius, v->shape.length}) {
    FUZZ_CHECK(std::isfinite(x) && x >= 0);
  }
  FUZZ_CHECK(v->max_speed > 0 && v->climb_rate > 0 && v->dive_rate > 0);
  FUZZ_CHECK(v->shape.size.allFinite() && (v->shape.size.array() >= 0).all());
  const Shape c = v->collision_shape();
  FUZZ_CHECK(std::isfinite(c.bounding_radius()) && c.bounding_radius() > 0);
  FUZZ_CHECK(c.inscribed_radius() >= 0 && c.inscribed_radius() <= c.bounding_radius());
  FUZZ_CHECK(!to_string(v->kind).empty() && !to_string(v->shape.type).empty());
  return 0;
}
