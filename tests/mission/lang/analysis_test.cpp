// Static analysis of the mission graph: each warning on both sides of its condition.
#include "manobra/mission/analysis.h"

#include <gtest/gtest.h>

#include "lang_test_util.h"

namespace manobra::mission::test {
namespace {

std::vector<std::string> warnings(std::string_view text, const Registry& reg = builtins()) {
  const MissionModel m = ok(text, reg);
  std::vector<std::string> out;
  for (const auto& w : analyse(m).warnings) out.push_back(format_warning(w));
  return out;
}

using Lines = std::vector<std::string>;

TEST(Analysis, ACleanMissionHasNoWarning) {
  EXPECT_EQ(warnings("<MMAN=\"a\">\n<MAC=\"wait\" DURATION=\"1\"></MAC>\n"
                     "<TTRANS=\"done\" JPM=\"b\">\n<TTRANS=\"failed\" JPM=\"ABORT\">\n</MMAN>\n"
                     "<MMAN=\"b\"><TTRANS=\"always\" JPM=\"END\"></MMAN>\n"),
            Lines{});
}

TEST(Analysis, AManeuverNoneJumpsToIsUnreachable) {
  const std::string a = "<MMAN=\"a\"><TTRANS=\"always\" JPM=\"END\"></MMAN>\n";
  EXPECT_EQ(warnings(a + "<MMAN=\"b\"><TTRANS=\"always\" JPM=\"c\"></MMAN>\n"
                         "<MMAN=\"c\"><TTRANS=\"always\" JPM=\"END\"></MMAN>\n"),
            (Lines{"warning: m.mis:2:1: maneuver \"b\" is never entered: it is not its list's "
                   "INIT and no transition of a maneuver that can be entered jumps to it",
                   "warning: m.mis:3:1: maneuver \"c\" is never entered: it is not its list's "
                   "INIT and no transition of a maneuver that can be entered jumps to it"}));
  // Reached from the INIT: no warning.
  EXPECT_EQ(warnings("<MMAN=\"a\"><TTRANS=\"always\" JPM=\"b\"></MMAN>\n"
                     "<MMAN=\"b\"><TTRANS=\"always\" JPM=\"END\"></MMAN>\n"),
            Lines{});
  // A sub-maneuver list's INIT is entered with its action; the others only by jumps.
  const auto m =
      ok("<MMAN=\"a\">\n<MAC=\"sub\">\n<MMAN=\"x\"><TTRANS=\"always\" JPM=\"END\"></MMAN>\n"
         "<MMAN=\"y\"><TTRANS=\"always\" JPM=\"END\"></MMAN>\n</MAC>\n"
         "<TTRANS=\"done\" JPM=\"END\">\n</MMAN>\n");
  const Analysis an = analyse(m);
  ASSERT_EQ(an.warnings.size(), 1u);
  EXPECT_EQ(an.warnings[0].kind, WarningKind::Unreachable);
  EXPECT_NE(an.warnings[0].message.find("\"a/y\""), std::string::npos);
  EXPECT_EQ(std::count(an.reachable.begin(), an.reachable.end(), true), 2);
}

TEST(Analysis, ALoopWithoutEndOrAbortIsATrap) {
  EXPECT_EQ(warnings("<MMAN=\"a\"><TTRANS=\"elapsed\" SECONDS=\"1\" JPM=\"b\"></MMAN>\n"
                     "<MMAN=\"b\"><TTRANS=\"elapsed\" SECONDS=\"1\" JPM=\"a\"></MMAN>\n"),
            (Lines{"warning: m.mis:1:1: from maneuver \"a\" neither END nor ABORT can be reached: "
                   "sequence \"main\" runs on until the time limit (if it is meant to hold there, "
                   "ignore this)",
                   "warning: m.mis:2:1: from maneuver \"b\" neither END nor ABORT can be reached: "
                   "sequence \"main\" runs on until the time limit (if it is meant to hold there, "
                   "ignore this)"}));
  // An ABORT from a sub-maneuver below b ends the mission: no trap.
  EXPECT_EQ(warnings("<MMAN=\"a\"><TTRANS=\"elapsed\" SECONDS=\"1\" JPM=\"b\"></MMAN>\n"
                     "<MMAN=\"b\">\n<MAC=\"sub\">\n<MMAN=\"x\"><TTRANS=\"elapsed\" SECONDS=\"9\" "
                     "JPM=\"ABORT\"></MMAN>\n</MAC>\n"
                     "<TTRANS=\"elapsed\" SECONDS=\"1\" JPM=\"a\">\n</MMAN>\n"),
            Lines{});
  // END from a sub-maneuver only ends its list: still a trap above it.
  const auto sub_end = warnings(
      "<MMAN=\"a\">\n<MAC=\"sub\">\n<MMAN=\"x\"><TTRANS=\"always\" JPM=\"END\"></MMAN>\n"
      "</MAC>\n<TTRANS=\"elapsed\" SECONDS=\"1\" JPM=\"a\">\n</MMAN>\n");
  ASSERT_EQ(sub_end.size(), 1u);
  EXPECT_NE(sub_end[0].find("from maneuver \"a\" neither END nor ABORT"), std::string::npos);
}

TEST(Analysis, AManeuverWithoutTransitions) {
  EXPECT_EQ(warnings("<MMAN=\"a\"><MAC=\"wait\" DURATION=\"1\"></MAC></MMAN>\n"),
            Lines{"warning: m.mis:1:1: maneuver \"a\" has no transition: once entered, sequence "
                  "\"main\" stays in it until the time limit"});
  EXPECT_EQ(warnings("<MMAN=\"a\">\n<MAC=\"sub\">\n<MMAN=\"x\"></MMAN>\n</MAC>\n"
                     "<TTRANS=\"elapsed\" SECONDS=\"1\" JPM=\"END\">\n</MMAN>\n"),
            Lines{"warning: m.mis:3:1: maneuver \"a/x\" has no transition: once entered, it is "
                  "left only when a maneuver above it is"});
}

TEST(Analysis, DoneAndFailedOnAManeuverWithoutActions) {
  EXPECT_EQ(warnings("<MMAN=\"a\">\n<TTRANS=\"failed\" JPM=\"ABORT\">\n<TTRANS=\"done\" "
                     "JPM=\"END\">\n</MMAN>\n"),
            (Lines{"warning: m.mis:2:1: \"failed\" can never be true: maneuver \"a\" has no "
                   "action",
                   "warning: m.mis:3:1: \"done\" is true as soon as it is checked: maneuver "
                   "\"a\" has no action"}));
  EXPECT_EQ(warnings("<MMAN=\"a\">\n<MAC=\"wait\" DURATION=\"1\"></MAC>\n<TTRANS=\"failed\" "
                     "JPM=\"ABORT\">\n<TTRANS=\"done\" JPM=\"END\">\n</MMAN>\n"),
            Lines{});
}

TEST(Analysis, ARepeatedTestThatJumpsShadowsTheSecond) {
  const std::string head = "<MMAN=\"a\">\n<TTRANS=\"elapsed\" SECONDS=\"1\" JPM=\"END\">\n";
  EXPECT_EQ(warnings(head + "<TTRANS=\"elapsed\" SECONDS=\"1\" JPM=\"ABORT\">\n</MMAN>\n"),
            Lines{"warning: m.mis:3:1: transition \"elapsed\" never fires: the same test at line "
                  "2 is checked first and jumps"});
  // Another parameter, another period, or a first one that does not jump: both can fire.
  EXPECT_EQ(warnings(head + "<TTRANS=\"elapsed\" SECONDS=\"2\" JPM=\"ABORT\">\n</MMAN>\n"),
            Lines{});
  EXPECT_EQ(warnings(head + "<TTRANS=\"elapsed\" SECONDS=\"1\" TIME=\"0.5\" JPM=\"ABORT\">\n"
                            "</MMAN>\n"),
            Lines{});
  EXPECT_EQ(warnings("<MMAN=\"a\">\n<TTRANS=\"low_light\" EXEC=\"1\" TIME=\"1\">\n"
                     "<TTRANS=\"low_light\" TIME=\"1\" JPM=\"END\">\n</MMAN>\n",
                     extended()),
            Lines{});
}

TEST(Analysis, ExecWithoutAJumpOrATimeRunsAtEveryStep) {
  EXPECT_EQ(warnings("<MMAN=\"a\">\n<TTRANS=\"low_light\" EXEC=\"2\">\n"
                     "<TTRANS=\"elapsed\" SECONDS=\"5\" JPM=\"END\">\n</MMAN>\n",
                     extended()),
            Lines{"warning: m.mis:2:1: transition \"low_light\" has EXEC, no JPM and no TIME: its "
                  "function runs at every engine step its test is false while maneuver \"a\" is "
                  "active (give it a TIME to choose the rate)"});
  // With a TIME (the rate chosen) or a jump (it runs once, as it leaves): no warning.
  EXPECT_EQ(warnings("<MMAN=\"a\">\n<TTRANS=\"low_light\" EXEC=\"1\" TIME=\"0.5\">\n"
                     "<TTRANS=\"elapsed\" SECONDS=\"5\" JPM=\"END\">\n</MMAN>\n",
                     extended()),
            Lines{});
  EXPECT_EQ(warnings("<MMAN=\"a\">\n<TTRANS=\"low_light\" EXEC=\"1\" JPM=\"END\">\n</MMAN>\n",
                     extended()),
            Lines{});
}

}  // namespace
}  // namespace manobra::mission::test
