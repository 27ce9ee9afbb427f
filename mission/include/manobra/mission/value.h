// The seed's variable types and their exact ranges (int is 16-bit, long int 32-bit).
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <variant>

namespace manobra::mission {

enum class VarType {
  Char,
  UnsignedChar,
  SignedChar,
  Int,
  UnsignedInt,
  SignedInt,
  ShortInt,
  UnsignedShortInt,
  SignedShortInt,
  LongInt,
  SignedLongInt,
  UnsignedLongInt,
  Float,
  Double,
  LongDouble,
};

/// Spelled as in the seed's table ("unsigned short int"); nullopt for anything else.
std::optional<VarType> parse_var_type(std::string_view text);
std::string_view var_type_name(VarType type);
bool is_integral(VarType type);

/// A value of a variable: integers exactly, reals as long double. A variable's value is always
/// one its declared type can hold: a float variable's long double is a float's value (rounded
/// to nearest, as C's assignment rounds), a double's a double's.
using Scalar = std::variant<std::int64_t, long double>;

double to_double(const Scalar& s);
/// The shortest text that reads back the same long double (or integer).
std::string scalar_to_string(const Scalar& s);
/// The shortest text that reads back the same value of the type: a float holding 0.1f is "0.1",
/// not the long double's "0.100000001490116119".
std::string format_value(VarType type, const Scalar& s);

enum class ValueError {
  Malformed,   ///< not a number of the type's kind, or trailing characters
  OutOfRange,  ///< outside the seed's range for the type
};

struct ParsedValue {
  std::optional<Scalar> value;  ///< set on success
  ValueError error = ValueError::Malformed;
};

/// Strict parse of a VAL text for a type (no surrounding blanks, no trailing junk).
ParsedValue parse_value(VarType type, std::string_view text);

/// The value as the type holds it, or nullopt when it is out of the type's range (integers
/// exactly; reals by magnitude, 0 allowed, then rounded to the type's precision). An integral
/// type given a real value fits only if the real is integral and in range: integers never wrap.
std::optional<Scalar> fit_to_type(VarType type, const Scalar& value);

/// A real rounded to the precision of a real type (float, double; long double unchanged).
/// Integral types: unchanged.
long double round_to_type(VarType type, long double value);

}  // namespace manobra::mission
