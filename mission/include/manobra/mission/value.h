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

/// A value of a variable: integers exactly, reals as long double.
using Scalar = std::variant<std::int64_t, long double>;

double to_double(const Scalar& s);
std::string scalar_to_string(const Scalar& s);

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

/// Whether a value fits the type's range (integers exactly; reals by magnitude, 0 allowed).
/// An integral type given a real value fits only if the real is integral and in range.
std::optional<Scalar> fit_to_type(VarType type, const Scalar& value);

}  // namespace manobra::mission
