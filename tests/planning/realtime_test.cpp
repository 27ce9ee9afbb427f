// In real time, planning runs on the engine's worker pool: a long plan does not delay the
// transition checks that fall due while it runs. The check instants are measured (wall clock,
// as each check's event reaches a sink on the engine thread); the tolerance is generous and
// nothing here asserts a speed.
#include <gtest/gtest.h>

#include <chrono>

#include "room_fixture.h"

namespace manobra::planning {
namespace {

/// The wall instant (s since the first event) of every Execute check of `transition`.
class CheckInstants final : public mission::EventSink {
 public:
  void on_event(const mission::Event& e) override {
    const auto now = std::chrono::steady_clock::now();
    if (!started_) start_ = now, started_ = true;
    const double t = std::chrono::duration<double>(now - start_).count();
    if (e.event == "exec" && e.transition == "low_light") checks.push_back(t);
    if (e.event == "plan") plan_done = t;
    if (e.event == "action_start") plan_start = t;
  }
  std::vector<double> checks;
  double plan_start = -1, plan_done = -1;

 private:
  bool started_ = false;
  std::chrono::steady_clock::time_point start_;
};

TEST(RealTime, PlanningDoesNotDelayDueTransitionChecks) {
  // Under the room's roof low_light holds at every check (EXEC 1, every 0.1 s). The tunnel
  // action's asymptotically optimal planner spends its whole budget (TIME_LIMIT 60: 6 000 000
  // checks) on the worker pool meanwhile.
  world::World w = testing::room();
  Flight flight(w, {{2, 2, 1.5}, 0});
  mission::Registry registry;
  ASSERT_EQ(mission::register_builtins(registry), mission::RegisterStatus::Ok);
  ASSERT_EQ(register_planning(registry), mission::RegisterStatus::Ok);
  auto loaded = mission::load_mission_text(R"(<MMAN="go">
  <MAC="tunnel" X="8" Y="2" Z="1.5" SPEED="3" TIME_LIMIT="60"></MAC>
  <TTRANS="low_light" EXEC="1" TIME="0.1">
  <TTRANS="done" JPM="END">
</MMAN>)",
                                           registry);
  ASSERT_TRUE(loaded.mission);
  mission::Services services;
  services.provide(flight);
  mission::RealTimeClock clock;
  mission::RunOptions options;
  options.clock = &clock;
  options.services = &services;
  options.until = 30'000'000;
  mission::MissionRun run(*loaded.mission, options);
  CheckInstants sink;
  run.add_sink(sink);
  const mission::RunResult result = run.run();
  EXPECT_EQ(result.outcome, mission::RunOutcome::Completed) << result.message;
  ASSERT_GE(sink.plan_done, 0.0) << "the plan never finished";
  // The checks made while the plan ran, and the longest gap between two of them (or between
  // the plan's start and the first one).
  std::vector<double> during;
  for (double t : sink.checks) {
    if (t >= sink.plan_start && t <= sink.plan_done) during.push_back(t);
  }
  const double planning = sink.plan_done - sink.plan_start;
  if (planning < 0.3)
    GTEST_SKIP() << "the plan took " << planning << " s: too short to overlap checks";
  ASSERT_FALSE(during.empty());
  double gap = during.front() - sink.plan_start;
  for (std::size_t i = 1; i < during.size(); ++i) gap = std::max(gap, during[i] - during[i - 1]);
  EXPECT_LT(gap, 0.1 + 0.4) << during.size() << " checks in " << planning << " s of planning";
  // Checks kept their 0.1 s period: about one per period (generous: at least a third).
  EXPECT_GE(static_cast<double>(during.size()), planning / 0.1 / 3.0);
}

}  // namespace
}  // namespace manobra::planning
