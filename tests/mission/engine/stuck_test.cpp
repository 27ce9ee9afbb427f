// Calls that never return: with a call limit the engine reports them, abandons them and goes on.
// The stuck calls here block until the test releases them, so no thread outlives its test.
#include <chrono>
#include <condition_variable>
#include <mutex>
#include <thread>

#include "engine_util.h"

namespace manobra::mission::test {
namespace {

using V = std::vector<Micros>;

/// What the stuck entries block on, and what they did.
struct Latch {
  std::mutex mutex;
  std::condition_variable cv;
  bool open = false;
  std::atomic<int> calls{0};      ///< calls that blocked
  std::atomic<int> destroyed{0};  ///< stuck objects destroyed
  void block() {
    ++calls;
    std::unique_lock lock(mutex);
    cv.wait(lock, [&] { return open; });
  }
  void release() {
    {
      std::lock_guard lock(mutex);
      open = true;
    }
    cv.notify_all();
  }
};

/// Blocks in `where` (start, step or halt); once released, tries to use the run.
class StuckAction final : public Action {
 public:
  StuckAction(std::shared_ptr<Latch> latch, int where) : latch_(std::move(latch)), where_(where) {}
  ~StuckAction() override { ++latch_->destroyed; }
  void start(Context& ctx) override { stick(ctx, 0); }
  ActionStatus step(Context& ctx) override {
    stick(ctx, 1);
    return ActionStatus::Running;
  }
  void halt(Context& ctx) override { stick(ctx, 2); }

 private:
  void stick(Context& ctx, int where) {
    if (where != where_) return;
    latch_->block();
    ctx.note("late", "after the call was abandoned");
    ctx.set_variable("n", Scalar(std::int64_t{99}));
  }
  std::shared_ptr<Latch> latch_;
  int where_;
};

/// Notes a `tick` at every step (shows that stepping goes on).
class Tick final : public Action {
 public:
  void start(Context&) override {}
  ActionStatus step(Context& ctx) override {
    ctx.note("tick", "");
    return ActionStatus::Running;
  }
  void halt(Context&) override {}
};

class StuckTest final : public Condition {
 public:
  explicit StuckTest(std::shared_ptr<Latch> latch) : latch_(std::move(latch)) {}
  bool test(Context&) override {
    latch_->block();
    return true;
  }

 private:
  std::shared_ptr<Latch> latch_;
};

class Never final : public Condition {
 public:
  bool test(Context&) override { return false; }
};

Registry stuck_registry(const std::shared_ptr<Latch>& latch) {
  Registry reg = test_registry();
  const char* names[] = {"stuck_start", "stuck_step", "stuck_halt"};
  for (int where = 0; where < 3; ++where) {
    ActionEntry e;
    e.name = names[where];
    e.factory = [latch, where] { return std::make_unique<StuckAction>(latch, where); };
    reg.add_action(e);
  }
  ActionEntry tick;
  tick.name = "tick";
  tick.factory = [] { return std::make_unique<Tick>(); };
  reg.add_action(tick);
  TransitionEntry st;
  st.name = "stuck_test";
  st.factory = [latch] { return std::make_unique<StuckTest>(latch); };
  reg.add_transition(st);
  TransitionEntry ex;
  ex.name = "stuck_exec";
  ex.factory = [] { return std::make_unique<Never>(); };
  ex.execute = [latch](Context&) { latch->block(); };
  reg.add_transition(ex);
  return reg;
}

std::vector<const Event*> all(const std::vector<Event>& events, std::string_view kind) {
  std::vector<const Event*> out;
  for (const auto& e : events)
    if (e.event == kind) out.push_back(&e);
  return out;
}

std::string field(const Event& e, std::string_view key) {
  for (const auto& f : e.fields)
    if (f.key == key && std::holds_alternative<std::string>(f.value))
      return std::get<std::string>(f.value);
  return {};
}

/// One run of `text` with the stuck registry; releases the stuck calls at the end and checks
/// that they touched nothing of the run afterwards and that their objects were kept.
class Stuck : public ::testing::Test {
 protected:
  void run(const std::string& text, RunOptions options, bool realtime = true) {
    registry_ = stuck_registry(latch_);
    model_ = load(text, registry_);
    ASSERT_TRUE(model_);
    if (realtime) options.clock = &clock_;
    run_ = std::make_unique<MissionRun>(*model_, options);
    run_->add_sink(rec_);
    live_.store(run_.get());
    result_ = run_->run();
  }
  void TearDown() override {
    if (!run_) return;
    const auto before = rec_.events().size();
    const auto still = run_->calls_still_running();
    EXPECT_EQ(still, static_cast<std::uint64_t>(latch_->calls.load()));
    latch_->release();
    for (int i = 0; i < 500 && run_->calls_still_running() > 0; ++i)
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
    EXPECT_EQ(run_->calls_still_running(), 0u);
    // Returned after being abandoned: nothing they asked of the run reached it.
    EXPECT_EQ(rec_.events().size(), before);
    EXPECT_FALSE(run_->variable("n") && std::get<std::int64_t>(*run_->variable("n")) == 99);
    run_.reset();
    // The objects of abandoned calls are never destroyed (their thread may still use them).
    EXPECT_EQ(latch_->destroyed.load(), 0);
  }
  const std::vector<Event>& events() const { return rec_.events(); }

