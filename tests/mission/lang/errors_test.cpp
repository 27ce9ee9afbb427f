// Every error of the builder, with its exact code, line and column; one pass finds them all.
#include <gtest/gtest.h>

#include "lang_test_util.h"

namespace manobra::mission::test {
namespace {

constexpr std::string_view kEnd = "<TTRANS=\"always\" JPM=\"END\">";

std::string man(std::string_view name, std::string_view body = "") {
  return "<MMAN=\"" + std::string(name) + "\">" + std::string(body) + std::string(kEnd) + "</MMAN>";
}

TEST(ErrorsLF, ElementsWhereTheyCannotStand) {
  one("<MAC=\"wait\" DURATION=\"1\"></MAC>", Code::LF, 1, 1,
      "an action stands only inside a maneuver");
  one("<TTRANS=\"always\" JPM=\"END\">", Code::LF, 1, 1, "a transition stands only inside");
  one("<MSEQ=\"s\"><VAR></VAR>" + man("a") + "</MSEQ>", Code::LF, 1, 11,
      "<VAR> stands only at the top level");
  one(man("a", "<MAC=\"wait\" DURATION=\"1\">" + man("b") + "</MAC>"), Code::LF, 1, 36,
      "action \"wait\" holds no sub-maneuvers");
}

TEST(ErrorsLF, UnknownAttributesOfTheLanguage) {
  one("<MMAN=\"a\" X=\"1\">" + std::string(kEnd) + "</MMAN>", Code::LF, 1, 11,
      "unknown attribute X of <MMAN>");
  one("<MSEQ=\"s\" X=\"1\">" + man("a") + "</MSEQ>", Code::LF, 1, 11,
      "unknown attribute X of <MSEQ>");
  one("<VAR>{N=\"x\" TYPE=\"int\" VAL=\"1\" U=\"m\"}</VAR>" + man("a"), Code::LF, 1, 32,
      "unknown attribute U of a variable");
  one("<VAR>{N=\"x\" VAL=\"1\"}</VAR>" + man("a"), Code::LF, 1, 6, "variable without TYPE");
  one("<VAR>{TYPE=\"int\"}</VAR>" + man("a"), Code::LF, 1, 6, "variable without N, VAL");
  one("<VAR>{N=\"$x\" TYPE=\"int\" VAL=\"1\"}</VAR>" + man("a"), Code::LF, 1, 10,
      "invalid variable name");
}

TEST(ErrorsLF, ManeuverNames) {
  one(man("a/b"), Code::LF, 1, 8, "invalid maneuver name");
  one(man(""), Code::LF, 1, 8, "invalid maneuver name");
  one(man("END"), Code::LF, 1, 8, "reserved jump target");
  one("<MSEQ=\"\">" + man("a") + "</MSEQ>", Code::LF, 1, 8, "a sequence needs a name");
}

TEST(ErrorsCM, DuplicateNamesInAScope) {
  one(man("a") + "\n" + man("a"), Code::CM, 2, 1,
      "duplicate maneuver name \"a\" in this scope (first at m.mis:1:1)");
  // Top-level names are one scope for all sequences.
  one("<MSEQ=\"s\">" + man("a") + "</MSEQ>\n<MSEQ=\"t\">" + man("a") + "</MSEQ>", Code::CM, 2, 11,
      "duplicate maneuver name");
  one("<MMAN=\"a\"><MAC=\"sub\">" + man("x") + "\n" + man("x") + "</MAC>" + std::string(kEnd) +
          "</MMAN>",
      Code::CM, 2, 1, "duplicate maneuver name \"x\"");
  one("<MSEQ=\"s\">" + man("a") + "</MSEQ>\n<MSEQ=\"s\">" + man("b") + "</MSEQ>", Code::CM, 2, 1,
      "duplicate sequence name \"s\"");
}

TEST(ErrorsR, UnknownActionAndTransition) {
  one(man("a", "<MAC=\"wiat\" DURATION=\"1\"></MAC>"), Code::R, 1, 17,
      "unknown action \"wiat\" (did you mean \"wait\"?)");
  one(man("a", "<MAC=\"straight\"></MAC>"), Code::R, 1, 17, "unknown action \"straight\"");
  one("<MMAN=\"a\"><TTRANS=\"Done\" JPM=\"END\"></MMAN>", Code::R, 1, 20,
      "unknown transition \"Done\" (did you mean \"done\"?)");
  one("<MMAN=\"a\"><TTRANS=\"low_light\" EXEC=\"1\"></MMAN>", Code::R, 1, 20,
      "unknown transition \"low_light\"");
}

TEST(ErrorsR, ExecWithoutExecuteFunction) {
  one("<MMAN=\"a\"><TTRANS=\"always\" EXEC=\"1\" JPM=\"END\"></MMAN>", Code::R, 1, 34,
      "EXEC 1: transition \"always\" has no registered execute function");
  one("<MMAN=\"a\"><TTRANS=\"always\" EXEC=\"2\"></MMAN>", Code::R, 1, 34, "EXEC 2");
}

TEST(ErrorsR, DoneFailedAndEndedNameAnActionOfTheirManeuver) {
  one("<MMAN=\"a\"><MAC=\"wait\" DURATION=\"1\"></MAC><TTRANS=\"done\" ACTION=\"wiat\" "
      "JPM=\"END\"></MMAN>",
      Code::R, 1, 65, "no action \"wiat\" in maneuver \"a\" (did you mean \"wait\"?); it has wait");
  one("<MMAN=\"a\"><TTRANS=\"failed\" ACTION=\"wait\" JPM=\"ABORT\"></MMAN>", Code::R, 1, 36,
      "no action \"wait\" in maneuver \"a\": it has no actions");
  one("<MMAN=\"a\"><MAC=\"wait\" DURATION=\"1\"></MAC><TTRANS=\"ended\" ACTION=\"set\" "
      "JPM=\"END\"></MMAN>",
      Code::R, 1, 66, "no action \"set\" in maneuver \"a\"");
  // An action of another maneuver does not count; one written after the transition does.
  one("<MMAN=\"a\"><MAC=\"wait\" DURATION=\"1\"></MAC>" + std::string(kEnd) +
          "</MMAN><MMAN=\"b\"><MAC=\"sub\"><MMAN=\"c\"><TTRANS=\"done\" ACTION=\"wait\" "
          "JPM=\"END\"></MMAN></MAC>" +
          std::string(kEnd) + "</MMAN>",
      Code::R, 1, 130, "no action \"wait\" in maneuver \"b/c\"");
  ok("<MMAN=\"a\"><TTRANS=\"done\" ACTION=\"wait\" JPM=\"END\"><MAC=\"wait\" DURATION=\"1\">"
     "</MAC><TTRANS=\"failed\" ACTION=\"wait\" JPM=\"ABORT\"></MMAN>");
}

TEST(ErrorsAV, Variables) {
  one("<VAR>{N=\"x\" TYPE=\"integer\" VAL=\"1\"}</VAR>" + man("a"), Code::AV, 1, 19,
      "unknown TYPE \"integer\"");
  one("<VAR>{N=\"x\" TYPE=\"int\" VAL=\"32768\"}</VAR>" + man("a"), Code::AV, 1, 29,
      "out of the range of int");
  one("<VAR>{N=\"x\" TYPE=\"unsigned char\" VAL=\"-1\"}</VAR>" + man("a"), Code::AV, 1, 39,
      "out of the range of unsigned char");
  one("<VAR>{N=\"x\" TYPE=\"int\" VAL=\"3x\"}</VAR>" + man("a"), Code::AV, 1, 29,
      "is not a whole-number value");
  one("<VAR>{N=\"x\" TYPE=\"float\" VAL=\"1e39\"}</VAR>" + man("a"), Code::AV, 1, 31,
      "out of the range of float");
  one("<VAR>{N=\"x\" TYPE=\"double\" VAL=\"1.0.0\"}</VAR>" + man("a"), Code::AV, 1, 32,
      "is not a decimal value");
  one("<VAR>{N=\"x\" TYPE=\"int\" VAL=\"1\"}\n{N=\"x\" TYPE=\"int\" VAL=\"2\"}</VAR>" + man("a"),
      Code::AV, 2, 5, "variable x redeclared as int 2 (declared int 1 at m.mis:1:6)");
  one("<VAR>{N=\"x\" TYPE=\"int\" VAL=\"1\"}{N=\"x\" TYPE=\"long int\" VAL=\"1\"}</VAR>" + man("a"),
      Code::AV, 1, 36, "redeclared as long int");
}

TEST(ErrorsAV, VarAfterManeuversWereCreated) {
  one(man("a") + "\n<VAR>{N=\"x\" TYPE=\"int\" VAL=\"1\"}</VAR>", Code::AV, 2, 1,
      "variables cannot be declared once maneuvers are created");
  one("<MMAN=\"a\"><VAR></VAR>" + std::string(kEnd) + "</MMAN>", Code::AV, 1, 11,
      "once maneuvers are created");
}

TEST(ErrorsAV, TimeExecInit) {
  const auto t = [](std::string_view attrs) {
    return "<MMAN=\"a\"><TTRANS=\"always\" JPM=\"END\" " + std::string(attrs) + "></MMAN>";
  };
  one(t("TIME=\"0\""), Code::AV, 1, 44, "TIME \"0\" is not a positive number");
  one(t("TIME=\"-1\""), Code::AV, 1, 44, "not a positive number");
  one(t("TIME=\"1s\""), Code::AV, 1, 44, "not a positive number");
  one(t("TIME=\"1e3\""), Code::AV, 1, 44, "not a positive number");
  one(t("TIME=\"\""), Code::AV, 1, 44, "not a positive number");
  one(t("TIME=\"0.0000001\""), Code::AV, 1, 44, "more than 6 decimals");
  one(t("TIME=\"1000000001\""), Code::AV, 1, 44, "too large");
  one(t("EXEC=\"3\""), Code::AV, 1, 44, "EXEC \"3\" is not 0, 1 or 2");
  one(t("EXEC=\"01\""), Code::AV, 1, 44, "is not 0, 1 or 2");
  one(man("a", "<MAC=\"sub\" INIT=\"-1\">" + man("b") + "</MAC>"), Code::AV, 1, 28,
      "INIT \"-1\" of action \"sub\" is not a non-negative integer");
  one(man("a", "<MAC=\"sub\" INIT=\"one\">" + man("b") + "</MAC>"), Code::AV, 1, 28,
      "not a non-negative integer");
}

TEST(ErrorsTJPM, Targets) {
  one("<MMAN=\"a\"><TTRANS=\"always\" JPM=\"b\"></MMAN>", Code::TJPM, 1, 33,
      "JPM \"b\": no such maneuver");
  one("<MMAN=\"a\"><TTRANS=\"always\" JPM=\"end\"></MMAN>", Code::TJPM, 1, 33,
      "JPM \"end\": no such maneuver");
  // A sub-maneuver of another action is out of scope.
  one(man("a", "<MAC=\"sub\">" + man("inner") + "</MAC>") +
          "<MMAN=\"b\"><TTRANS=\"always\" JPM=\"inner\"></MMAN>",
      Code::TJPM, 1, 142, "\"a/inner\" is a sub-maneuver inside another action");
  one("<MSEQ=\"s\">" + man("a") +
          "</MSEQ><MSEQ=\"t\"><MMAN=\"b\"><TTRANS=\"always\" JPM=\"a\">"
          "</MMAN></MSEQ>",
      Code::TJPM, 1, 104, "JPM \"a\" crosses sequences");
  one("<MMAN=\"a\"><TTRANS=\"always\"></MMAN>", Code::TJPM, 1, 11,
      "has no JPM and executes nothing");
  one("<MMAN=\"a\"><TTRANS=\"always\" EXEC=\"0\"></MMAN>", Code::TJPM, 1, 11, "has no JPM");
}

TEST(ErrorsTJPM, Starts) {
  one(man("a", "<MAC=\"sub\" INIT=\"2\">" + man("x") + man("y") + "</MAC>"), Code::TJPM, 1, 28,
      "INIT 2: action \"sub\" has 2 sub-maneuvers (0 to 1)");
  one(man("a", "<MAC=\"sub\"></MAC>"), Code::TJPM, 1, 11,
      "INIT 0: action \"sub\" holds no sub-maneuver to start");
  one(man("a", "<MAC=\"wait\" DURATION=\"1\" INIT=\"0\"></MAC>"), Code::TJPM, 1, 42,
      "holds no sub-maneuver");
  one("<MSEQ=\"s\" INIT=\"z\">" + man("a") + "</MSEQ>", Code::TJPM, 1, 17,
      "INIT \"z\" names no maneuver of sequence \"s\"");
  one(man("a") + "<MSEQ=\"s\"></MSEQ>", Code::TJPM, 1, 45, "sequence \"s\" has no maneuver");
  one("<!-- nothing -->", Code::TJPM, 1, 1, "the mission has no maneuver to start at");
}

TEST(Errors, OnePassReportsEverythingInFileOrder) {
  const auto r = load(
      "<MMAN=\"a\">\n"
      "<MAC=\"nope\"></MAC>\n"                         // <R>
      "<MAC=\"wait\" DURATION=\"x\"></MAC>\n"          // <AV>
      "<TTRANS=\"always\" JPM=\"nowhere\">\n"          // <TJPM>
      "<TTRANS=\"always\" JPM=\"END\" TIME=\"-1\">\n"  // <AV>
      "</MMAN>\n"
      "<MMAN=\"a\"><TTRANS=\"always\" JPM=\"END\"></MMAN>\n"  // <CM>
      "<FOO>\n"                                               // <LF>, read first
      "<VAR></VAR>\n");                                       // <AV>
  std::vector<std::pair<Code, std::uint32_t>> got;
  for (const auto& d : r.diagnostics) got.emplace_back(d.code, d.where.line);
  const std::vector<std::pair<Code, std::uint32_t>> want = {
      {Code::LF, 8}, {Code::R, 2},  {Code::AV, 3}, {Code::TJPM, 4},
      {Code::AV, 5}, {Code::CM, 7}, {Code::AV, 9}};
  EXPECT_EQ(got, want) << all_lines(r);
}

}  // namespace
}  // namespace manobra::mission::test
