// When transitions are checked and actions stepped: exact times in simulated time.
#include "engine_util.h"

namespace manobra::mission::test {
namespace {

using V = std::vector<Micros>;

TEST(Schedule, TimePeriodCountsFromManeuverEntry) {
  // b is entered at 1.2 (the wait ends at the step at 1.2); TIME=0.5 checks at 1.7, 2.2, …
  const auto r = run_text(R"(<VAR> {N="n" TYPE="int" VAL="0"} </VAR>
    <MMAN="a"> <MAC="wait" DURATION="1.2"></MAC> <TTRANS="done" JPM="b"> </MMAN>
    <MMAN="b"> <TTRANS="no" EXEC="2" TIME="0.5">
               <TTRANS="elapsed" SECONDS="2" JPM="END" TIME="0.5"> </MMAN>)",
                          {.step = 100'000});
  EXPECT_EQ(times(r.events, "maneuver_enter", "b"), V{1.2_s});
  EXPECT_EQ(times(r.events, "exec"), (V{1.7_s, 2.2_s, 2.7_s, 3.2_s}));
  EXPECT_EQ(times(r.events, "transition", "b"), V{3.2_s});
  EXPECT_EQ(r.result.outcome, RunOutcome::Completed);
  EXPECT_EQ(r.result.mission_time, 3.2_s);
}

TEST(Schedule, PeriodsDoNotDrift) {
  // 0.1 is not exact in binary; integer microseconds keep the 100th check at exactly 10.0.
  const auto r = run_text(R"(<VAR> {N="n" TYPE="int" VAL="0"} </VAR>
    <MMAN="a"> <TTRANS="no" EXEC="2" TIME="0.1">
               <TTRANS="elapsed" SECONDS="10" JPM="END" TIME="0.1"> </MMAN>)",
                          {.step = 10'000});
  const auto checks = times(r.events, "exec");
  ASSERT_EQ(checks.size(), 100u);
  for (std::size_t k = 0; k < checks.size(); ++k) EXPECT_EQ(checks[k], Micros(k + 1) * 100'000);
  EXPECT_EQ(r.result.mission_time, 10_s);
  EXPECT_EQ(r.events.back().event, "mission_end");
}

TEST(Schedule, DueTimesOffTheStepGridAreCheckedExactly) {
  // Step 0.03 s; TIME=0.1 is still checked at 0.1, 0.2, 0.3 (not at the next step).
  const auto r = run_text(R"(<VAR> {N="n" TYPE="int" VAL="0"} </VAR>
    <MMAN="a"> <TTRANS="no" EXEC="2" TIME="0.1">
               <TTRANS="elapsed" SECONDS="0.3" JPM="END" TIME="0.1"> </MMAN>)",
                          {.step = 30'000});
  EXPECT_EQ(times(r.events, "exec"), (V{0.1_s, 0.2_s, 0.3_s}));
  EXPECT_EQ(r.result.mission_time, 0.3_s);
}

TEST(Schedule, UntimedTransitionsAreCheckedAtEveryStep) {
  const auto r = run_text(R"(<VAR> {N="n" TYPE="int" VAL="0"} </VAR>
    <MMAN="a"> <TTRANS="no" EXEC="2"> <TTRANS="elapsed" SECONDS="1" JPM="END"> </MMAN>)",
                          {.step = 250'000});
  EXPECT_EQ(times(r.events, "exec"), (V{0.25_s, 0.5_s, 0.75_s, 1_s}));
}

TEST(Schedule, ActionsAreSteppedBeforeTransitionsAtTheSameInstant) {
  // A wait of 1 s entered at 0 satisfies a done checked at exactly 1.
  const auto r = run_text(R"(
    <MMAN="a"> <MAC="wait" DURATION="1"></MAC> <TTRANS="done" JPM="END" TIME="1"> </MMAN>)",
                          {.step = 100'000});
  EXPECT_EQ(times(r.events, "action_end"), V{1_s});
  EXPECT_EQ(times(r.events, "transition"), V{1_s});
  EXPECT_EQ(r.result.outcome, RunOutcome::Completed);
}

TEST(Schedule, ElapsedIsTrueAtExactlySeconds) {
  const auto r = run_text(R"(
    <MMAN="a"> <TTRANS="always" JPM="b"> </MMAN>
    <MMAN="b"> <TTRANS="elapsed" SECONDS="0.7" JPM="END"> </MMAN>)",
                          {.step = 100'000});
  EXPECT_EQ(times(r.events, "maneuver_enter", "b"), V{0.1_s});
  EXPECT_EQ(times(r.events, "transition", "b"), V{0.8_s});
}

TEST(Schedule, AManeuverEnteredAtAnInstantIsFirstCheckedAfterIt) {
  // always → b → always → c: one hop per step, never two in one instant.
  const auto r = run_text(R"(
    <MMAN="a"> <TTRANS="always" JPM="b"> </MMAN>
    <MMAN="b"> <TTRANS="always" JPM="c"> </MMAN>
    <MMAN="c"> <TTRANS="always" JPM="END"> </MMAN>)",
                          {.step = 100'000});
  EXPECT_EQ(times(r.events, "transition"), (V{0.1_s, 0.2_s, 0.3_s}));
  EXPECT_EQ(r.result.visited, (std::vector<std::string>{"a", "b", "c"}));
}

TEST(Schedule, FileOrderAndFirstTrueWins) {
  const auto r = run_text(R"(<VAR> {N="n" TYPE="int" VAL="0"} </VAR>
    <MMAN="a"> <TTRANS="no" JPM="x" EXEC="2"> <TTRANS="yes" EXEC="1">
               <TTRANS="yes" JPM="b" EXEC="1"> <TTRANS="yes" JPM="x" EXEC="1"> </MMAN>
    <MMAN="b"> <TTRANS="always" JPM="END"> </MMAN>
    <MMAN="x"> <TTRANS="always" JPM="END"> </MMAN>)",
                          {.step = 100'000});
  EXPECT_EQ(
      lines(r.events, 0.1_s, 0.1_s),
      (std::vector<std::string>{"exec a no false", "var_set a no", "exec a yes true",
                                "var_set a yes", "exec a yes true", "var_set a yes",
                                "transition a yes b", "maneuver_exit a", "maneuver_enter b"}));
  EXPECT_EQ(r.result.visited, (std::vector<std::string>{"a", "b"}));
}

struct ExecCase {
  const char* transition;
  int mode;
  bool runs;
  friend std::ostream& operator<<(std::ostream& out, const ExecCase& c) {
    return out << c.transition << " EXEC=" << c.mode;
  }
};

class ExecModes : public ::testing::TestWithParam<ExecCase> {};

TEST_P(ExecModes, ExecuteFunctionRunsPerMode) {
  const auto& c = GetParam();
  // EXEC 0 needs a jump to be meaningful; `yes` then leaves for x at 0.5.
  const std::string jump = c.mode == 0 ? " JPM=\"x\"" : "";
  const std::string text = std::string(R"(<VAR> {N="n" TYPE="int" VAL="0"} </VAR>
    <MMAN="a"> <TTRANS=")") +
                           c.transition + "\" EXEC=\"" + std::to_string(c.mode) + "\"" + jump +
                           R"( TIME="0.5"> <TTRANS="elapsed" SECONDS="1" JPM="END"> </MMAN>
    <MMAN="x"> <TTRANS="always" JPM="END"> </MMAN>)";
  const auto r = run_text(text, {.step = 100'000});
  if (c.runs) {
    EXPECT_EQ(times(r.events, "exec"), (V{0.5_s, 1_s}));
    EXPECT_EQ(times(r.events, "var_set"), (V{0.5_s, 1_s}));
  } else {
    EXPECT_TRUE(times(r.events, "exec").empty());
    EXPECT_TRUE(times(r.events, "var_set").empty());
  }
  EXPECT_EQ(r.result.outcome, RunOutcome::Completed);
}

INSTANTIATE_TEST_SUITE_P(Modes, ExecModes,
                         ::testing::Values(ExecCase{"yes", 0, false}, ExecCase{"no", 0, false},
                                           ExecCase{"yes", 1, true}, ExecCase{"no", 1, false},
                                           ExecCase{"yes", 2, false}, ExecCase{"no", 2, true}),
                         [](const ::testing::TestParamInfo<ExecCase>& info) {
                           return std::string(info.param.transition) + "_exec" +
                                  std::to_string(info.param.mode);
                         });

TEST(Schedule, ExecWithoutJumpNeverLeaves) {
  const auto r = run_text(R"(<VAR> {N="n" TYPE="int" VAL="0"} </VAR>
    <MMAN="a"> <TTRANS="yes" EXEC="1" TIME="0.2"> <TTRANS="elapsed" SECONDS="1" JPM="END"> </MMAN>)",
                          {.step = 100'000});
  EXPECT_EQ(times(r.events, "exec").size(), 5u);
  EXPECT_EQ(times(r.events, "transition"), V{1_s});
}

}  // namespace
}  // namespace manobra::mission::test