  std::shared_ptr<Latch> latch_ = std::make_shared<Latch>();
  Registry registry_;
  std::optional<MissionModel> model_;
  RealTimeClock clock_;
  RecordingSink rec_;
  std::unique_ptr<MissionRun> run_;
  std::atomic<MissionRun*> live_{nullptr};  ///< for other threads
  RunResult result_;
};

constexpr const char* kVars = R"(<VAR> {N="n" TYPE="int" VAL="0"} </VAR>)";

TEST_F(Stuck, AStepThatNeverReturnsFailsItsActionAndTheRealTimeRunGoesOn) {
  run(std::string(kVars) + R"(
    <MSEQ="s1"> <MMAN="a"> <MAC="stuck_step"></MAC> <TTRANS="failed" JPM="b"> </MMAN>
                <MMAN="b"> <TTRANS="elapsed" SECONDS="0.4" JPM="END"> </MMAN> </MSEQ>
    <MSEQ="s2"> <MMAN="c"> <MAC="tick"></MAC> <TTRANS="no" EXEC="2" TIME="0.1" JPM="ABORT">
                <TTRANS="elapsed" SECONDS="0.6" JPM="END"> </MMAN> </MSEQ>)",
      {.step = 20'000, .call_limit = 200'000});
  const auto overruns = all(events(), "call_overrun");
  ASSERT_EQ(overruns.size(), 1u);
  EXPECT_EQ(overruns[0]->t, 0.02_s);
  EXPECT_EQ(overruns[0]->action, "stuck_step");
  EXPECT_EQ(field(*overruns[0], "call"), "step");
  EXPECT_EQ(overruns[0]->message,
            "step of action stuck_step has not returned after 0.2 s (the call limit): "
            "abandoned; the action fails and is never called again");
  // The action failed at once, and its maneuver's transitions saw it.
  const auto ends = all(events(), "action_end");
  ASSERT_FALSE(ends.empty());
  EXPECT_EQ(ends[0]->action, "stuck_step");
  EXPECT_EQ(ends[0]->status, "failed");
  EXPECT_EQ(times(events(), "transition", "a"), V{0.02_s});
  // The other sequence kept stepping and checking at its times, and the mission ended.
  EXPECT_EQ(times(events(), "tick").size(), 30u);
  EXPECT_EQ(times(events(), "exec"), (V{0.1_s, 0.2_s, 0.3_s, 0.4_s, 0.5_s, 0.6_s}));
  EXPECT_EQ(result_.outcome, RunOutcome::CompletedWithFailures);
  EXPECT_EQ(result_.mission_time, 0.6_s);
  EXPECT_EQ(result_.overruns, 1u);
  EXPECT_EQ(result_.errors, 1u);
  EXPECT_LT(result_.wall_time, 10 * kMicrosPerSecond);  // not frozen (it took about 0.8 s)
}

TEST_F(Stuck, AStartThatNeverReturnsFailsItsAction) {
  run(R"(<MMAN="a"> <MAC="stuck_start"></MAC> <MAC="tick"></MAC> <TTRANS="failed" JPM="END">
         </MMAN>)",
      {.step = 50'000, .call_limit = 100'000});
  ASSERT_EQ(all(events(), "call_overrun").size(), 1u);
  EXPECT_EQ(field(*all(events(), "call_overrun")[0], "call"), "start");
  EXPECT_EQ(times(events(), "action_start"), (V{0, 0}));  // tick started after it
  EXPECT_EQ(result_.outcome, RunOutcome::CompletedWithFailures);
  EXPECT_EQ(result_.mission_time, 0.05_s);
}

