// Sub-maneuvers, halting order, jumps out of levels, END and ABORT, parallel sequences.
#include "engine_util.h"

namespace manobra::mission::test {
namespace {

using V = std::vector<Micros>;
using L = std::vector<std::string>;

constexpr const char* kNested = R"(
  <MMAN="top">
    <MAC="sub">
      <MMAN="inner">
        <MAC="sub"> <MMAN="deep"> <MAC="wait" DURATION="100"></MAC> %DEEP% </MMAN> </MAC>
        <MAC="wait" DURATION="100"></MAC>
        %INNER%
      </MMAN>
    </MAC>
    <MAC="wait" DURATION="100"></MAC>
    %TOP%
  </MMAN>
  <MMAN="next"> <TTRANS="always" JPM="END"> </MMAN>)";

std::string nested(std::string top, std::string inner, std::string deep) {
  std::string s = kNested;
  const auto put = [&](const std::string& key, const std::string& v) {
    s.replace(s.find(key), key.size(), v);
  };
  put("%DEEP%", deep);
  put("%INNER%", inner);
  put("%TOP%", top);
  return s;
}

TEST(Structure, EnteringStartsActionsAndEntersSubManeuversRecursively) {
  const auto r =
      run_text(nested(R"(<TTRANS="elapsed" SECONDS="1" JPM="next">)", "", ""), {.step = 100'000});
  EXPECT_EQ(lines(r.events, 0, 0),
            (L{"mission_start", "maneuver_enter top", "action_start top sub",
               "maneuver_enter top/inner", "action_start top/inner sub",
               "maneuver_enter top/inner/deep", "action_start top/inner/deep wait",
               "action_start top/inner wait", "action_start top wait"}));
}

TEST(Structure, FiringHaltsDeepestFirstThenEntersTheTarget) {
  const auto r =
      run_text(nested(R"(<TTRANS="elapsed" SECONDS="1" JPM="next">)", "", ""), {.step = 100'000});
  EXPECT_EQ(lines(r.events, 1_s, 1_s),
            (L{"transition top elapsed next", "action_halt top/inner/deep wait",
               "maneuver_exit top/inner/deep", "action_halt top/inner sub",
               "action_halt top/inner wait", "maneuver_exit top/inner", "action_halt top sub",
               "action_halt top wait", "maneuver_exit top", "maneuver_enter next"}));
  EXPECT_EQ(r.result.outcome, RunOutcome::Completed);
  EXPECT_EQ(r.result.mission_time, 1.1_s);
}

TEST(Structure, JumpOutOfSubManeuversLeavesEveryLevelBetween) {
  const auto r =
      run_text(nested("", "", R"(<TTRANS="elapsed" SECONDS="0.5" JPM="next">)"), {.step = 100'000});
  EXPECT_EQ(lines(r.events, 0.5_s, 0.5_s),
            (L{"transition top/inner/deep elapsed next", "action_halt top/inner/deep wait",
               "maneuver_exit top/inner/deep", "action_halt top/inner sub",
               "action_halt top/inner wait", "maneuver_exit top/inner", "action_halt top sub",
               "action_halt top wait", "maneuver_exit top", "maneuver_enter next"}));
}

TEST(Structure, JumpFromDeepToTheMiddleListLeavesOnlyThatLevel) {
  const std::string text = R"(
    <MMAN="top">
      <MAC="sub">
        <MMAN="one">
          <MAC="sub"> <MMAN="deep"> <TTRANS="elapsed" SECONDS="0.3" JPM="two"> </MMAN> </MAC>
        </MMAN>
        <MMAN="two"> <TTRANS="elapsed" SECONDS="0.2" JPM="END"> </MMAN>
      </MAC>
      <TTRANS="done" JPM="END">
    </MMAN>)";
  const auto r = run_text(text, {.step = 100'000});
  EXPECT_EQ(lines(r.events, 0.3_s, 0.3_s),
            (L{"transition top/one/deep elapsed top/two", "maneuver_exit top/one/deep",
               "action_halt top/one sub", "maneuver_exit top/one", "maneuver_enter top/two"}));
  // END of the middle list at 0.5: the owning sub succeeds then; top's done fires at the next step.
  EXPECT_EQ(lines(r.events, 0.5_s, 0.5_s),
            (L{"transition top/two elapsed END", "maneuver_exit top/two",
               "action_end top sub succeeded"}));
  EXPECT_EQ(times(r.events, "transition", "top"), V{0.6_s});
  EXPECT_EQ(r.result.outcome, RunOutcome::Completed);
  EXPECT_EQ(r.result.visited, (L{"top", "top/one", "top/one/deep", "top/two"}));
}

TEST(Structure, InitChoosesTheFirstSubManeuver) {
  const std::string text = R"(
    <MMAN="top">
      <MAC="sub" INIT="1">
        <MMAN="zero"> <TTRANS="always" JPM="END"> </MMAN>
        <MMAN="one"> <TTRANS="elapsed" SECONDS="0.2" JPM="zero"> </MMAN>
      </MAC>
      <TTRANS="done" JPM="END">
    </MMAN>)";
  const auto r = run_text(text, {.step = 100'000});
  EXPECT_EQ(times(r.events, "maneuver_enter", "top/one"), V{0});
  EXPECT_EQ(times(r.events, "maneuver_enter", "top/zero"), V{0.2_s});
  EXPECT_EQ(times(r.events, "action_end", "top"), V{0.3_s});
  EXPECT_EQ(r.result.mission_time, 0.4_s);
}

TEST(Structure, EndAtTopLevelEndsTheSequence) {
  const auto r = run_text(R"(<MMAN="a"> <TTRANS="elapsed" SECONDS="0.4" JPM="END"> </MMAN>)",
                          {.step = 100'000});
  EXPECT_EQ(lines(r.events, 0.4_s, 0.4_s),
            (L{"transition a elapsed END", "maneuver_exit a", "mission_end"}));
  EXPECT_EQ(r.events.back().result, "completed");
}

TEST(Structure, EndAtTopLevelHaltsNestedActionsDeepestFirst) {
  // A wait holding no list ends; a sub whose own maneuver is left halts its list first.
  const std::string text = R"(
    <MMAN="top">
      <MAC="sub"> <MMAN="s"> <MAC="wait" DURATION="5"></MAC> </MMAN> </MAC>
      <TTRANS="elapsed" SECONDS="0.2" JPM="END">
    </MMAN>)";
  const auto r = run_text(text, {.step = 100'000});
  EXPECT_EQ(lines(r.events, 0.2_s, 0.2_s),
            (L{"transition top elapsed END", "action_halt top/s wait", "maneuver_exit top/s",
               "action_halt top sub", "maneuver_exit top", "mission_end"}));
}

TEST(Structure, AbortHaltsEverythingAndEndsAborted) {
  const std::string text = R"(
    <MSEQ="one"> <MMAN="a"> <MAC="wait" DURATION="9"></MAC>
      <MAC="sub"> <MMAN="deep"> <TTRANS="elapsed" SECONDS="0.3" JPM="ABORT"> </MMAN> </MAC>
    </MMAN> </MSEQ>
    <MSEQ="two"> <MMAN="b"> <MAC="wait" DURATION="9"></MAC> </MMAN> </MSEQ>)";
  const auto r = run_text(text, {.step = 100'000});
  EXPECT_EQ(lines(r.events, 0.3_s, 0.3_s),
            (L{"transition a/deep elapsed ABORT", "maneuver_exit a/deep", "action_halt a wait",
               "action_halt a sub", "maneuver_exit a", "action_halt b wait", "maneuver_exit b",
               "mission_end"}));
  EXPECT_EQ(r.result.outcome, RunOutcome::Aborted);
  EXPECT_EQ(r.events.back().result, "aborted");
  EXPECT_EQ(r.result.mission_time, 0.3_s);
}

TEST(Structure, ParallelSequencesAreIndependent) {
  const std::string text = R"(
    <MSEQ="route">
      <MMAN="go"> <MAC="wait" DURATION="1"></MAC> <TTRANS="done" JPM="back"> </MMAN>
      <MMAN="back"> <TTRANS="elapsed" SECONDS="0.5" JPM="END" TIME="0.25"> </MMAN>
    </MSEQ>
    <MSEQ="arm">
      <MMAN="pick"> <TTRANS="elapsed" SECONDS="0.3" JPM="place" TIME="0.3"> </MMAN>
      <MMAN="place"> <TTRANS="elapsed" SECONDS="2" JPM="END"> </MMAN>
    </MSEQ>)";
  const auto r = run_text(text, {.step = 100'000});
  EXPECT_EQ(times(r.events, "transition", "go"), V{1_s});
  EXPECT_EQ(times(r.events, "transition", "back"), V{1.5_s});
  EXPECT_EQ(times(r.events, "transition", "pick"), V{0.3_s});
  EXPECT_EQ(times(r.events, "transition", "place"), V{2.3_s});
  for (const auto& e : r.events) {
    if (e.maneuver == "go" || e.maneuver == "back") {
      EXPECT_EQ(e.sequence, "route");
    }
    if (e.maneuver == "pick" || e.maneuver == "place") {
      EXPECT_EQ(e.sequence, "arm");
    }
  }
  EXPECT_EQ(r.result.outcome, RunOutcome::Completed);
  EXPECT_EQ(r.result.mission_time, 2.3_s);
}

TEST(Structure, TimeLimitEndsWithTimeoutAndHaltsRunningActions) {
  const auto r = run_text(R"(<MMAN="a"> <MAC="wait" DURATION="50"></MAC> </MMAN>)",
                          {.step = 100'000, .until = 2.05_s});
  EXPECT_EQ(r.result.outcome, RunOutcome::Timeout);
  EXPECT_EQ(r.result.mission_time, 2.05_s);
  EXPECT_EQ(lines(r.events, 2.05_s, 2.05_s),
            (L{"action_halt a wait", "maneuver_exit a", "mission_end"}));
}

TEST(Structure, NoProgressPossibleEndsFailed) {
  // Nothing runs and the maneuver has no transition: the mission can never move again.
  const auto r = run_text(R"(<MMAN="a"> <MAC="wait" DURATION="0.3"></MAC> </MMAN>)",
                          {.step = 100'000, .until = 100_s});
  EXPECT_EQ(r.result.outcome, RunOutcome::Failed);
  EXPECT_EQ(r.result.mission_time, 0.3_s);
  EXPECT_EQ(r.events.back().result, "failed");
}

TEST(Structure, DoneAndFailedWatchTheActionsOfTheirManeuver) {
  const std::string text = R"(
    <MMAN="a"> <MAC="wait" DURATION="0.2"></MAC> <MAC="wait" DURATION="0.4"></MAC>
               <TTRANS="done" JPM="b"> </MMAN>
    <MMAN="b"> <MAC="boom"></MAC> <MAC="wait" DURATION="9"></MAC>
               <TTRANS="ended" ACTION="boom" JPM="c"> </MMAN>
    <MMAN="c"> <MAC="boom_start"></MAC> <TTRANS="failed" JPM="END"> </MMAN>)";
  const auto r = run_text(text, {.step = 100'000});
  EXPECT_EQ(times(r.events, "transition", "a"), V{0.4_s});
  EXPECT_EQ(times(r.events, "transition", "b"), V{0.5_s});
  EXPECT_EQ(times(r.events, "transition", "c"), V{0.6_s});
  EXPECT_EQ(r.result.outcome, RunOutcome::CompletedWithFailures);
}

}  // namespace
}  // namespace manobra::mission::test
