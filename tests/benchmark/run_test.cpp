// Real bench runs over the shipped maze: OMPL's log with manobra's columns, determinism, the
// problem and planner errors found before any run, and skipped problems.
#include <gmock/gmock.h>

#include "bench_test_util.h"
#include "manobra/world/map.h"

namespace manobra::benchmark::test {
namespace {

using ::testing::HasSubstr;
using ::testing::StartsWith;

class RunTest : public BenchTest {
 protected:
  BenchResults run(const std::string& text, const BenchOptions& o = {}) {
    const auto s = parse(text);
    EXPECT_TRUE(s) << (s ? "" : support::format_error(s.error().front()));
    if (!s) return {};
    auto r = run_bench(*s, o);
    EXPECT_TRUE(r) << (r ? "" : support::format_error(r.error().front()));
    return r ? *r : BenchResults{};
  }
};

/// The small spec's problem twice: maze_hop_field (the default checker) and maze_hop_SUFFIX
/// with `checker: CHECKER`.
std::string twins(const std::string& planners, const std::string& suffix,
                  const std::string& checker) {
  std::string spec = small_spec(planners);
  spec.replace(spec.find("maze_hop"), 8, "maze_hop_field");
  const std::string twin = spec.substr(spec.find("  - name: maze_hop_field"),
                                       spec.find("planners:") - spec.find("  - name:"));
  std::string other = twin;
  other.replace(other.find("_field"), 6, "_" + suffix);
  spec.replace(spec.find("planners:"), 0, other + "    checker: " + checker + "\n");
  return spec;
}

const std::string kTwoPlanners =
    "  - RRTConnect\n  - {planner: RRTstar, name: RRTstar_r2, settings: {range: 2}}\n";

TEST_F(RunTest, RecordsOmplRunsWithManobraColumns) {
  std::vector<RunEvent> events;
  BenchOptions o;
  o.progress = [&](const RunEvent& e) { events.push_back(e); };
  const auto r = run(small_spec(kTwoPlanners), o);
  ASSERT_EQ(r.experiments.size(), 1u);
  EXPECT_EQ(r.runs, 4u);
  EXPECT_EQ(r.crashed, 0u);
  ASSERT_EQ(events.size(), 4u);
  EXPECT_EQ(events.back().done, 4u);
  EXPECT_EQ(events.back().total, 4u);
  const Experiment& e = r.experiments[0];
  EXPECT_EQ(e.name, "small.maze_hop");
  ASSERT_EQ(e.planners.size(), 2u);
  EXPECT_EQ(e.planners[0].name, "geometric_RRTConnect");
  EXPECT_EQ(e.planners[1].name, "geometric_RRTstar_r2");
  EXPECT_EQ(e.planners[1].common.at("range"), "2");
  for (const auto& p : e.planners) {
    ASSERT_EQ(p.runs.size(), 2u);
    for (const auto& run : p.runs) {
      EXPECT_EQ(run.at("solved BOOLEAN"), "1") << p.name;
      EXPECT_EQ(run.at("map STRING"), "maze.bt");
      EXPECT_EQ(run.at("action STRING"), "goto");
      EXPECT_GT(std::stoull(run.at("validity checks INTEGER")), 0u);
      EXPECT_GT(std::stoull(run.at("segment checks INTEGER")), 0u);
      EXPECT_GT(std::stod(run.at("min clearance REAL")), 0.0);
      EXPECT_EQ(run.at("fcl verified BOOLEAN"), "1");
      EXPECT_EQ(run.count("crash STRING"), 0u);
    }
  }
  const std::string log = ompl_log(e);
  EXPECT_THAT(log, StartsWith("OMPL version 1.5.2\nExperiment small.maze_hop\n"));
  EXPECT_THAT(log, HasSubstr("\n2 runs per planner\n"));
  EXPECT_THAT(log, HasSubstr("\n2 planners\ngeometric_RRTConnect\n"));
  EXPECT_THAT(log, HasSubstr("\nvalidity checks INTEGER\n"));
  EXPECT_THAT(log, HasSubstr("\nmin clearance REAL\n"));
  EXPECT_THAT(log, HasSubstr("map STRING = maze.bt\n"));  // an experiment property
}

TEST_F(RunTest, SameSpecAndSeedGiveTheSameResults) {
  const std::string spec = small_spec(kTwoPlanners);
  const auto a = run(spec), b = run(spec);
  ASSERT_EQ(a.experiments.size(), 1u);
  ASSERT_EQ(b.experiments.size(), 1u);
  const std::vector<std::string> keys{"solved BOOLEAN",
                                      "solution length REAL",
                                      "graph states INTEGER",
                                      "validity checks INTEGER",
                                      "min clearance REAL",
                                      "simplified solution length REAL",
                                      "status ENUM",
                                      "seed INTEGER",
                                      "planner iterations INTEGER"};
  for (std::size_t i = 0; i < 2; ++i)
    for (std::size_t k = 0; k < 2; ++k)
      for (const auto& key : keys)
        EXPECT_EQ(a.experiments[0].planners[i].runs[k].at(key),
                  b.experiments[0].planners[i].runs[k].at(key))
            << key << " of " << a.experiments[0].planners[i].name << " run " << k;
  // the two runs of a planner are seeded differently
  EXPECT_NE(a.experiments[0].planners[0].runs[0].at("seed INTEGER"),
            a.experiments[0].planners[0].runs[1].at("seed INTEGER"));
}

TEST_F(RunTest, TwinsUnderTheTwoCheckersGetTheSameSeeds) {
  const auto r = run(twins("  - RRTConnect\n", "fcl", "fcl"));
  ASSERT_EQ(r.experiments.size(), 2u);
  EXPECT_EQ(r.experiments[1].problem, "maze_hop_fcl");
  for (std::size_t k = 0; k < 2; ++k)
    EXPECT_EQ(r.experiments[0].planners[0].runs[k].at("seed INTEGER"),
              r.experiments[1].planners[0].runs[k].at("seed INTEGER"))
        << "run " << k;
}

TEST_F(RunTest, OmplsOwnMotionValidatorWithFclIsABaseline) {
  std::string spec = small_spec("  - RRTConnect\n");
  spec.replace(spec.find("planners:"), 0, "    checker: ompl-fcl\n");
  const auto r = run(spec);
  ASSERT_EQ(r.experiments.size(), 1u);
  for (const auto& run : r.experiments[0].planners[0].runs) {
    EXPECT_EQ(run.at("solved BOOLEAN"), "1");
    EXPECT_GT(std::stoull(run.at("segment checks INTEGER")), 0u);
    // Every state OMPL's validator samples is a counted FCL check.
    EXPECT_GT(std::stoull(run.at("validity checks INTEGER")),
              std::stoull(run.at("segment checks INTEGER")));
  }
}

TEST_F(RunTest, ASolveStartsNoThread) {
  // The planner counts its process's threads when it is made and while it solves: the run's
  // time and memory limits are tested in the solving thread, not on a thread of their own.
  const auto r = run(small_spec("  - ThreadProbe\n", "plugins: [" PROBE_PLANNER "]\n"));
  ASSERT_EQ(r.experiments.size(), 1u);
  ASSERT_EQ(r.crashed, 0u);
  for (const auto& run : r.experiments[0].planners[0].runs)
    EXPECT_EQ(run.at("solve threads started INTEGER"), "0");
}

TEST_F(RunTest, FieldAndOmplFclPathsBothPassTheReCheckAsFlown) {
  const auto r = run(twins("  - RRTConnect\n  - KPIECE1\n  - BKPIECE1\n", "ompl_fcl", "ompl-fcl"));
  ASSERT_EQ(r.experiments.size(), 2u);
  for (const auto& e : r.experiments)
    for (const auto& p : e.planners)
      for (const auto& run : p.runs) {
        EXPECT_EQ(run.at("solved BOOLEAN"), "1") << e.problem << " " << p.name;
        EXPECT_EQ(run.at("fcl verified BOOLEAN"), "1") << e.problem << " " << p.name;
        EXPECT_GE(std::stod(run.at("min clearance REAL")), 0.0) << e.problem << " " << p.name;
      }
}

TEST_F(RunTest, ACurveIsReCheckedAlongItsArcNotItsChord) {
  // An open hall with a wall across the chord of a half turn: start (8, 8) facing +x, a 180°
  // left curve of radius 1.5 ends at (8, 11) facing -x. The arc swings out to x = 9.5, round the
  // wall's end at x = 8.6; the straight chord x = 8 runs through the wall.
  using world::Aabb;
  using world::Occupancy;
  using world::Point;
  world::Map map(0.1);
  map.set_box(Aabb{Point(-0.5, -0.5, -0.5), Point(20.5, 20.5, 4.5)}, Occupancy::Occupied);
  map.set_box(Aabb{Point(0, 0, 0), Point(20, 20, 4)}, Occupancy::Free);
  map.set_box(Aabb{Point(0, 9.3, 0), Point(8.6, 9.7, 4)}, Occupancy::Occupied);
  map.prune();
  ASSERT_TRUE(map.save(dir_ / "wall.bt"));
  const auto r =
      run("name: arc\nseed: 3\nruns: 3\ntime_limit: 2\nbudget: {checks: 100000, iterations: 5000}\n"
          "problems:\n"
          "  - {name: round_the_wall, map: wall.bt, start: [8, 8, 2, 0], action: curve,\n"
          "     params: {ANGLE: 180, RADIUS: 1.5}}\n"
          "planners: [RRTConnect]\n");
  ASSERT_EQ(r.experiments.size(), 1u);
  for (const auto& run : r.experiments[0].planners[0].runs) {
    ASSERT_EQ(run.at("solved BOOLEAN"), "1");
    // The flown path clears the wall by about 0.5 m (the vehicle's radius off the 0.87 m
    // between the arc and the wall's corner).
    EXPECT_EQ(run.at("fcl verified BOOLEAN"), "1");
    EXPECT_GT(std::stod(run.at("min clearance REAL")), 0.2);
  }
}

TEST_F(RunTest, ProblemErrorsAreLocatedBeforeAnyRun) {
  const std::string m = maps_dir() + "/maze.bt";
  const auto spec = [&](const std::string& start, const std::string& params,
                        const std::string& planner = "RRTConnect") {
    return "problems:\n  - name: p\n    map: " + m + "\n    start: " + start +
           "\n    params: " + params + "\nplanners: [" + planner + "]\n";
  };
  EXPECT_THAT(run_errors(spec("home", "{TARGET: nowhere}")),
              HasSubstr("s.yaml:5:22: TARGET \"nowhere\" is not a named point of"));
  EXPECT_THAT(run_errors(spec("attic", "{X: 5}")),
              HasSubstr("s.yaml:4:12: start \"attic\" is not a named point of"));
  EXPECT_THAT(
      run_errors(spec("[500, 1, 1]", "{X: 5}")),
      HasSubstr("s.yaml:4:12: the start (500, 1, 1) is outside the map's bounds by 461.00 m "
                "(x +461.00 m); nearest free place for the vehicle: (37.80, 1.00, 1.00)"));
  EXPECT_THAT(
      run_errors(spec("home", "{X: 900}")),
      HasSubstr("s.yaml:2:5: the goto goal (900, 1.4, 1.5) is outside the map's bounds by "
                "861.00 m (x +861.00 m); nearest free place for the vehicle: (38.00, 1.40, 3.50)"));
  // Inside the map: occupied, with the nearest place the vehicle fits.
  EXPECT_THAT(run_errors(spec("home", "{X: 5, Z: 0.1}")),
              HasSubstr("s.yaml:2:5: the goto goal (5, 1.4, 0.1) is occupied; nearest free place "
                        "for the vehicle: (5.00, 1.40, 0.70), 0.60 m away"));
  EXPECT_THAT(run_errors(spec("home", "{X: 5}", "{planner: RRT, settings: {rnage: 2}}")),
              HasSubstr("s.yaml:6:38: RRT has no setting \"rnage\" (known: goal_bias,"));
  EXPECT_THAT(run_errors(spec("home", "{X: 5}", "{planner: RRT, settings: {range: far}}")),
              HasSubstr("s.yaml:6:38: RRT refused range = \"far\""));
  write("bad.so", "not a library");
  EXPECT_THAT(run_errors("plugins: [bad.so]\n" + spec("home", "{X: 5}")),
              HasSubstr("s.yaml: plugin " + (dir_ / "bad.so").string() + ": "));
  EXPECT_THAT(run_errors("plugins: [" TROUBLE_PLANNERS "]\n" + spec("home", "{X: 5}", "Nope")),
              HasSubstr("s.yaml:7:12: unknown planner \"Nope\" (known: RRTConnect,"));
  write("notmap.bt", "not an octomap");
  EXPECT_THAT(run_errors("problems:\n  - {name: p, map: notmap.bt, start: home, params: {X: 5}}\n"
                         "planners: [RRT]\n"),
              HasSubstr("s.yaml:2:20: "));
}

TEST_F(RunTest, AProblemOverAMissingOptionalMapIsSkipped) {
  const auto r = run(small_spec("  - RRTConnect\n") + "");
  ASSERT_EQ(r.experiments.size(), 1u);
  std::string spec = small_spec("  - RRTConnect\n");
  spec.replace(spec.find("planners:"), 0,
               "  - {name: elsewhere, map: /nonexistent/geb079.bt, if_present: true, start: [1, 1, "
               "1], params: {X: 2}}\n");
  const auto s = run(spec);
  ASSERT_EQ(s.experiments.size(), 1u);
  EXPECT_EQ(s.experiments[0].problem, "maze_hop");
  ASSERT_EQ(s.skipped.size(), 1u);
  EXPECT_THAT(s.skipped[0], HasSubstr("elsewhere: /nonexistent/geb079.bt is not present"));
}

TEST_F(RunTest, AStopRequestEndsTheBenchEarly) {
  std::atomic<bool> stop{false};
  BenchOptions o;
  o.stop = &stop;
  o.progress = [&](const RunEvent&) { stop = true; };
  const auto r = run(small_spec(kTwoPlanners), o);
  EXPECT_TRUE(r.interrupted);
  EXPECT_EQ(r.runs, 1u);
}

}  // namespace
}  // namespace manobra::benchmark::test
