// Outcomes mean what they say: done is success, failed is failure, ended is either; a run that
// reached END after an action failed says so, and lists what failed.
#include "engine_util.h"

namespace manobra::mission::test {
namespace {

using V = std::vector<Micros>;
using Names = std::vector<std::string>;

const Event* last(const std::vector<Event>& events, std::string_view kind) {
  for (auto it = events.rbegin(); it != events.rend(); ++it)
    if (it->event == kind) return &*it;
  return nullptr;
}

/// The maneuvers `next` and `recover`, each leaving for END at once.
constexpr const char* kTails = R"(
    <MMAN="next"> <TTRANS="always" JPM="END"> </MMAN>
    <MMAN="recover"> <TTRANS="always" JPM="END"> </MMAN>)";

TEST(Outcomes, DoneBeforeFailedInTheFileNeverTurnsAFailureIntoSuccess) {
  // boom_start fails at 0; both transitions are first checked at 0.1, done first.
  const auto r = run_text(std::string(R"(
    <MMAN="a"> <MAC="boom_start"></MAC> <TTRANS="done" JPM="next"> <TTRANS="failed" JPM="recover">
    </MMAN>)") + kTails,
                          {.step = 100'000});
  EXPECT_EQ(r.result.visited, (Names{"a", "recover"}));
  EXPECT_EQ(times(r.events, "transition", "a"), V{0.1_s});
  EXPECT_EQ(r.result.outcome, RunOutcome::CompletedWithFailures);
}

TEST(Outcomes, DoneNamingAFailedActionIsFalseAndNamingASucceededOneIsTrue) {
  const auto r = run_text(std::string(R"(
    <MMAN="a"> <MAC="boom_start"></MAC> <MAC="wait" DURATION="0.3"></MAC>
      <TTRANS="done" ACTION="boom_start" JPM="next"> <TTRANS="done" ACTION="wait" JPM="recover">
    </MMAN>)") + kTails,
                          {.step = 100'000});
  EXPECT_EQ(r.result.visited, (Names{"a", "recover"}));
  EXPECT_EQ(times(r.events, "transition", "a"), V{0.3_s});
}

TEST(Outcomes, DoneHoldsWhenEveryActionSucceeded) {
  const auto r = run_text(std::string(R"(
    <MMAN="a"> <MAC="wait" DURATION="0.2"></MAC> <MAC="wait" DURATION="0.3"></MAC>
      <TTRANS="done" JPM="next"> <TTRANS="failed" JPM="recover"> </MMAN>)") +
                              kTails,
                          {.step = 100'000});
  EXPECT_EQ(r.result.visited, (Names{"a", "next"}));
  EXPECT_EQ(times(r.events, "transition", "a"), V{0.3_s});
  EXPECT_EQ(r.result.outcome, RunOutcome::Completed);
  EXPECT_EQ(r.result.failed_actions, 0u);
  EXPECT_TRUE(r.result.failures.empty());
  EXPECT_EQ(r.jsonl.find("failed_actions"), std::string::npos) << r.jsonl;
  EXPECT_EQ(last(r.events, "mission_end")->message, "every sequence reached END");
}

TEST(Outcomes, EndedHoldsOnceEveryActionEndedWhateverTheOutcome) {
  // While wait runs, ended is false although boom_start has failed; ACTION= looks at one.
  const auto all = run_text(std::string(R"(
    <MMAN="a"> <MAC="boom_start"></MAC> <MAC="wait" DURATION="0.3"></MAC>
      <TTRANS="ended" JPM="next"> </MMAN>)") +
                                kTails,
                            {.step = 100'000});
  EXPECT_EQ(all.result.visited, (Names{"a", "next"}));
  EXPECT_EQ(times(all.events, "transition", "a"), V{0.3_s});
  const auto one = run_text(std::string(R"(
    <MMAN="a"> <MAC="boom_start"></MAC> <MAC="wait" DURATION="0.3"></MAC>
      <TTRANS="ended" ACTION="boom_start" JPM="next"> </MMAN>)") +
                                kTails,
                            {.step = 100'000});
  EXPECT_EQ(times(one.events, "transition", "a"), V{0.1_s});
  const auto ok = run_text(std::string(R"(
    <MMAN="a"> <MAC="wait" DURATION="0.2"></MAC> <TTRANS="ended" JPM="next"> </MMAN>)") +
                               kTails,
                           {.step = 100'000});
  EXPECT_EQ(times(ok.events, "transition", "a"), V{0.2_s});
  EXPECT_EQ(ok.result.outcome, RunOutcome::Completed);
}

TEST(Outcomes, FailedHoldsAsSoonAsOneFailsWhileOthersStillRun) {
  const auto r = run_text(std::string(R"(
    <MMAN="a"> <MAC="wait" DURATION="5"></MAC> <MAC="boom"></MAC>
      <TTRANS="ended" JPM="next"> <TTRANS="done" JPM="next"> <TTRANS="failed" JPM="recover">
    </MMAN>)") + kTails,
                          {.step = 100'000});
  EXPECT_EQ(r.result.visited, (Names{"a", "recover"}));
  EXPECT_EQ(times(r.events, "transition", "a"), V{0.5_s});  // boom throws in its step at 0.5
  EXPECT_EQ(times(r.events, "action_halt", "a"), V{0.5_s});
}

TEST(Outcomes, EndReachedAfterAFailureIsCompletedWithFailuresAndListsWhatFailed) {
  const auto r = run_text(R"(
    <MMAN="a"> <MAC="sub"> <MMAN="s"> <MAC="boom"></MAC> <TTRANS="failed" JPM="END"> </MMAN> </MAC>
      <TTRANS="done" JPM="b"> </MMAN>
    <MMAN="b"> <MAC="boom_start"></MAC> <TTRANS="ended" JPM="END"> </MMAN>)",
                          {.step = 100'000});
  EXPECT_EQ(r.result.outcome, RunOutcome::CompletedWithFailures);
  EXPECT_EQ(outcome_name(r.result.outcome), "completed with failures");
  ASSERT_EQ(r.result.failed_actions, 2u);
  ASSERT_EQ(r.result.failures.size(), 2u);
  EXPECT_EQ(r.result.failures[0].t, 0.5_s);
  EXPECT_EQ(r.result.failures[0].maneuver, "a/s");
  EXPECT_EQ(r.result.failures[0].action, "boom");
  EXPECT_EQ(r.result.failures[1].maneuver, "b");
  EXPECT_EQ(r.result.failures[1].action, "boom_start");
  const auto* end = last(r.events, "mission_end");
  ASSERT_NE(end, nullptr);
  EXPECT_EQ(end->result, "completed with failures");
  const std::string listed = "boom in a/s at 0.5 s, boom_start in b at 0.6 s";
  EXPECT_EQ(failures_text(r.result), listed);
  EXPECT_EQ(end->message, "every sequence reached END; 2 actions failed: " + listed);
  EXPECT_NE(r.jsonl.find("\"result\":\"completed with failures\",\"message\":\"every sequence "
                         "reached END; 2 actions failed: " +
                         listed + "\",\"failed_actions\":2}"),
            std::string::npos)
      << r.jsonl;
}

TEST(Outcomes, TheListIsBoundedAndCountsTheRest) {
  // a fails at each entry and re-enters itself, 12 times, until n (bumped by yes) reaches 12.
  const auto r = run_text(R"(<VAR> {N="n" TYPE="int" VAL="0"} </VAR>
    <MMAN="a"> <MAC="boom_start"></MAC> <TTRANS="yes" EXEC="1" TIME="0.1">
      <TTRANS="var" VAR="n" OP=">=" VALUE="12" JPM="END"> <TTRANS="failed" JPM="a"> </MMAN>)",
                          {.step = 100'000});
  EXPECT_EQ(r.result.outcome, RunOutcome::CompletedWithFailures);
  EXPECT_EQ(r.result.failed_actions, 12u);
  EXPECT_EQ(r.result.failures.size(), kListedFailures);
  const auto* end = last(r.events, "mission_end");
  ASSERT_NE(end, nullptr);
  EXPECT_NE(end->message.find("; 12 actions failed: boom_start in a at 0 s, "), std::string::npos)
      << end->message;
  EXPECT_NE(end->message.find("boom_start in a at 0.9 s and 2 more"), std::string::npos)
      << end->message;
}

TEST(Outcomes, OtherEndsKeepTheirResultAndStillListWhatFailed) {
  const auto stuck = run_text(R"(<MMAN="a"> <MAC="boom_start"></MAC> </MMAN>)", {.step = 100'000});
  EXPECT_EQ(stuck.result.outcome, RunOutcome::Failed);
  EXPECT_EQ(stuck.result.failed_actions, 1u);
  EXPECT_EQ(last(stuck.events, "mission_end")->message,
            "no action is running and no transition can leave the maneuvers; 1 action failed: "
            "boom_start in a at 0 s");
  const auto timeout = run_text(R"(
    <MMAN="a"> <MAC="boom_start"></MAC> <MAC="wait" DURATION="9"></MAC> </MMAN>)",
                                {.step = 100'000, .until = 1_s});
  EXPECT_EQ(timeout.result.outcome, RunOutcome::Timeout);
  EXPECT_EQ(last(timeout.events, "mission_end")->message,
            "the time limit came first; 1 action failed: boom_start in a at 0 s");
  const auto aborted = run_text(R"(
    <MMAN="a"> <MAC="boom_start"></MAC> <TTRANS="failed" JPM="ABORT"> </MMAN>)",
                                {.step = 100'000});
  EXPECT_EQ(aborted.result.outcome, RunOutcome::Aborted);
  EXPECT_EQ(aborted.result.failed_actions, 1u);
}

TEST(Outcomes, ARunLeftWithTransitionsWatchingEndedActionsEndsFailedInsteadOfWaiting) {
  // boom_start fails at 0, wait ends at 0.3: done (untimed) and failed ACTION=wait (every 0.5 s)
  // can never fire again; each is checked once more (0.4 and 0.5), then the run ends.
  const auto r = run_text(R"(
    <MMAN="a"> <MAC="boom_start"></MAC> <MAC="wait" DURATION="0.3"></MAC>
      <TTRANS="done" JPM="END"> <TTRANS="failed" ACTION="wait" JPM="END" TIME="0.5"> </MMAN>)",
                          {.step = 100'000});
  EXPECT_EQ(r.result.outcome, RunOutcome::Failed);
  EXPECT_EQ(r.result.mission_time, 0.5_s);
  EXPECT_EQ(last(r.events, "mission_end")->message,
            "no action is running and the transitions left watch only actions that have ended; "
            "1 action failed: boom_start in a at 0 s");
  // A transition that watches more (time here) keeps the run going until it fires.
  const auto timed = run_text(R"(
    <MMAN="a"> <MAC="boom_start"></MAC> <TTRANS="done" JPM="END">
      <TTRANS="elapsed" SECONDS="2" JPM="b"> </MMAN>
    <MMAN="b"> <TTRANS="always" JPM="END"> </MMAN>)",
                              {.step = 100'000});
  EXPECT_EQ(timed.result.outcome, RunOutcome::CompletedWithFailures);
  EXPECT_EQ(timed.result.mission_time, 2.1_s);
}

TEST(Outcomes, AHaltedActionHasNotFailed) {
  const auto r = run_text(R"(
    <MMAN="a"> <MAC="wait" DURATION="5"></MAC> <TTRANS="elapsed" SECONDS="0.2" JPM="END"> </MMAN>)",
                          {.step = 100'000});
  EXPECT_EQ(times(r.events, "action_halt"), V{0.2_s});
  EXPECT_EQ(r.result.outcome, RunOutcome::Completed);
  EXPECT_EQ(r.result.failed_actions, 0u);
}

}  // namespace
}  // namespace manobra::mission::test
