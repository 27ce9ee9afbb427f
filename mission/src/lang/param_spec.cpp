// The ParamSpec builders of registry.h. Apart from registry.cpp, so that a plugin that only
// registers entries does not link them.
#include <array>
#include <charconv>
#include <cstdio>

#include "manobra/mission/registry.h"

namespace manobra::mission {

ParamBuilder ParamBuilder::required() const {
  ParamBuilder b = *this;
  b.spec_.required = true;
  return b;
}

ParamBuilder ParamBuilder::with_default(std::string text) const {
  ParamBuilder b = *this;
  b.spec_.default_value = std::move(text);
  return b;
}

ParamBuilder ParamBuilder::with_range(std::optional<double> min, std::optional<double> max) const {
  ParamBuilder b = *this;
  b.spec_.min = min;
  b.spec_.max = max;
  return b;
}

ParamBuilder ParamBuilder::fits_variable_of(std::string var_param) const {
  ParamBuilder b = *this;
  b.spec_.fits_variable_of = std::move(var_param);
  return b;
}

namespace param {
namespace {

ParamSpec spec(std::string name, ParamType type, std::string unit, std::string description) {
  ParamSpec p;
  p.name = std::move(name);
  p.type = type;
  p.unit = std::move(unit);
  p.description = std::move(description);
  return p;
}

/// The shortest text that reads back as `v` (std::to_chars for double is compiled into
/// libstdc++; no inline table of it ends up in this object).
std::string shortest_text(double v) {
  std::array<char, 64> buf{};
  const auto [end, ec] = std::to_chars(buf.data(), buf.data() + buf.size(), v);
  return std::string(buf.data(), ec == std::errc() ? end : buf.data());
}

/// Decimal text of `v`. Not std::to_string nor the integer std::to_chars: their inline digit
/// table is an STB_GNU_UNIQUE symbol, which makes a plugin linking this object unloadable.
std::string integer_text(std::int64_t v) {
  std::array<char, 24> buf{};
  const int n = std::snprintf(buf.data(), buf.size(), "%lld", static_cast<long long>(v));
  return std::string(buf.data(), n > 0 ? static_cast<std::size_t>(n) : 0);
}

}  // namespace

ParamBuilder number(std::string name, std::string unit, std::optional<double> default_value,
                    std::string description, std::optional<double> min, std::optional<double> max) {
  ParamSpec p = spec(std::move(name), ParamType::Number, std::move(unit), std::move(description));
  if (default_value) p.default_value = shortest_text(*default_value);
  p.min = min;
  p.max = max;
  return ParamBuilder(std::move(p));
}

ParamBuilder integer(std::string name, std::string unit, std::optional<std::int64_t> default_value,
                     std::string description, std::optional<double> min,
                     std::optional<double> max) {
  ParamSpec p = spec(std::move(name), ParamType::Integer, std::move(unit), std::move(description));
  if (default_value) p.default_value = integer_text(*default_value);
  p.min = min;
  p.max = max;
  return ParamBuilder(std::move(p));
}

ParamBuilder text(std::string name, std::optional<std::string> default_value,
                  std::string description) {
  ParamSpec p = spec(std::move(name), ParamType::Text, "", std::move(description));
  p.default_value = std::move(default_value);
  return ParamBuilder(std::move(p));
}

ParamBuilder boolean(std::string name, std::optional<bool> default_value, std::string description) {
  ParamSpec p = spec(std::move(name), ParamType::Bool, "", std::move(description));
  if (default_value) p.default_value = *default_value ? "1" : "0";
  return ParamBuilder(std::move(p));
}

ParamBuilder var_name(std::string name, std::string description) {
  return ParamBuilder(spec(std::move(name), ParamType::VarName, "", std::move(description)));
}

ParamBuilder choice(std::string name, std::vector<std::string> choices,
                    std::optional<std::string> default_value, std::string description) {
  ParamSpec p = spec(std::move(name), ParamType::Choice, "", std::move(description));
  p.choices = std::move(choices);
  p.default_value = std::move(default_value);
  return ParamBuilder(std::move(p));
}

}  // namespace param

}  // namespace manobra::mission
