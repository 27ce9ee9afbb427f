// The seed's 15 types, their ranges exactly, and the strict VAL parser.
#include "manobra/mission/value.h"

#include <gtest/gtest.h>

#include <limits>

namespace manobra::mission {
namespace {

struct IntRow {
  const char* name;
  std::int64_t lo, hi;
};

constexpr IntRow kIntegral[] = {
    {"char", -128, 127},
    {"unsigned char", 0, 255},
    {"signed char", -128, 127},
    {"int", -32768, 32767},
    {"unsigned int", 0, 65535},
    {"signed int", -32768, 32767},
    {"short int", -32768, 32767},
    {"unsigned short int", 0, 65535},
    {"signed short int", -32768, 32767},
    {"long int", -2147483648LL, 2147483647LL},
    {"signed long int", -2147483648LL, 2147483647LL},
    {"unsigned long int", 0, 4294967295LL},
};

TEST(Value, TypeNamesRoundTripAllFifteen) {
  const char* names[] = {"char",
                         "unsigned char",
                         "signed char",
                         "int",
                         "unsigned int",
                         "signed int",
                         "short int",
                         "unsigned short int",
                         "signed short int",
                         "long int",
                         "signed long int",
                         "unsigned long int",
                         "float",
                         "double",
                         "long double"};
  for (const char* n : names) {
    const auto t = parse_var_type(n);
    ASSERT_TRUE(t) << n;
    EXPECT_EQ(var_type_name(*t), n);
  }
  EXPECT_FALSE(parse_var_type("integer"));
  EXPECT_FALSE(parse_var_type("Int"));
  EXPECT_FALSE(parse_var_type("unsigned  int"));
  EXPECT_FALSE(parse_var_type(" int"));
  EXPECT_FALSE(parse_var_type("long long int"));
}

TEST(Value, IntegralRangesAreTheSeedsExactly) {
  for (const auto& row : kIntegral) {
    const auto t = *parse_var_type(row.name);
    EXPECT_TRUE(is_integral(t));
    const auto lo = parse_value(t, std::to_string(row.lo));
    const auto hi = parse_value(t, std::to_string(row.hi));
    ASSERT_TRUE(lo.value) << row.name;
    ASSERT_TRUE(hi.value) << row.name;
    EXPECT_EQ(std::get<std::int64_t>(*lo.value), row.lo);
    EXPECT_EQ(std::get<std::int64_t>(*hi.value), row.hi);
    const auto below = parse_value(t, std::to_string(row.lo - 1));
    const auto above = parse_value(t, std::to_string(row.hi + 1));
    EXPECT_FALSE(below.value) << row.name;
    EXPECT_EQ(below.error, ValueError::OutOfRange) << row.name;
    EXPECT_FALSE(above.value) << row.name;
    EXPECT_EQ(above.error, ValueError::OutOfRange) << row.name;
  }
}

TEST(Value, IntegralParseIsStrict) {
  for (const char* bad : {"", " 1", "1 ", "1.0", "1e3", "0x10", "--1", "+", "-", "1a", "１"}) {
    const auto v = parse_value(VarType::Int, bad);
    EXPECT_FALSE(v.value) << bad;
    EXPECT_EQ(v.error, ValueError::Malformed) << bad;
  }
  EXPECT_EQ(std::get<std::int64_t>(*parse_value(VarType::Int, "-3").value), -3);
  EXPECT_EQ(std::get<std::int64_t>(*parse_value(VarType::Int, "+7").value), 7);
  EXPECT_EQ(std::get<std::int64_t>(*parse_value(VarType::Int, "007").value), 7);
  EXPECT_EQ(parse_value(VarType::LongInt, "99999999999999999999999").error, ValueError::OutOfRange);
}

TEST(Value, RealRangesByMagnitudeWithZero) {
  EXPECT_TRUE(parse_value(VarType::Float, "0").value);
  EXPECT_TRUE(parse_value(VarType::Float, "-0.0").value);
  EXPECT_TRUE(parse_value(VarType::Float, "3.4E+38").value);
  EXPECT_TRUE(parse_value(VarType::Float, "-3.4E+38").value);
  EXPECT_TRUE(parse_value(VarType::Float, "3.4E-38").value);
  EXPECT_EQ(parse_value(VarType::Float, "3.5E+38").error, ValueError::OutOfRange);
  EXPECT_EQ(parse_value(VarType::Float, "3.3E-38").error, ValueError::OutOfRange);
  EXPECT_EQ(parse_value(VarType::Float, "-1e-39").error, ValueError::OutOfRange);
  EXPECT_TRUE(parse_value(VarType::Double, "1.7E+308").value);
  EXPECT_TRUE(parse_value(VarType::Double, "1.7E-308").value);
  EXPECT_EQ(parse_value(VarType::Double, "1.8E+308").error, ValueError::OutOfRange);
  EXPECT_EQ(parse_value(VarType::Double, "1.6E-308").error, ValueError::OutOfRange);
  EXPECT_TRUE(parse_value(VarType::LongDouble, "3.4E-4932").value);
  EXPECT_TRUE(parse_value(VarType::LongDouble, "1E+4000").value);
  EXPECT_EQ(parse_value(VarType::LongDouble, "3.3E-4932").error, ValueError::OutOfRange);
  EXPECT_EQ(parse_value(VarType::LongDouble, "1E+5000").error, ValueError::OutOfRange);
  EXPECT_EQ(parse_value(VarType::LongDouble, "1E-5000").error, ValueError::OutOfRange);
}

TEST(Value, RealParseIsStrict) {
  for (const char* bad : {"", "inf", "nan", "-inf", "1.5 ", " 1.5", "1,5", "1e", "1e+", ".", "e5",
                          "0x1p3", "1.5f", "--1"}) {
    EXPECT_FALSE(parse_value(VarType::Double, bad).value) << bad;
    EXPECT_EQ(parse_value(VarType::Double, bad).error, ValueError::Malformed) << bad;
  }
  EXPECT_DOUBLE_EQ(to_double(*parse_value(VarType::Double, ".5").value), 0.5);
  EXPECT_DOUBLE_EQ(to_double(*parse_value(VarType::Double, "5.").value), 5.0);
  EXPECT_DOUBLE_EQ(to_double(*parse_value(VarType::Double, "+2.5e2").value), 250.0);
}

TEST(Value, FitToType) {
  EXPECT_TRUE(fit_to_type(VarType::Int, Scalar(std::int64_t{32767})));
  EXPECT_FALSE(fit_to_type(VarType::Int, Scalar(std::int64_t{32768})));
  EXPECT_TRUE(fit_to_type(VarType::Int, Scalar(3.0L)));
  EXPECT_FALSE(fit_to_type(VarType::Int, Scalar(3.5L)));
  EXPECT_EQ(std::get<std::int64_t>(*fit_to_type(VarType::Int, Scalar(-4.0L))), -4);
  EXPECT_FALSE(fit_to_type(VarType::UnsignedChar, Scalar(std::int64_t{-1})));
  EXPECT_TRUE(fit_to_type(VarType::Float, Scalar(std::int64_t{0})));
  EXPECT_FALSE(fit_to_type(VarType::Float, Scalar(1e39L)));
  EXPECT_FALSE(fit_to_type(VarType::Double, Scalar(std::numeric_limits<long double>::infinity())));
}

TEST(Value, RealsHoldTheirDeclaredTypesPrecision) {
  // 2^24 + 1 is no float, 2^53 + 1 no double: both round to the even neighbour below.
  EXPECT_EQ(std::get<long double>(*parse_value(VarType::Float, "16777217").value), 16777216.0L);
  EXPECT_EQ(std::get<long double>(*parse_value(VarType::Double, "9007199254740993").value),
            9007199254740992.0L);
  EXPECT_EQ(std::get<long double>(*parse_value(VarType::LongDouble, "9007199254740993").value),
            9007199254740993.0L);
  EXPECT_EQ(std::get<long double>(*parse_value(VarType::Float, "0.1").value),
            static_cast<long double>(0.1F));
  EXPECT_EQ(std::get<long double>(*parse_value(VarType::Double, "0.1").value),
            static_cast<long double>(0.1));
  // A value written at run time is rounded as C's assignment rounds it.
  EXPECT_EQ(std::get<long double>(*fit_to_type(VarType::Float, Scalar(0.1L))),
            static_cast<long double>(0.1F));
  EXPECT_EQ(std::get<long double>(*fit_to_type(VarType::Float, Scalar(std::int64_t{16777217}))),
            16777216.0L);
  EXPECT_EQ(std::get<long double>(*fit_to_type(VarType::Double, Scalar(0.1L))),
            static_cast<long double>(0.1));
  EXPECT_EQ(std::get<long double>(*fit_to_type(VarType::LongDouble, Scalar(0.1L))), 0.1L);
}

TEST(Value, RangesAreComparedInTheTypesPrecision) {
  // The table's bounds, read as the type reads them, are inside; what rounds past them is not.
  EXPECT_TRUE(parse_value(VarType::Float, "3.4E-38").value);
  EXPECT_TRUE(parse_value(VarType::Float, "-3.4E+38").value);
  EXPECT_TRUE(fit_to_type(VarType::Float, *parse_value(VarType::Float, "3.4E-38").value));
  EXPECT_FALSE(parse_value(VarType::Float, "3.3E-38").value);
  EXPECT_FALSE(parse_value(VarType::Float, "1e-50").value);  // would round to 0
  EXPECT_FALSE(fit_to_type(VarType::Float, Scalar(1e-50L)));
  EXPECT_FALSE(parse_value(VarType::Float, "3.5E+38").value);
  EXPECT_TRUE(parse_value(VarType::Double, "1.7E-308").value);
  EXPECT_FALSE(parse_value(VarType::Double, "1e-320").value);
}

TEST(Value, RoundingBeyondTheLargestFiniteGoesToInfinity) {
  constexpr long double kMax = std::numeric_limits<float>::max();
  EXPECT_EQ(round_to_type(VarType::Float, kMax), kMax);
  EXPECT_EQ(round_to_type(VarType::Float, -kMax), -kMax);
  EXPECT_EQ(round_to_type(VarType::Float, kMax * 1.00000001L), kMax);  // within half an ulp
  EXPECT_EQ(round_to_type(VarType::Float, 1e39L), std::numeric_limits<long double>::infinity());
  EXPECT_EQ(round_to_type(VarType::Double, -1e309L), -std::numeric_limits<long double>::infinity());
  EXPECT_EQ(round_to_type(VarType::Int, 3.5L), 3.5L);
}

TEST(Value, ValuesAreWrittenInTheirTypesShortestForm) {
  const Scalar f = *fit_to_type(VarType::Float, Scalar(0.1L));
  EXPECT_EQ(format_value(VarType::Float, f), "0.1");
  EXPECT_NE(scalar_to_string(f), "0.1");  // the long double's own form is longer
  EXPECT_EQ(format_value(VarType::Double, *fit_to_type(VarType::Double, Scalar(0.1L))), "0.1");
  EXPECT_EQ(format_value(VarType::Float, *parse_value(VarType::Float, "16777217").value),
            "16777216");
  EXPECT_EQ(format_value(VarType::LongDouble, Scalar(0.1L)), "0.1");
  EXPECT_EQ(format_value(VarType::Int, Scalar(std::int64_t{-3})), "-3");
}

TEST(Value, ScalarText) {
  EXPECT_EQ(scalar_to_string(Scalar(std::int64_t{-3})), "-3");
  EXPECT_EQ(scalar_to_string(Scalar(2.5L)), "2.5");
  EXPECT_DOUBLE_EQ(to_double(Scalar(std::int64_t{4})), 4.0);
}

}  // namespace
}  // namespace manobra::mission
