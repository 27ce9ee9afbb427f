// The seed's variable types, their exact ranges and the strict VAL parser.
#include "manobra/mission/value.h"

#include <array>
#include <charconv>
#include <cmath>
#include <limits>
#include <system_error>

#include "numbers.h"

namespace manobra::mission {
namespace {

struct TypeInfo {
  VarType type;
  std::string_view name;
  bool integral;
  std::int64_t lo;  // integral types: inclusive range
  std::int64_t hi;
  long double min_magnitude;  // real types: smallest non-zero magnitude
  long double max_magnitude;
};

constexpr std::int64_t k32 = 2'147'483'648LL;

// The seed's table, row by row.
constexpr std::array<TypeInfo, 15> kTypes{{
    {VarType::Char, "char", true, -128, 127, 0, 0},
    {VarType::UnsignedChar, "unsigned char", true, 0, 255, 0, 0},
    {VarType::SignedChar, "signed char", true, -128, 127, 0, 0},
    {VarType::Int, "int", true, -32'768, 32'767, 0, 0},
    {VarType::UnsignedInt, "unsigned int", true, 0, 65'535, 0, 0},
    {VarType::SignedInt, "signed int", true, -32'768, 32'767, 0, 0},
    {VarType::ShortInt, "short int", true, -32'768, 32'767, 0, 0},
    {VarType::UnsignedShortInt, "unsigned short int", true, 0, 65'535, 0, 0},
    {VarType::SignedShortInt, "signed short int", true, -32'768, 32'767, 0, 0},
    {VarType::LongInt, "long int", true, -k32, k32 - 1, 0, 0},
    {VarType::SignedLongInt, "signed long int", true, -k32, k32 - 1, 0, 0},
    {VarType::UnsignedLongInt, "unsigned long int", true, 0, 4'294'967'295LL, 0, 0},
    {VarType::Float, "float", false, 0, 0, 3.4E-38L, 3.4E+38L},
    {VarType::Double, "double", false, 0, 0, 1.7E-308L, 1.7E+308L},
    // 3.4E+4932 lies beyond the 80-bit format's largest value (1.19E+4932): every finite one fits.
    {VarType::LongDouble, "long double", false, 0, 0, 3.4E-4932L,
     std::numeric_limits<long double>::max()},
}};

const TypeInfo& info(VarType type) {
  return kTypes[static_cast<std::size_t>(type)];
}

bool is_digit(char c) {
  return c >= '0' && c <= '9';
}

/// [+-]? digits
bool is_integer_text(std::string_view t) {
  std::size_t i = 0;
  if (i < t.size() && (t[i] == '+' || t[i] == '-')) ++i;
  if (i == t.size()) return false;
  for (; i < t.size(); ++i)
    if (!is_digit(t[i])) return false;
  return true;
}

/// [+-]? (digits [. digits?] | . digits) ([eE] [+-]? digits)?
bool is_decimal_text(std::string_view t) {
  std::size_t i = 0;
  if (i < t.size() && (t[i] == '+' || t[i] == '-')) ++i;
  std::size_t digits = 0;
  while (i < t.size() && is_digit(t[i])) ++i, ++digits;
  if (i < t.size() && t[i] == '.') {
    ++i;
    while (i < t.size() && is_digit(t[i])) ++i, ++digits;
  }
  if (digits == 0) return false;
  if (i < t.size() && (t[i] == 'e' || t[i] == 'E')) {
    ++i;
    if (i < t.size() && (t[i] == '+' || t[i] == '-')) ++i;
    std::size_t exp_digits = 0;
    while (i < t.size() && is_digit(t[i])) ++i, ++exp_digits;
    if (exp_digits == 0) return false;
  }
  return i == t.size();
}

std::string_view strip_plus(std::string_view t) {
  return !t.empty() && t[0] == '+' ? t.substr(1) : t;
}

long double narrow_to(VarType type, long double value);

/// In the type's own precision: the table's 3.4E-38 is a float's 3.3999999e-38, and a float
/// read from "3.4E-38" holds that.
bool real_fits(const TypeInfo& ti, long double v) {
  if (!std::isfinite(v)) return false;
  if (v == 0.0L) return true;
  const long double m = narrow_to(ti.type, std::fabs(v));
  return
         (m >= narrow_to(ti.type, ti.min_magnitude) && m <= narrow_to(ti.type, ti.max_magnitude));
}

}  // namespace

std::optional<VarType> parse_var_type(std::string_view text) {
  for (const auto& t : kTypes)
    if (t.name == text) return t.type;
  return std::nullopt;
}

std::string_view var_type_name(VarType type) {
  return info(type).name;
}

bool is_integral(VarType type) {
  return info(type).integral;
}

double to_double(const Scalar& s) {
  return std::visit([](auto v) { return static_cast<double>(v); }, s);
}

std::string scalar_to_string(const Scalar& s) {
  std::array<char, 64> buf{};
  const auto r =
      std::visit([&](auto v) { return std::to_chars(buf.data(), buf.data() + buf.size(), v); }, s);
  return std::string(buf.data(), r.ptr);
}

namespace {
long double narrow_to(VarType type, long double value) {
  return round_to_type(type, value);
}
}  // namespace

long double round_to_type(VarType type, long double value) {
  // Beyond the type's largest finite value (and its rounding margin) the nearest is infinity.
  const auto narrow = [&](auto zero) -> long double {
    using T = decltype(zero);
    constexpr long double kMax = std::numeric_limits<T>::max();
    if (std::isnan(value) || std::fabs(value) <= kMax) return static_cast<T>(value);
    const long double half_ulp = kMax * std::numeric_limits<T>::epsilon() / 4;
    return std::fabs(value) < kMax + half_ulp
               ? std::copysign(kMax, value)
               : std::copysign(std::numeric_limits<long double>::infinity(), value);
  };
  switch (type) {
    case VarType::Float:
      return narrow(0.0F);
    case VarType::Double:
      return narrow(0.0);
    default:
      return value;
  }
}

std::string format_value(VarType type, const Scalar& s) {
  const auto* r = std::get_if<long double>(&s);
  if (r == nullptr || (type != VarType::Float && type != VarType::Double))
    return scalar_to_string(s);
  std::array<char, 64> buf{};
  // Only a value the type holds exactly is written in the type's shortest form.
  const auto res = type == VarType::Float && static_cast<float>(*r) == *r
                       ? std::to_chars(buf.data(), buf.data() + buf.size(), static_cast<float>(*r))
                   : static_cast<double>(*r) == *r
                       ? std::to_chars(buf.data(), buf.data() + buf.size(), static_cast<double>(*r))
                       : std::to_chars(buf.data(), buf.data() + buf.size(), *r);
  return std::string(buf.data(), res.ptr);
}

namespace lang {

std::optional<long double> parse_decimal(std::string_view text) {
  if (!is_decimal_text(text)) return std::nullopt;
  const auto t = strip_plus(text);
  long double v = 0;
  const auto r = std::from_chars(t.data(), t.data() + t.size(), v);
  if (r.ptr != t.data() + t.size()) return std::nullopt;
  if (r.ec == std::errc::result_out_of_range) {
    // Overflow or underflow: report a magnitude the range checks refuse.
    const bool neg = t[0] == '-';
    const auto e = t.find_first_of("eE");
    const bool tiny = e != std::string_view::npos && t.substr(e + 1).starts_with('-');
    if (tiny)
      return neg ? -std::numeric_limits<long double>::denorm_min()
                 : std::numeric_limits<long double>::denorm_min();
    return neg ? -std::numeric_limits<long double>::infinity()
               : std::numeric_limits<long double>::infinity();
  }
  if (r.ec != std::errc{}) return std::nullopt;
  return v;
}

std::optional<std::int64_t> parse_integer(std::string_view text) {
  if (!is_integer_text(text)) return std::nullopt;
  const auto t = strip_plus(text);
  std::int64_t v = 0;
  const auto r = std::from_chars(t.data(), t.data() + t.size(), v);
  if (r.ec != std::errc{} || r.ptr != t.data() + t.size()) return std::nullopt;
  return v;
}

SecondsError parse_seconds(std::string_view text, std::int64_t& micros) {
  std::size_t i = 0;
  std::int64_t whole = 0, frac = 0;
  int frac_digits = 0;
  bool any = false;
  for (; i < text.size() && is_digit(text[i]); ++i, any = true) {
    whole = whole * 10 + (text[i] - '0');
    if (whole > kMaxSeconds) {
      while (i < text.size() && is_digit(text[i])) ++i;
      return i == text.size() || text[i] == '.' ? SecondsError::TooLarge : SecondsError::Malformed;
    }
  }
  if (i < text.size() && text[i] == '.') {
    for (++i; i < text.size() && is_digit(text[i]); ++i, any = true) {
      if (++frac_digits <= 6)
        frac = frac * 10 + (text[i] - '0');
      else if (text[i] != '0')
        return SecondsError::TooFine;
    }
  }
  if (!any || i != text.size()) {
    if (!text.empty() && text[0] == '-' && parse_decimal(text)) return SecondsError::NotPositive;
    return SecondsError::Malformed;
  }
  for (int k = std::min(frac_digits, 6); k < 6; ++k) frac *= 10;
  micros = whole * 1'000'000 + frac;
  if (micros == 0) return SecondsError::NotPositive;
  if (micros > kMaxSeconds * 1'000'000) return SecondsError::TooLarge;
  return SecondsError::None;
}

}  // namespace lang

namespace {

using lang::parse_decimal;

/// A decimal text read once, in the type's own precision (a float read through a long double
/// could be rounded twice). `wide` is the same text read as a long double.
long double read_in_type(VarType type, std::string_view text, long double wide) {
  const auto t = strip_plus(text);
  const auto read = [&](auto v) -> long double {
    const auto r = std::from_chars(t.data(), t.data() + t.size(), v);
    return r.ec == std::errc{} && r.ptr == t.data() + t.size() ? v : round_to_type(type, wide);
  };
  switch (type) {
    case VarType::Float:
      return read(0.0F);
    case VarType::Double:
      return read(0.0);
    default:
      return wide;
  }
}

}  // namespace

ParsedValue parse_value(VarType type, std::string_view text) {
  const TypeInfo& ti = info(type);
  ParsedValue out;
  if (ti.integral) {
    if (!is_integer_text(text)) {
      out.error = ValueError::Malformed;
      return out;
    }
    const auto t = strip_plus(text);
    std::int64_t v = 0;
    const auto r = std::from_chars(t.data(), t.data() + t.size(), v);
    if (r.ec == std::errc::result_out_of_range ||
        (r.ec == std::errc{} && (v < ti.lo || v > ti.hi))) {
      out.error = ValueError::OutOfRange;
      return out;
    }
    if (r.ec != std::errc{} || r.ptr != t.data() + t.size()) {
      out.error = ValueError::Malformed;
      return out;
    }
    out.value = v;
    return out;
  }
  const auto v = parse_decimal(text);
  if (!v) {
    out.error = ValueError::Malformed;
    return out;
  }
  if (!real_fits(ti, *v)) {
    out.error = ValueError::OutOfRange;
    return out;
  }
  out.value = read_in_type(type, text, *v);
  return out;
}

std::optional<Scalar> fit_to_type(VarType type, const Scalar& value) {
  const TypeInfo& ti = info(type);
  if (ti.integral) {
    if (const auto* i = std::get_if<std::int64_t>(&value))
      return (*i >= ti.lo && *i <= ti.hi) ? std::optional<Scalar>(*i) : std::nullopt;
    const long double r = std::get<long double>(value);
    if (!std::isfinite(r) || std::trunc(r) != r) return std::nullopt;
    if (r < static_cast<long double>(ti.lo) || r > static_cast<long double>(ti.hi))
      return std::nullopt;
    return Scalar(static_cast<std::int64_t>(r));
  }
  const long double r = std::visit([](auto v) { return static_cast<long double>(v); }, value);
  return real_fits(ti, r) ? std::optional<Scalar>(round_to_type(type, r)) : std::nullopt;
}

}  // namespace manobra::mission
