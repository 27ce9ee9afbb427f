// Errors at run time, variables, the worker pool, determinism, services.
#include <thread>

#include "engine_util.h"

namespace manobra::mission::test {
namespace {

using V = std::vector<Micros>;

const Event* first(const std::vector<Event>& events, std::string_view kind) {
  for (const auto& e : events)
    if (e.event == kind) return &e;
  return nullptr;
}

TEST(Runtime, AThrowingActionFailsAndTheMissionGoesOnByItsTransitions) {
  const auto r = run_text(R"(
    <MMAN="a"> <MAC="boom"></MAC> <TTRANS="failed" JPM="b"> </MMAN>
    <MMAN="b"> <TTRANS="always" JPM="END"> </MMAN>)",
                          {.step = 100'000});
  const auto* err = first(r.events, "error");
  ASSERT_NE(err, nullptr);
  EXPECT_EQ(err->t, 0.5_s);
  EXPECT_EQ(err->action, "boom");
  EXPECT_NE(err->message.find("boom in step"), std::string::npos);
  EXPECT_EQ(times(r.events, "transition", "a"), V{0.5_s});
  EXPECT_EQ(r.result.outcome, RunOutcome::CompletedWithFailures);
  EXPECT_EQ(r.result.errors, 1u);
}

TEST(Runtime, AThrowingStartFailsTheAction) {
  const auto r = run_text(R"(
    <MMAN="a"> <MAC="boom_start"></MAC> <TTRANS="failed" JPM="END"> </MMAN>)",
                          {.step = 100'000});
  const auto* err = first(r.events, "error");
  ASSERT_NE(err, nullptr);
  EXPECT_EQ(err->t, 0);
  EXPECT_NE(err->message.find("boom in start"), std::string::npos);
  EXPECT_EQ(times(r.events, "transition"), V{0.1_s});
}

TEST(Runtime, AThrowingTestCountsAsFalseAndLaterTransitionsAreChecked) {
  const auto r = run_text(R"(
    <MMAN="a"> <TTRANS="boom" JPM="x" TIME="0.2"> <TTRANS="elapsed" SECONDS="0.3" JPM="END"> </MMAN>
    <MMAN="x"> <TTRANS="always" JPM="END"> </MMAN>)",
                          {.step = 100'000});
  EXPECT_EQ(times(r.events, "error"), V{0.2_s});
  EXPECT_EQ(first(r.events, "error")->transition, "boom");
  EXPECT_EQ(r.result.visited, std::vector<std::string>{"a"});
  EXPECT_EQ(r.result.mission_time, 0.3_s);
}

TEST(Runtime, ADurationVariableBeyondTheHorizonFailsTheActionInsteadOfWrapping) {
  // llround(s * 1e6) overflowed: the wait was over after one step and the mission moved on.
  for (const auto& [value, why] :
       {std::pair{"1e4000", "is not a finite number"},
        std::pair{"9223372036855", "is above 1000000000"}, std::pair{"-1", "is below 0"}}) {
    const auto r = run_text(std::string(R"(<VAR> {N="d" TYPE="long double" VAL=")") + value +
                                R"("} </VAR>
      <MMAN="a"> <MAC="wait" DURATION="$d"></MAC>
                 <TTRANS="failed" JPM="refused"> <TTRANS="done" JPM="END"> </MMAN>
      <MMAN="refused"> <TTRANS="always" JPM="END"> </MMAN>)",
                            {.step = 100'000});
    const auto* err = first(r.events, "error");
    ASSERT_NE(err, nullptr) << value;
    EXPECT_EQ(err->action, "wait");
    EXPECT_NE(err->message.find(std::string("<AV> parameter DURATION of wait: $d = ")),
              std::string::npos)
        << err->message;
    EXPECT_NE(err->message.find(why), std::string::npos) << err->message;
    EXPECT_EQ(r.result.visited, (std::vector<std::string>{"a", "refused"})) << value;
  }
}

TEST(Runtime, ASecondsVariableBeyondTheHorizonIsRefusedAndTheTestCountsAsFalse) {
  const auto r = run_text(R"(<VAR> {N="s" TYPE="long double" VAL="1e4000"} </VAR>
    <MMAN="a"> <TTRANS="elapsed" SECONDS="$s" JPM="wrapped">
               <TTRANS="elapsed" SECONDS="0.3" JPM="END"> </MMAN>
    <MMAN="wrapped"> <TTRANS="always" JPM="END"> </MMAN>)",
                          {.step = 100'000});
  const auto* err = first(r.events, "error");
  ASSERT_NE(err, nullptr);
  EXPECT_EQ(err->transition, "elapsed");
  EXPECT_NE(err->message.find("<AV> parameter SECONDS of elapsed: $s = "), std::string::npos)
      << err->message;
  EXPECT_EQ(r.result.visited, std::vector<std::string>{"a"});
  EXPECT_EQ(r.result.mission_time, 0.3_s);
}

TEST(Runtime, OutOfRangeSetIsRefusedAsAVAndTheRunContinues) {
  // y's value is only known at run time: 70000 does not fit an int (16 bits).
  const std::string text =
      R"(<VAR> {N="x" TYPE="int" VAL="5"} {N="y" TYPE="long int" VAL="70000"} </VAR>
    <MMAN="a"> <MAC="set" VAR="x" VAL="$y"></MAC> <TTRANS="failed" JPM="b"> </MMAN>
    <MMAN="b"> <MAC="set" VAR="x" VAL="-7"></MAC> <TTRANS="done" JPM="END"> </MMAN>)";
  const auto model = load(text, test_registry());
  ASSERT_TRUE(model);
  MissionRun run(*model, {.step = 100'000});
  RecordingSink rec;
  run.add_sink(rec);
  const auto result = run.run();
  const auto* err = first(rec.events(), "error");
  ASSERT_NE(err, nullptr);
  EXPECT_EQ(err->t, 0);
  EXPECT_EQ(err->message.rfind("<AV>", 0), 0u) << err->message;
  EXPECT_EQ(err->var, "x");
  EXPECT_EQ(err->value, "70000");
  const auto* set = first(rec.events(), "var_set");
  ASSERT_NE(set, nullptr);
  EXPECT_EQ(set->t, 0.1_s);
  EXPECT_EQ(set->value, "-7");
  EXPECT_EQ(result.outcome, RunOutcome::CompletedWithFailures);  // the refused set failed
  EXPECT_EQ(std::get<std::int64_t>(*run.variable("x")), -7);
}

TEST(Runtime, AFloatVariableHoldsAFloatAndComparesAsOne) {
  const std::string text =
      R"(<VAR> {N="f" TYPE="float" VAL="16777217"} {N="g" TYPE="float" VAL="0"} </VAR>
    <MMAN="a"> <MAC="set" VAR="g" VAL="0.1"></MAC>
      <TTRANS="var" VAR="g" OP="==" VALUE="0.1" JPM="b"> </MMAN>
    <MMAN="b"> <TTRANS="var" VAR="f" OP="==" VALUE="16777217" JPM="END"> </MMAN>)";
  const auto model = load(text, test_registry());
  ASSERT_TRUE(model);
  MissionRun run(*model, {.step = 100'000});
  RecordingSink rec;
  run.add_sink(rec);
  const auto result = run.run();
  EXPECT_EQ(std::get<long double>(*run.variable("f")), 16777216.0L);
  EXPECT_EQ(std::get<long double>(*run.variable("g")), static_cast<long double>(0.1F));
  const auto* set = first(rec.events(), "var_set");
  ASSERT_NE(set, nullptr);
  EXPECT_EQ(set->value, "0.1");  // the float's shortest form
  // 0.1f is not the long double 0.1, nor 2^24 + 1 a float: both compare in the float's type.
  EXPECT_EQ(result.outcome, RunOutcome::Completed);
  EXPECT_EQ(result.visited, (std::vector<std::string>{"a", "b"}));
}

TEST(Runtime, VarTransitionComparesTheCurrentValue) {
  const auto r = run_text(R"(<VAR> {N="n" TYPE="unsigned char" VAL="0"} </VAR>
    <MMAN="a"> <TTRANS="yes" EXEC="1" TIME="0.1"> <TTRANS="var" VAR="n" OP=">=" VALUE="3" JPM="END"> </MMAN>)",
                          {.step = 100'000});
  // n becomes 1, 2, 3 at 0.1, 0.2, 0.3; var is checked after yes in file order.
  EXPECT_EQ(times(r.events, "transition"), V{0.3_s});
}

TEST(Runtime, ALongRunningActionDoesNotDelayTransitionChecks) {
  // The job is 5 s of virtual work; checks every 0.1 s go on, and elapsed leaves at 1.0.
  const auto r = run_text(R"(<VAR> {N="n" TYPE="int" VAL="0"} </VAR>
    <MMAN="a"> <MAC="slow" JOB="5" WALL_MS="30"></MAC> <TTRANS="no" EXEC="2" TIME="0.1">
               <TTRANS="elapsed" SECONDS="1" JPM="END"> </MMAN>)",
                          {.step = 100'000});
  const auto checks = times(r.events, "exec");
  ASSERT_EQ(checks.size(), 10u);
  for (std::size_t k = 0; k < checks.size(); ++k) EXPECT_EQ(checks[k], Micros(k + 1) * 100'000);
  EXPECT_EQ(times(r.events, "action_halt"), V{1_s});
  EXPECT_TRUE(times(r.events, "job_done").empty());
}

TEST(Runtime, AJobBecomesVisibleAtItsCostRoundedUpToSteps) {
  const auto r = run_text(R"(
    <MMAN="a"> <MAC="slow" JOB="0.45" WALL_MS="10"></MAC> <TTRANS="done" JPM="END"> </MMAN>)",
                          {.step = 100'000});
  EXPECT_EQ(times(r.events, "job_done"), V{0.5_s});
  EXPECT_EQ(times(r.events, "action_end"), V{0.5_s});
  EXPECT_EQ(first(r.events, "action_end")->status, "succeeded");
}

TEST(Runtime, SimulatedRunsAreByteIdentical) {
  const std::string text = R"(<VAR> {N="n" TYPE="int" VAL="0"} </VAR>
    <MSEQ="one">
      <MMAN="a"> <MAC="slow" JOB="0.3" WALL_MS="15"></MAC> <MAC="slow" JOB="0.2" WALL_MS="1"></MAC>
                 <TTRANS="yes" EXEC="1" TIME="0.07"> <TTRANS="done" JPM="b"> </MMAN>
      <MMAN="b"> <MAC="sub"> <MMAN="s"> <MAC="boom"></MAC> <TTRANS="failed" JPM="END"> </MMAN> </MAC>
                 <TTRANS="done" JPM="END"> </MMAN>
    </MSEQ>
    <MSEQ="two"> <MMAN="c"> <TTRANS="elapsed" SECONDS="1.234567" TIME="1.234567" JPM="END"> </MMAN> </MSEQ>)";
  const auto a = run_text(text, {.step = 10'000, .seed = 7});
  const auto b = run_text(text, {.step = 10'000, .seed = 7});
  EXPECT_GT(a.jsonl.size(), 1000u);
  EXPECT_EQ(a.jsonl, b.jsonl);
  EXPECT_NE(a.jsonl.find("{\"t\":1.234567,\"event\":\"transition\""), std::string::npos);
}

TEST(Runtime, StopRequestEndsAborted) {
  const auto model =
      load(R"(<MMAN="a"> <MAC="wait" DURATION="100"></MAC> </MMAN>)", test_registry());
  ASSERT_TRUE(model);
  MissionRun run(*model, {.step = 100'000});
  run.start();
  for (int i = 0; i < 5; ++i) ASSERT_EQ(run.step_once(), StepStatus::Running);
  run.request_stop();
  EXPECT_EQ(run.step_once(), StepStatus::Finished);
  EXPECT_EQ(run.result().outcome, RunOutcome::Aborted);
  EXPECT_EQ(run.result().mission_time, 0.5_s);
}

struct Battery {
  static constexpr std::string_view kServiceName = "test.battery";
  int percent = 17;
};

TEST(Runtime, ServicesReachActionsOfTheirRunOnly) {
  Registry reg = test_registry();
  TransitionEntry low;
  low.name = "low_battery";
  struct Low final : Condition {
    bool test(Context& ctx) override {
      const auto* b = ctx.service<Battery>();
      return b && b->percent < 20;
    }
  };
  low.factory = [] { return std::make_unique<Low>(); };
  reg.add_transition(low);
  const std::string text = R"(<MMAN="a"> <TTRANS="low_battery" JPM="END">
                                <TTRANS="elapsed" SECONDS="1" JPM="ABORT"> </MMAN>)";
  Battery battery;
  Services services;
  services.provide(battery);
  const auto with = run_text(text, {.step = 100'000, .services = &services}, &reg);
  EXPECT_EQ(with.result.outcome, RunOutcome::Completed);
  const auto without = run_text(text, {.step = 100'000}, &reg);
  EXPECT_EQ(without.result.outcome, RunOutcome::Aborted);
}

TEST(Runtime, SeveralRunsOfOneModelAtOnceShareNothing) {
  const auto model = load(R"(<VAR> {N="n" TYPE="int" VAL="0"} </VAR>
    <MMAN="a"> <TTRANS="yes" EXEC="1"> <TTRANS="var" VAR="n" OP="==" VALUE="50" JPM="END"> </MMAN>)",
                          test_registry());
  ASSERT_TRUE(model);
  WorkerPool pool(2);
  std::vector<RunResult> results(4);
  std::vector<std::thread> threads;
  for (auto& res : results)
    threads.emplace_back([&] { res = MissionRun(*model, {.step = 1000, .workers = &pool}).run(); });
  for (auto& t : threads) t.join();
  for (const auto& res : results) {
    EXPECT_EQ(res.outcome, RunOutcome::Completed);
    EXPECT_EQ(res.mission_time, 50'000);
  }
}

}  // namespace
}  // namespace manobra::mission::test
