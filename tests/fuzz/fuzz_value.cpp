// Fuzz target: the VAR value parser (parse_value, fit_to_type, parse_var_type) and the strict
// number texts under it (decimals, integers, TIME seconds). The first byte picks the type, the
// rest is the VAL text. Properties: a parsed value fits its type and prints back (in the long
// double's and in its type's shortest form) to a text that parses to the same value; another
// type holds it rounded to its precision or refuses it; a type name parses back to its type.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>
#include <variant>

#include "fuzz_check.h"
#include "manobra/mission/value.h"
#include "numbers.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace manobra::mission;
  if (size == 0) return 0;
  const auto type = static_cast<VarType>(data[0] % 15);
  const std::string_view text(reinterpret_cast<const char*>(data + 1), size - 1);

  FUZZ_CHECK(parse_var_type(var_type_name(type)) == type);
  if (const auto t = parse_var_type(text)) FUZZ_CHECK(var_type_name(*t) == text);

  const ParsedValue v = parse_value(type, text);
  if (v.value) {
    FUZZ_CHECK(std::holds_alternative<std::int64_t>(*v.value) == is_integral(type));
    const auto fitted = fit_to_type(type, *v.value);
    FUZZ_CHECK(fitted && *fitted == *v.value);
    const std::string printed = scalar_to_string(*v.value);
    const ParsedValue again = parse_value(type, printed);
    FUZZ_CHECK(again.value && *again.value == *v.value);
    FUZZ_CHECK(std::isfinite(to_double(*v.value)) || type == VarType::LongDouble);
    // The value in its type's shortest form reads back the same.
    const ParsedValue typed = parse_value(type, format_value(type, *v.value));
    FUZZ_CHECK(typed.value && *typed.value == *v.value);
    // Every other type either takes the value, rounded to its own precision, or refuses it.
    const long double wide =
        std::visit([](auto x) { return static_cast<long double>(x); }, *v.value);
    for (int k = 0; k < 15; ++k) {
      const auto other = static_cast<VarType>(k);
      if (const auto f = fit_to_type(other, *v.value)) {
        FUZZ_CHECK(std::holds_alternative<std::int64_t>(*f) == is_integral(other));
        if (is_integral(other))
          FUZZ_CHECK(to_double(*f) == to_double(*v.value));
        else
          FUZZ_CHECK(std::get<long double>(*f) == round_to_type(other, wide));
      }
    }
  }

  if (const auto d = lang::parse_decimal(text)) FUZZ_CHECK(!std::isnan(*d));
  if (const auto i = lang::parse_integer(text)) {
    FUZZ_CHECK(lang::parse_integer(scalar_to_string(Scalar{*i})) == i);
  }
  std::int64_t micros = -1;
  if (lang::parse_seconds(text, micros) == lang::SecondsError::None) {
    FUZZ_CHECK(micros > 0 && micros <= lang::kMaxSeconds * 1'000'000);
  }
  return 0;
}
