// The real-time clock: checks happen at the right wall times (generous tolerance: shared machine),
// and heavy work on the worker pool does not delay them.
#include <chrono>
#include <cmath>
#include <mutex>
#include <thread>

#include "engine_util.h"
#include "slowdown.h"

namespace manobra::mission::test {
namespace {

using SteadyClock = std::chrono::steady_clock;

/// A transition recording the wall time of each of its checks (relative to the first call of
/// `mark`), always false.
struct WallProbe {
  std::mutex mutex;
  std::vector<Micros> wall;
  SteadyClock::time_point origin;
};

Registry probe_registry(std::shared_ptr<WallProbe> probe) {
  Registry reg = test_registry();
  TransitionEntry e;
  e.name = "probe";
  struct Probe final : Condition {
    explicit Probe(std::shared_ptr<WallProbe> p) : wall_probe(std::move(p)) {}
    bool test(Context&) override {
      std::lock_guard lock(wall_probe->mutex);
      wall_probe->wall.push_back(std::chrono::duration_cast<std::chrono::microseconds>(
                                     SteadyClock::now() - wall_probe->origin)
                                     .count());
      return false;
    }
    std::shared_ptr<WallProbe> wall_probe;
  };
  e.factory = [probe] { return std::make_unique<Probe>(probe); };
  reg.add_transition(e);
  return reg;
}

// Tolerance: never early; at most 300 ms late (CI machines are shared and may be loaded), and
// as many times more as the build runs slower.
constexpr Micros kLate = static_cast<Micros>(300'000 * manobra::test::kSlowdown);

void expect_on_time(const std::vector<Micros>& wall, Micros period) {
  for (std::size_t k = 0; k < wall.size(); ++k) {
    const Micros due = Micros(k + 1) * period;
    EXPECT_GE(wall[k], due - 2'000) << "check " << k << " early";
    EXPECT_LE(wall[k], due + kLate) << "check " << k << " late";
  }
}

TEST(RealTime, ChecksHappenAtTheirWallTimes) {
  auto probe = std::make_shared<WallProbe>();
  const Registry reg = probe_registry(probe);
  const auto model = load(R"(<MMAN="a"> <TTRANS="probe" TIME="0.1" JPM="ABORT">
                                <TTRANS="elapsed" SECONDS="0.5" JPM="END" TIME="0.1"> </MMAN>)",
                          reg);
  ASSERT_TRUE(model);
  RealTimeClock clock;
  MissionRun run(*model, {.step = 20'000, .clock = &clock});
  probe->origin = SteadyClock::now();
  const auto result = run.run();
  EXPECT_EQ(result.outcome, RunOutcome::Completed);
  EXPECT_EQ(result.mission_time, 0.5_s);
  ASSERT_EQ(probe->wall.size(), 5u);
  expect_on_time(probe->wall, 100'000);
  EXPECT_GE(result.wall_time, 0.5_s - 2'000);
}

TEST(RealTime, HeavyWorkDoesNotDelayADueCheck) {
  // The slow action's job keeps a worker thread's core busy for 600 ms of wall time.
  auto probe = std::make_shared<WallProbe>();
  const Registry reg = probe_registry(probe);
  const auto model = load(R"(
    <MMAN="a"> <MAC="slow" JOB="0" WALL_MS="600"></MAC> <TTRANS="probe" TIME="0.1" JPM="ABORT">
               <TTRANS="elapsed" SECONDS="0.3" JPM="END" TIME="0.1"> </MMAN>)",
                          reg);
  ASSERT_TRUE(model);
  RealTimeClock clock;
  RecordingSink rec;
  MissionRun run(*model, {.step = 20'000, .clock = &clock});
  run.add_sink(rec);
  probe->origin = SteadyClock::now();
  const auto result = run.run();
  EXPECT_EQ(result.outcome, RunOutcome::Completed);
  ASSERT_EQ(probe->wall.size(), 3u);
  expect_on_time(probe->wall, 100'000);
  // The job had not finished when the maneuver was left: the action was halted, not done.
  EXPECT_EQ(times(rec.events(), "action_halt"), std::vector<Micros>{0.3_s});
}

TEST(RealTime, ASpeedOutOfBoundsIsBroughtToTheNearestBound) {
  EXPECT_EQ(RealTimeClock().speed(), 1.0);
  EXPECT_EQ(RealTimeClock(10).speed(), 10.0);
  EXPECT_EQ(RealTimeClock(1e6).speed(), RealTimeClock::kMaxSpeed);
  EXPECT_EQ(RealTimeClock(0).speed(), RealTimeClock::kMinSpeed);
  EXPECT_EQ(RealTimeClock(-3).speed(), RealTimeClock::kMinSpeed);
  EXPECT_EQ(RealTimeClock(std::nan("")).speed(), 1.0);
  EXPECT_TRUE(RealTimeClock::speed_in_bounds(0.01));
  EXPECT_TRUE(RealTimeClock::speed_in_bounds(1000));
  EXPECT_FALSE(RealTimeClock::speed_in_bounds(1000.5));
  EXPECT_FALSE(RealTimeClock::speed_in_bounds(0.005));
  EXPECT_FALSE(RealTimeClock::speed_in_bounds(std::nan("")));
}

TEST(RealTime, AtSpeedTenMissionTimeComesAtATenthOfItsWallTime) {
  // Mission times 0.1 s apart come 10 ms of wall time apart: never earlier than t / 10, and in
  // order; how late they may be is left to the shared machine.
  auto probe = std::make_shared<WallProbe>();
  const Registry reg = probe_registry(probe);
  const auto model = load(R"(<MMAN="a"> <TTRANS="probe" TIME="0.1" JPM="ABORT">
                                <TTRANS="elapsed" SECONDS="1" JPM="END" TIME="0.1"> </MMAN>)",
                          reg);
  ASSERT_TRUE(model);
  RealTimeClock clock(10);
  MissionRun run(*model, {.step = 20'000, .clock = &clock});
  probe->origin = SteadyClock::now();
  const auto result = run.run();
  EXPECT_EQ(result.outcome, RunOutcome::Completed);
  EXPECT_EQ(result.mission_time, 1.0_s);
  ASSERT_EQ(probe->wall.size(), 10u);
  for (std::size_t k = 0; k < probe->wall.size(); ++k) {
    EXPECT_GE(probe->wall[k], Micros(k + 1) * 10'000 - 2'000) << "check " << k << " early";
    if (k > 0) {
      EXPECT_GE(probe->wall[k], probe->wall[k - 1]);
    }
  }
  EXPECT_GE(result.wall_time, 0.1_s - 2'000);
}

/// 20 s of mission time with a timed action and a transition, for the same trace at any clock.
constexpr const char* kTwentySeconds = R"(<MMAN="a"> <MAC="wait" DURATION="30"></MAC>
  <TTRANS="elapsed" SECONDS="12" JPM="b" TIME="0.5"> </MMAN>
  <MMAN="b"> <TTRANS="elapsed" SECONDS="8" JPM="END"> </MMAN>)";

std::vector<std::string> trace_of(Clock& clock) {
  const auto model = load(kTwentySeconds, test_registry());
  if (!model) return {};
  RecordingSink rec;
  MissionRun run(*model, {.step = 100'000, .clock = &clock});
  run.add_sink(rec);
  const auto result = run.run();
  EXPECT_EQ(result.outcome, RunOutcome::Completed);
  EXPECT_EQ(result.mission_time, 20_s);
  std::vector<std::string> out;
  for (const auto& e : rec.events()) out.push_back(to_json_line(e));
  return out;
}

TEST(RealTime, AFastClockWritesTheSimulatedTrace) {
  // 20 s of mission time at speed 200 take about 0.1 s of wall time (the bound is only a sanity
  // check: at speed 1 they would take 20 s), and the trace is the simulated one, byte for byte.
  RealTimeClock fast(200);
  const auto from = SteadyClock::now();
  const auto at_speed = trace_of(fast);
  EXPECT_LT(SteadyClock::now() - from, std::chrono::seconds(10));
  SimulatedClock simulated;
  const auto reference = trace_of(simulated);
  ASSERT_FALSE(reference.empty());
  EXPECT_EQ(at_speed, reference);
}

TEST(RealTime, APauseAtASpeedStopsMissionTimeAndTheSpeedHoldsAfter) {
  RealTimeClock clock(10);
  clock.start();
  const auto from = SteadyClock::now();
  ASSERT_TRUE(clock.pause());
  EXPECT_FALSE(clock.wait_until(0));
  std::this_thread::sleep_for(std::chrono::milliseconds(200));
  ASSERT_TRUE(clock.resume());
  const auto resumed = SteadyClock::now();
  EXPECT_TRUE(clock.wait_until(1'000'000));  // 1 s of mission time: 100 ms of wall time
  const auto done = SteadyClock::now();
  EXPECT_GE(done - from, std::chrono::milliseconds(300 - 2));  // the pause and 100 ms after it
  // Sanity only: at speed 1 the second would take a second of wall time after the resume.
  EXPECT_LT(done - resumed,
            std::chrono::milliseconds(static_cast<int>(900 * manobra::test::kSlowdown)));
}

TEST(RealTime, StopRequestWakesASleepingRun) {
  const auto model = load(
      R"(<MMAN="a"> <TTRANS="elapsed" SECONDS="60" JPM="END" TIME="30"> </MMAN>)", test_registry());
  ASSERT_TRUE(model);
  RealTimeClock clock;
  MissionRun run(*model, {.step = 10 * kMicrosPerSecond, .clock = &clock});
  std::thread stopper([&] {
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
    run.request_stop();
  });
  const auto result = run.run();
  stopper.join();
  EXPECT_EQ(result.outcome, RunOutcome::Aborted);
  EXPECT_LT(result.wall_time, 5 * kMicrosPerSecond);
}

}  // namespace
}  // namespace manobra::mission::test
