// Fuzz target: the vehicle spec reader (YAML). A vehicle read has finite, non-negative limits
// and a shape whose collision radii make sense; an error has a position and a message.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "fuzz_check.h"
#include "manobra/world/vehicle.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace manobra::world;
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  const auto v = parseVehicle(text, "fuzz.yaml");
  if (!v) {
    FUZZ_CHECK(v.error().line >= 0 && v.error().column >= 0 && !v.error().message.empty());
    FUZZ_CHECK(!v.error().text().empty());
    return 0;
  }
  for (const double x : {v->maxSpeed, v->climbRate, v->diveRate, v->minTurnRadius, v->safetyMargin,
                         v->shape.radius, v->shape.length}) {
    FUZZ_CHECK(std::isfinite(x) && x >= 0);
  }
  FUZZ_CHECK(v->maxSpeed > 0);
  FUZZ_CHECK(v->shape.size.allFinite() && (v->shape.size.array() >= 0).all());
  const Shape c = v->collisionShape();
  FUZZ_CHECK(std::isfinite(c.boundingRadius()) && c.boundingRadius() > 0);
  FUZZ_CHECK(c.inscribedRadius() >= 0 && c.inscribedRadius() <= c.boundingRadius());
  FUZZ_CHECK(!toString(v->kind).empty() && !toString(v->shape.type).empty());
  return 0;
}
