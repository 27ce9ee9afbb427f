// Internal: strict number texts shared by values, parameters and the TIME attribute.
#pragma once

#include <cstdint>
#include <optional>
#include <string_view>

namespace manobra::mission::lang {

/// [+-]? (digits [. digits?] | . digits) ([eE] [+-]? digits)?; no blanks, no inf/nan. Overflow
/// gives an infinity, underflow the smallest positive value (both refused by range checks).
std::optional<long double> parse_decimal(std::string_view text);

/// [+-]? digits, fitting an int64.
std::optional<std::int64_t> parse_integer(std::string_view text);

enum class SecondsError { None, Malformed, NotPositive, TooFine, TooLarge };

/// A positive decimal number of seconds (digits [. digits]) in whole microseconds: at most six
/// decimals, at most kMaxSeconds.
SecondsError parse_seconds(std::string_view text, std::int64_t& micros);
constexpr std::int64_t kMaxSeconds = 1'000'000'000;

}  // namespace manobra::mission::lang