TEST_F(Stuck, ATestThatNeverReturnsCountsAsFalseAndIsNotMadeAgain) {
  run(std::string(kVars) + R"(
    <MMAN="a"> <TTRANS="stuck_test" TIME="0.1" JPM="b"> <TTRANS="no" EXEC="2" TIME="0.1" JPM="b">
               <MAC="tick"></MAC> </MMAN>
    <MMAN="b"> <TTRANS="always" JPM="END"> </MMAN>)",
      {.step = 50'000, .until = 0.5_s, .call_limit = 100'000});
  const auto overruns = all(events(), "call_overrun");
  ASSERT_EQ(overruns.size(), 1u);
  EXPECT_EQ(overruns[0]->t, 0.1_s);
  EXPECT_EQ(overruns[0]->transition, "stuck_test");
  EXPECT_EQ(field(*overruns[0], "call"), "test");
  EXPECT_EQ(latch_->calls.load(), 1);
  EXPECT_EQ(times(events(), "exec"), (V{0.1_s, 0.2_s, 0.3_s, 0.4_s, 0.5_s}));
  EXPECT_EQ(times(events(), "tick").size(), 10u);
  EXPECT_EQ(result_.outcome, RunOutcome::Timeout);
  EXPECT_EQ(result_.mission_time, 0.5_s);
}

TEST_F(Stuck, AHaltThatNeverReturnsIsAbandonedAndTheJumpGoesOn) {
  run(R"(<MMAN="a"> <MAC="stuck_halt"></MAC> <TTRANS="elapsed" SECONDS="0.1" JPM="b"> </MMAN>
         <MMAN="b"> <MAC="tick"></MAC> <TTRANS="elapsed" SECONDS="0.2" JPM="END"> </MMAN>)",
      {.step = 50'000, .call_limit = 100'000});
  ASSERT_EQ(all(events(), "call_overrun").size(), 1u);
  EXPECT_EQ(field(*all(events(), "call_overrun")[0], "call"), "halt");
  EXPECT_EQ(lines(events(), 0.1_s, 0.1_s),
            (std::vector<std::string>{"transition a elapsed b", "call_overrun a stuck_halt",
                                      "action_halt a stuck_halt", "maneuver_exit a",
                                      "maneuver_enter b", "action_start b tick"}));
  EXPECT_EQ(result_.outcome, RunOutcome::Completed);
  EXPECT_EQ(result_.mission_time, 0.3_s);
}

TEST_F(Stuck, AnExecuteFunctionThatNeverReturnsIsNotRunAgain) {
  run(R"(<MMAN="a"> <TTRANS="stuck_exec" EXEC="2" TIME="0.1" JPM="END">
                    <TTRANS="elapsed" SECONDS="0.4" JPM="END"> </MMAN>)",
      {.step = 50'000, .call_limit = 100'000});
  ASSERT_EQ(all(events(), "call_overrun").size(), 1u);
  EXPECT_EQ(field(*all(events(), "call_overrun")[0], "call"), "execute");
  EXPECT_EQ(latch_->calls.load(), 1);
  EXPECT_EQ(times(events(), "exec"), V{0.1_s});
  EXPECT_EQ(result_.outcome, RunOutcome::Completed);
  EXPECT_EQ(result_.mission_time, 0.4_s);
}

