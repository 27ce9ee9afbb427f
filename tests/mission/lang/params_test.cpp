// Parameters against the registered manifest: types, ranges, choices, required, defaults, $var.
#include <gtest/gtest.h>

#include "lang_test_util.h"

namespace manobra::mission::test {
namespace {

std::string with_action(std::string_view attrs) {
  return "<VAR>{N=\"i\" TYPE=\"int\" VAL=\"2\"}{N=\"f\" TYPE=\"float\" VAL=\"2.5\"}</VAR>\n"
         "<MMAN=\"a\">\n<MAC=\"straight\" " +
         std::string(attrs) + "></MAC>\n<TTRANS=\"done\" JPM=\"END\">\n</MMAN>";
}

TEST(Params, DefaultsFillInInManifestOrder) {
  const auto m = ok(with_action("LABEL=\"x y\" LENGTH=\"3.5\""), extended());
  const auto p = m.params_of(m.actions[0]);
  ASSERT_EQ(p.size(), 4u);
  EXPECT_EQ(p[0].name, "LENGTH");
  EXPECT_FALSE(p[0].defaulted);
  EXPECT_EQ(p[1].name, "SPEED");
  EXPECT_TRUE(p[1].defaulted);
  EXPECT_EQ(p[1].literal, "1");
  EXPECT_EQ(p[2].name, "MODE");
  EXPECT_EQ(p[2].literal, "slow");
  EXPECT_EQ(p[3].name, "LABEL");
  EXPECT_EQ(p[3].literal, "x y");
}

TEST(Params, EveryTypeAccepted) {
  const auto m = ok(
      with_action("LENGTH=\"0\" SPEED=\"5\" MODE=\"fast\" COUNT=\"10\" FLAG=\"true\""), extended());
  EXPECT_EQ(m.actions[0].params.size(), 5u);
  ok(with_action("LENGTH=\"1e2\" COUNT=\"1\" FLAG=\"0\""), extended());
  ok(with_action("LENGTH=\"1\" FLAG=\"1\""), extended());
  ok(with_action("LENGTH=\"1\" FLAG=\"false\""), extended());
}

TEST(Params, VariablesBindByIndex) {
  const auto m = ok(with_action("LENGTH=\"$f\" COUNT=\"$i\" FLAG=\"$i\" LABEL=\"$f\""), extended());
  const auto p = m.params_of(m.actions[0]);
  EXPECT_EQ(p[0].variable, 1u);
  EXPECT_TRUE(p[0].literal.empty());
  EXPECT_EQ(m.variables[p[0].variable].name, "f");
  EXPECT_EQ(p[3].name, "COUNT");
  EXPECT_EQ(p[3].variable, 0u);
}

TEST(Params, VarNameParameterNamesADeclaredVariable) {
  const auto m =
      ok("<VAR>{N=\"n\" TYPE=\"int\" VAL=\"1\"}</VAR><MMAN=\"a\">"
         "<MAC=\"set\" VAR=\"n\" VAL=\"$n\"></MAC><TTRANS=\"done\" JPM=\"END\"></MMAN>");
  EXPECT_EQ(m.params_of(m.actions[0])[0].literal, "n");
  EXPECT_EQ(m.params_of(m.actions[0])[0].variable, kNone);
  EXPECT_EQ(m.params_of(m.actions[0])[1].variable, 0u);
}

TEST(ParamErrors, UnknownParameterIsR) {
  one(with_action("LENGTH=\"1\" SPED=\"2\""), Code::R, 3, 28,
      "unknown parameter SPED of action \"straight\" (did you mean \"SPEED\"?)", extended());
  one("<MMAN=\"a\"><MAC=\"wait\" DURATION=\"1\" X=\"1\"></MAC><TTRANS=\"done\" JPM=\"END\">"
      "</MMAN>",
      Code::R, 1, 36, "it takes DURATION");
  one("<MMAN=\"a\"><TTRANS=\"always\" JPM=\"END\" WHEN=\"1\"></MMAN>", Code::R, 1, 38,
      "it takes none");
}

TEST(ParamErrors, RequiredMissingIsR) {
  one(with_action("SPEED=\"2\""), Code::R, 3, 1,
      "action \"straight\" needs parameter LENGTH (number, m)", extended());
  one("<MMAN=\"a\"><TTRANS=\"var\" OP=\"==\" VALUE=\"1\" JPM=\"END\"></MMAN>", Code::R, 1, 11,
      "transition \"var\" needs parameter VAR");
}

TEST(ParamErrors, WrongTypeOrRangeIsAV) {
  one(with_action("LENGTH=\"-1\""), Code::AV, 3, 25, "is below 0", extended());
  one(with_action("LENGTH=\"1\" SPEED=\"5.5\""), Code::AV, 3, 35, "is above 5", extended());
  one(with_action("LENGTH=\"far\""), Code::AV, 3, 25, "is not a number", extended());
  one(with_action("LENGTH=\"1e400\""), Code::AV, 3, 25, "out of range", extended());
  one(with_action("LENGTH=\"1\" COUNT=\"2.5\""), Code::AV, 3, 35, "not a whole number", extended());
  one(with_action("LENGTH=\"1\" COUNT=\"0\""), Code::AV, 3, 35, "is below 1", extended());
  one(with_action("LENGTH=\"1\" MODE=\"medium\""), Code::AV, 3, 34, "is not one of fast slow",
      extended());
  one(with_action("LENGTH=\"1\" FLAG=\"yes\""), Code::AV, 3, 34, "is not a bool", extended());
  one(with_action("LENGTH=\"1\" COUNT=\"$f\""), Code::AV, 3, 35, "takes integer; $f is float",
      extended());
  one(with_action("LENGTH=\"1\" MODE=\"$i\""), Code::AV, 3, 34, "takes choice", extended());
  one("<MMAN=\"a\"><MAC=\"set\" VAR=\"nope\" VAL=\"1\"></MAC><TTRANS=\"done\" JPM=\"END\">"
      "</MMAN>",
      Code::AV, 1, 27, "names no declared variable");
  one("<VAR>{N=\"n\" TYPE=\"int\" VAL=\"1\"}</VAR><MMAN=\"a\"><MAC=\"set\" VAR=\"$n\" VAL=\"1\">"
      "</MAC><TTRANS=\"done\" JPM=\"END\"></MMAN>",
      Code::AV, 1, 64, "write VAR=\"n\" without $");
  one("<VAR>{N=\"n\" TYPE=\"int\" VAL=\"1\"}</VAR><MMAN=\"a\"><MAC=\"set\" VAR=\"n\" VAL=\"x\">"
      "</MAC><TTRANS=\"done\" JPM=\"END\"></MMAN>",
      Code::AV, 1, 72, "is not a number");
}

std::string set_text(std::string_view type, std::string_view val) {
  return "<VAR>{N=\"v\" TYPE=\"" + std::string(type) +
         "\" VAL=\"0\"}{N=\"w\" TYPE=\"long int\" VAL=\"300\"}</VAR>\n<MMAN=\"a\">\n"
         "<MAC=\"set\" VAR=\"v\" VAL=\"" +
         std::string(val) + "\"></MAC>\n<TTRANS=\"done\" JPM=\"END\">\n</MMAN>";
}

TEST(ParamErrors, ASetLiteralThatCannotFitItsVariableIsAV) {
  // As the declaration `{N="v" TYPE="unsigned char" VAL="300"}` would be.
  one(set_text("unsigned char", "300"), Code::AV, 3, 25,
      "\"300\" does not fit variable v (unsigned char)");
  one(set_text("unsigned char", "-1"), Code::AV, 3, 25, "does not fit variable v");
  one(set_text("int", "2.5"), Code::AV, 3, 25, "does not fit variable v (int)");
  one(set_text("float", "1e39"), Code::AV, 3, 25, "does not fit variable v (float)");
  one(set_text("long int", "2147483648"), Code::AV, 3, 25, "does not fit variable v");
  // Just inside: accepted. A $var is known only at run time, where the write is refused.
  for (const auto& [type, val] : {std::pair{"unsigned char", "255"},
                                  {"unsigned char", "0"},
                                  {"int", "2.0"},
                                  {"float", "3.4e38"},
                                  {"long int", "-2147483648"},
                                  {"unsigned char", "$w"}})
    EXPECT_TRUE(load(set_text(type, val)).mission) << type << " " << val;
}

TEST(ParamErrors, UndeclaredVariableIsAV) {
  one(with_action("LENGTH=\"$nope\""), Code::AV, 3, 25, "undeclared variable $nope", extended());
  // Even where the action itself is unknown, its $var references are checked.
  const auto r =
      load("<MMAN=\"a\"><MAC=\"fly\" H=\"$h\"></MAC><TTRANS=\"done\" JPM=\"END\"></MMAN>");
  ASSERT_EQ(r.diagnostics.size(), 2u) << all_lines(r);
  EXPECT_EQ(r.diagnostics[0].code, Code::R);
  EXPECT_EQ(r.diagnostics[1].code, Code::AV);
  EXPECT_EQ(r.diagnostics[1].where.column, 25u);
}

TEST(ParamErrors, InclusiveMinimaAndMaximaAreAccepted) {
  // A bound is a double and the text is read as a long double: "0.01" as a long double is below
  // the double 0.01, and was refused as "0.01 is below 0.01".
  Registry reg;
  ActionEntry e;
  e.name = "fly";
  e.params = {param::number("SPEED", "m/s", 1, "speed", 0.01, 0.3),
              param::number("ANGLE", "deg", 0, "turn", -0.1, 0.7)};
  e.factory = [] { return std::make_unique<NoopAction>(); };
  ASSERT_EQ(reg.add_action(e), RegisterStatus::Ok);
  ASSERT_EQ(register_builtins(reg), RegisterStatus::Ok);
  const auto mission = [](std::string_view attrs) {
    return "<MMAN=\"a\"><MAC=\"fly\" " + std::string(attrs) +
           "></MAC><TTRANS=\"done\" JPM=\"END\"></MMAN>";
  };
  ok(mission("SPEED=\"0.01\" ANGLE=\"-0.1\""), reg);
  ok(mission("SPEED=\"0.3\" ANGLE=\"0.7\""), reg);
  ok(mission("SPEED=\"1e-2\" ANGLE=\"7e-1\""), reg);
  one(mission("SPEED=\"0.0099999\""), Code::AV, 1, 29, "is below 0.01", reg);
  one(mission("ANGLE=\"0.7000001\""), Code::AV, 1, 29, "is above 0.7", reg);
}

TEST(ParamErrors, DurationsBeyondTheHorizonAreAV) {
  // 9 223 372 036 855 s overflowed llround(s * 1e6): the wait was over after one step.
  ok("<MMAN=\"a\"><MAC=\"wait\" DURATION=\"1000000000\"></MAC>"
     "<TTRANS=\"elapsed\" SECONDS=\"1e9\" JPM=\"END\"></MMAN>");
  one("<MMAN=\"a\"><MAC=\"wait\" DURATION=\"9223372036855\"></MAC>"
      "<TTRANS=\"done\" JPM=\"END\"></MMAN>",
      Code::AV, 1, 33, "is above 1000000000");
  one("<MMAN=\"a\"><TTRANS=\"elapsed\" SECONDS=\"1000000000.5\" JPM=\"END\"></MMAN>", Code::AV, 1,
      38, "is above 1000000000");
}

TEST(ParamErrors, CallLimitOutsideWhatTheEngineKeepsIsAV) {
  const auto with = [](std::string_view val) {
    return "<VAR>{N=\"CALL_LIMIT\" TYPE=\"double\" VAL=\"" + std::string(val) +
           "\"}</VAR><MMAN=\"a\"><TTRANS=\"always\" JPM=\"END\"></MMAN>";
  };
  ok(with("0"));
  ok(with("0.000001"));
  ok(with("1e9"));
  for (const char* bad : {"-1", "1000000001", "0.0000001"}) {
    const auto r = load(with(bad));
    ASSERT_EQ(r.diagnostics.size(), 1u) << bad << all_lines(r);
    EXPECT_EQ(r.diagnostics[0].code, Code::AV) << bad;
    EXPECT_NE(r.diagnostics[0].message.find("of CALL_LIMIT must be 0 (no limit) or from"),
              std::string::npos)
        << all_lines(r);
  }
}

TEST(Params, NumericVariablesCarryTheirParametersRange) {
  const auto m =
      ok(with_action("LENGTH=\"$f\" SPEED=\"$f\" COUNT=\"$i\" LABEL=\"$f\""), extended());
  const auto p = m.params_of(m.actions[0]);
  ASSERT_EQ(p[0].name, "LENGTH");
  ASSERT_NE(p[0].range, kNone);
  EXPECT_EQ(m.param_ranges[p[0].range].min, 0.0);
  EXPECT_EQ(m.param_ranges[p[0].range].max, std::numeric_limits<double>::max());
  ASSERT_EQ(p[1].name, "SPEED");
  EXPECT_EQ(m.param_ranges[p[1].range].max, 5.0);
  EXPECT_EQ(p[3].name, "COUNT");
  EXPECT_EQ(m.param_ranges[p[3].range].min, 1.0);
  EXPECT_EQ(p[4].name, "LABEL");
  EXPECT_EQ(p[4].range, kNone);
}

}  // namespace
}  // namespace manobra::mission::test
