// Pausing the real-time clock: mission time stops while paused and goes on from where it stopped;
// the trace is the one an unpaused run writes, with `paused` and `resumed` added.
#include <chrono>
#include <thread>

#include "engine_util.h"

namespace manobra::mission::test {
namespace {

using SteadyClock = std::chrono::steady_clock;

Micros micros_since(SteadyClock::time_point from) {
  return std::chrono::duration_cast<std::chrono::microseconds>(SteadyClock::now() - from).count();
}

TEST(Pause, OnlyTheRealTimeClockPauses) {
  SimulatedClock simulated;
  EXPECT_FALSE(simulated.pause());
  EXPECT_FALSE(simulated.paused());
  RealTimeClock clock;
  clock.start();
  EXPECT_FALSE(clock.resume());  // not paused
  EXPECT_TRUE(clock.pause());
  EXPECT_FALSE(clock.pause());  // already
  EXPECT_TRUE(clock.paused());
  EXPECT_TRUE(clock.resume());
  EXPECT_FALSE(clock.paused());
}

TEST(Pause, MissionTimeDoesNotAdvanceWhilePaused) {
  RealTimeClock clock;
  clock.start();
  const auto from = SteadyClock::now();
  ASSERT_TRUE(clock.pause());
  EXPECT_FALSE(clock.wait_until(0));  // a paused clock reaches no instant, not even a past one
  std::this_thread::sleep_for(std::chrono::milliseconds(300));
  ASSERT_TRUE(clock.resume());
  EXPECT_TRUE(clock.wait_until(100'000));
  // 100 ms of mission time after a pause of at least 300 ms.
  EXPECT_GE(micros_since(from), 400'000 - 2'000);
}

TEST(Pause, InterruptWakesAPausedWait) {
  RealTimeClock clock;
  clock.start();
  ASSERT_TRUE(clock.pause());
  std::thread stopper([&] {
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
    clock.interrupt();
  });
  EXPECT_FALSE(clock.wait_while_paused());
  stopper.join();
}

constexpr const char* kTimed = R"(<MMAN="a"> <MAC="wait" DURATION="10"></MAC>
  <TTRANS="elapsed" SECONDS="0.3" JPM="b"> </MMAN>
  <MMAN="b"> <TTRANS="elapsed" SECONDS="0.1" JPM="END"> </MMAN>)";

std::vector<std::string> json_lines(const std::vector<Event>& events, bool drop_pauses) {
  std::vector<std::string> out;
  for (const auto& e : events)
    if (!drop_pauses || (e.event != "paused" && e.event != "resumed"))
      out.push_back(to_json_line(e));
  return out;
}

/// kTimed in 20 ms steps on `clock`, its events recorded.
struct Recorded {
  explicit Recorded(Clock& clock) : run(*model, {.step = 20'000, .clock = &clock}) {
    run.add_sink(rec);
  }
  const MissionModel* model = shared_model();
  RecordingSink rec;
  MissionRun run;

  static const MissionModel* shared_model() {
    static const auto m = load(kTimed, test_registry());
    return m ? &*m : nullptr;
  }
};

TEST(Pause, APausedRunWritesTheUnpausedTraceWithItsPauseEvents) {
  ASSERT_TRUE(Recorded::shared_model());
  RealTimeClock clock;
  Recorded r(clock);
  auto& [model, rec, run] = r;
  std::thread pauser([&] {
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
    clock.pause();
    std::this_thread::sleep_for(std::chrono::milliseconds(500));
    clock.resume();
  });
  const auto result = run.run();
  pauser.join();
  EXPECT_EQ(result.outcome, RunOutcome::Completed);
  EXPECT_EQ(result.mission_time, 0.4_s);
  EXPECT_GE(result.wall_time, 0.9_s - 2'000);  // 0.4 s of mission time and the pause
  const auto paused = times(rec.events(), "paused"), resumed = times(rec.events(), "resumed");
  ASSERT_EQ(paused.size(), 1u);
  ASSERT_EQ(resumed.size(), 1u);
  EXPECT_EQ(paused[0], resumed[0]);  // no mission time passed in between
  EXPECT_LT(paused[0], 0.3_s);
  SimulatedClock simulated;
  Recorded reference(simulated);
  reference.run.run();
  EXPECT_EQ(json_lines(rec.events(), true), json_lines(reference.rec.events(), false));
}

TEST(Pause, AStopWhilePausedEndsTheRunAborted) {
  ASSERT_TRUE(Recorded::shared_model());
  RealTimeClock clock;
  Recorded r(clock);
  auto& [model, rec, run] = r;
  ASSERT_TRUE(clock.pause());  // paused before it starts: it stops at mission time 0
  // A reference, not the structured binding: lambdas may not capture bindings before C++20's
  // clang 16.
  auto& running = r.run;
  std::thread stopper([&running] {
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
    running.request_stop();
  });
  const auto result = run.run();
  stopper.join();
  EXPECT_EQ(result.outcome, RunOutcome::Aborted);
  EXPECT_EQ(result.mission_time, 0);
  EXPECT_EQ(times(rec.events(), "paused"), std::vector<Micros>{0});
  EXPECT_TRUE(times(rec.events(), "resumed").empty());
  EXPECT_EQ(rec.events().back().event, "mission_end");
}

}  // namespace
}  // namespace manobra::mission::test