TEST_F(Stuck, AStopWhileAStepIsStuckEndsTheRunWithinTheGrace) {
  // A call limit of 60 s: only the stop request's grace ends the wait.
  // The stop comes once the step is stuck (however long a loaded machine takes to get there).
  std::thread stopper([&] {
    while (!live_.load() || latch_->calls.load() == 0)
      std::this_thread::sleep_for(std::chrono::milliseconds(5));
    live_.load()->request_stop();
  });
  run(R"(<MSEQ="s1"> <MMAN="a"> <MAC="stuck_step"></MAC> </MMAN> </MSEQ>
         <MSEQ="s2"> <MMAN="b"> <MAC="tick"></MAC> <TTRANS="elapsed" SECONDS="60" JPM="END">
         </MMAN> </MSEQ>)",
      {.step = 20'000, .call_limit = 60 * kMicrosPerSecond});
  stopper.join();
  EXPECT_EQ(result_.outcome, RunOutcome::Aborted);
  EXPECT_EQ(result_.message.rfind("stop requested; 1 action failed: stuck_step in a at ", 0), 0u)
      << result_.message;
  const auto overruns = all(events(), "call_overrun");
  ASSERT_EQ(overruns.size(), 1u);
  EXPECT_NE(overruns[0]->message.find("had not returned 0.5 s after the stop request"),
            std::string::npos)
      << overruns[0]->message;
  ASSERT_FALSE(events().empty());
  EXPECT_EQ(events().back().event, "mission_end");
  EXPECT_EQ(events().back().result, "aborted");
  EXPECT_EQ(all(events(), "action_halt").size(), 1u);  // tick, halted by the end
  EXPECT_EQ(all(events(), "action_halt")[0]->action, "tick");
}

TEST_F(Stuck, SimulatedRunsWithALimitReportAStuckStepToo) {
  // The mission's CALL_LIMIT variable sets the limit when the options do not.
  run(R"(<VAR> {N="CALL_LIMIT" TYPE="float" VAL="0.15"} </VAR>
         <MMAN="a"> <MAC="stuck_step"></MAC> <TTRANS="failed" JPM="END"> </MMAN>)",
      {.step = 100'000}, false);
  ASSERT_EQ(all(events(), "call_overrun").size(), 1u);
  EXPECT_NE(all(events(), "call_overrun")[0]->message.find("after 0.15 s (the call limit)"),
            std::string::npos);
  EXPECT_EQ(result_.outcome, RunOutcome::CompletedWithFailures);
  EXPECT_EQ(result_.mission_time, 0.1_s);
}

TEST_F(Stuck, RealTimeRunsHaveALimitByDefault) {
  run(R"(<MMAN="a"> <MAC="stuck_step"></MAC> <TTRANS="failed" JPM="END"> </MMAN>)",
      {.step = 100'000});
  ASSERT_EQ(all(events(), "call_overrun").size(), 1u);
  EXPECT_NE(all(events(), "call_overrun")[0]->message.find("after 1 s (the call limit)"),
            std::string::npos);
  EXPECT_EQ(result_.outcome, RunOutcome::CompletedWithFailures);
}

TEST(Guarded, SimulatedRunsAreByteIdenticalWithAndWithoutALimit) {
  // Every kind of call, throws included, and jobs on the worker pool.
  const std::string text = R"(<VAR> {N="n" TYPE="int" VAL="0"} </VAR>
    <MSEQ="x"> <MMAN="a"> <MAC="boom"></MAC> <MAC="slow" JOB="0.3" WALL_MS="5"></MAC>
                          <TTRANS="yes" EXEC="1" TIME="0.25" JPM="b"> </MMAN>
               <MMAN="b"> <MAC="sub"> <MMAN="b1"> <MAC="wait" DURATION="0.2"></MAC>
                          <TTRANS="done" JPM="END"> </MMAN> </MAC>
                          <TTRANS="boom" TIME="0.1" JPM="a"> <TTRANS="done" JPM="END"> </MMAN>
    </MSEQ>
    <MSEQ="y"> <MMAN="c"> <MAC="boom_start"></MAC> <TTRANS="no" EXEC="2" TIME="0.07" JPM="ABORT">
                          <TTRANS="elapsed" SECONDS="1.2" JPM="END"> </MMAN> </MSEQ>)";
  const auto plain = run_text(text, {.step = 50'000, .seed = 4});
  const auto guarded = run_text(text, {.step = 50'000, .seed = 4, .call_limit = 5'000'000});
  EXPECT_EQ(plain.result.outcome, RunOutcome::CompletedWithFailures);
  EXPECT_GE(plain.result.errors, 2u);
  EXPECT_EQ(guarded.result.overruns, 0u);
  EXPECT_FALSE(plain.jsonl.empty());
  EXPECT_EQ(plain.jsonl, guarded.jsonl);
}

}  // namespace
}  // namespace manobra::mission::test
