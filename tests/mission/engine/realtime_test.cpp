// The real-time clock: checks happen at the right wall times (generous tolerance: shared machine),
// and heavy work on the worker pool does not delay them.
#include <chrono>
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
