// The shipped missions (missions/*.mis) run to their expected ends, at exact times.
#include "engine_util.h"

namespace manobra::mission::test {
namespace {

const std::string kMissions = std::string(MANOBRA_SOURCE_DIR) + "/missions/";

Run run_file(const std::string& name, const Registry& registry, RunOptions options) {
  Run out;
  auto loaded = load_mission_file(kMissions + name, registry);
  if (loaded.status != LoadStatus::Ok) {
    for (const auto& d : loaded.diagnostics) ADD_FAILURE() << format_diagnostic(d);
    return out;
  }
  MissionRun run(*loaded.mission, options);
  RecordingSink rec;
  run.add_sink(rec);
  out.result = run.run();
  out.events = rec.events();
  return out;
}

Registry builtins() {
  Registry r;
  EXPECT_EQ(register_builtins(r), RegisterStatus::Ok);
  return r;
}

TEST(ShippedMissions, VacuumRobotCleansThenDocks) {
  const auto r = run_file("vacuum_robot.mis", builtins(), {.step = 10'000, .until = 1000_s});
  EXPECT_EQ(r.result.outcome, RunOutcome::Completed) << r.result.message;
  EXPECT_EQ(times(r.events, "transition", "clean"), std::vector<Micros>{120_s});
  EXPECT_EQ(r.result.mission_time, 130_s);
  EXPECT_EQ(r.result.visited, (std::vector<std::string>{"clean", "clean/suction_off", "dock"}));
  EXPECT_EQ(r.result.errors, 0u);
}

TEST(ShippedMissions, IndustrialRobotPicksOnTheWayAndCompletesWhenRouteAndArmHaveEnded) {
  const auto r = run_file("industrial_robot.mis", builtins(), {.step = 10'000, .until = 3600_s});
  EXPECT_EQ(times(r.events, "transition", "leg_1"), std::vector<Micros>{30_s});
  EXPECT_EQ(times(r.events, "transition", "leg_2"), std::vector<Micros>{75.5_s});
  EXPECT_EQ(times(r.events, "transition", "leg_3"), std::vector<Micros>{105.5_s});
  EXPECT_EQ(times(r.events, "transition", "arrived"), std::vector<Micros>{105.51_s});
  // Material comes in reach as leg 2 begins: the arm picks it at once and places it.
  EXPECT_EQ(times(r.events, "transition", "pick"), std::vector<Micros>{34_s});
  EXPECT_EQ(times(r.events, "transition", "place"), std::vector<Micros>{38_s});
  // The arm stops watching at its first check after the route has arrived.
  EXPECT_EQ(times(r.events, "transition", "watch"), (std::vector<Micros>{30_s, 105.6_s}));
  EXPECT_EQ(r.result.outcome, RunOutcome::Completed) << r.result.message;
  EXPECT_EQ(r.result.mission_time, 105.6_s);
  EXPECT_EQ(r.result.visited, (std::vector<std::string>{"leg_1", "watch", "leg_2", "pick", "place",
                                                        "leg_3", "arrived"}));
  EXPECT_EQ(r.result.errors, 0u);
}

TEST(ShippedMissions, IncludesRunThroughEveryIncludedPiece) {
  const auto r = run_file("includes.mis", builtins(), {.step = 10'000, .until = 1000_s});
  EXPECT_EQ(r.result.outcome, RunOutcome::Completed) << r.result.message;
  EXPECT_EQ(times(r.events, "maneuver_enter", "inspect"), std::vector<Micros>{15_s});
  EXPECT_EQ(times(r.events, "var_set"), std::vector<Micros>{20_s});
  EXPECT_EQ(times(r.events, "action_end", "inspect"), std::vector<Micros>{20.01_s});
  EXPECT_EQ(times(r.events, "maneuver_enter", "return"), std::vector<Micros>{20.02_s});
  EXPECT_EQ(r.result.mission_time, 40.02_s);
}

TEST(ShippedMissions, LowLightRunsItsExecuteFunctionWhileDark) {
  // low_light belongs to the planning module; here a transition of the same name is dark
  // between 20 s and 40 s of mission time, and its execute function traces `lights_on`.
  Registry reg = builtins();
  TransitionEntry low;
  low.name = "low_light";
  struct Dark final : Condition {
    bool test(Context& ctx) override { return ctx.now() >= 20_s && ctx.now() < 40_s; }
  };
  low.factory = [] { return std::make_unique<Dark>(); };
  low.execute = [](Context& ctx) { ctx.note("lights_on", "dark"); };
  reg.add_transition(low);
  const auto r = run_file("low_light.mis", reg, {.step = 10'000, .until = 1000_s});
  const auto on = times(r.events, "lights_on");
  ASSERT_EQ(on.size(), 40u);
  EXPECT_EQ(on.front(), 20_s);
  EXPECT_EQ(on.back(), 39.5_s);
  EXPECT_EQ(r.result.outcome, RunOutcome::Completed);
  EXPECT_EQ(r.result.mission_time, 60_s);
}

}  // namespace
}  // namespace manobra::mission::test
