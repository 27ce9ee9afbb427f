// Bench spec parsing: every field, JSON as well as YAML, and each error with its file:line:col.
#include <gmock/gmock.h>

#include "bench_test_util.h"

namespace manobra::benchmark::test {
namespace {

using ::testing::HasSubstr;

class SpecTest : public BenchTest {
 protected:
  void SetUp() override {
    BenchTest::SetUp();
    write("m.bt", "x");
  }
  /// A valid spec whose first problem gets `problem_lines` (indented 4) appended.
  static std::string with_problem(const std::string& problem_lines,
                                  const std::string& planners = "planners: [RRTConnect]\n") {
    return "problems:\n  - name: p\n    map: m.bt\n    start: [1, 2, 3]\n" + problem_lines +
           planners;
  }
};

TEST_F(SpecTest, ReadsEveryField) {
  write("plug.so", "x");
  const auto r = parse(R"(name: demo
seed: 42
runs: 3
time_limit: 0.5
memory_limit: 256
budget: {checks: 1000, iterations: 50}
simplify: false
plugins: [plug.so]
problems:
  - name: a
    map: m.bt
    vehicle: auv
    start: [1, 2, 3, 90]
    action: straight
    params: {LENGTH: 4, MAX_DEVIATION: 1.5}
  - name: b
    map: missing.bt
    if_present: true
    start: home
    params: {TARGET: goal}
planners:
  - RRTConnect
  - {planner: RRTstar, name: RRTstar_r2, settings: {range: 2, goal_bias: 0.1}}
)");
  ASSERT_TRUE(r) << support::format_error(r.error().front());
  EXPECT_EQ(r->name, "demo");
  EXPECT_EQ(r->seed, 42u);
  EXPECT_EQ(r->runs, 3u);
  EXPECT_EQ(r->time_limit, 0.5);
  EXPECT_EQ(r->memory_limit_mib, 256);
  EXPECT_EQ(r->max_checks, 1000u);
  EXPECT_EQ(r->max_iterations, 50u);
  EXPECT_FALSE(r->simplify);
  EXPECT_EQ(r->plugins, std::vector<std::string>{(dir_ / "plug.so").string()});
  ASSERT_EQ(r->problems.size(), 2u);
  const Problem& a = r->problems[0];
  EXPECT_EQ(a.map, (dir_ / "m.bt").string());
  EXPECT_EQ(a.vehicle, "auv");
  EXPECT_EQ(a.start, "1,2,3,90");
  EXPECT_EQ(a.action, "straight");
  ASSERT_EQ(a.params.size(), 2u);
  EXPECT_EQ(a.params[0].key, "LENGTH");
  EXPECT_EQ(a.params[0].value, "4");
  EXPECT_EQ(a.params[0].where.line, 15);
  const Problem& b = r->problems[1];
  EXPECT_TRUE(b.if_present);
  EXPECT_EQ(b.start, "home");
  EXPECT_EQ(b.action, "goto");
  EXPECT_EQ(b.vehicle, "multirotor");
  ASSERT_EQ(r->planners.size(), 2u);
  EXPECT_EQ(r->planners[0].name, "RRTConnect");
  EXPECT_EQ(r->planners[1].planner, "RRTstar");
  EXPECT_EQ(r->planners[1].name, "RRTstar_r2");
  ASSERT_EQ(r->planners[1].settings.size(), 2u);
  EXPECT_EQ(r->planners[1].settings[0].key, "range");
  EXPECT_EQ(r->planners[1].settings[0].value, "2");
}

TEST_F(SpecTest, DefaultsAndJson) {
  const auto r = parse(R"({"problems": [{"name": "p", "map": "m.bt", "start": "1,2,3",
    "params": {"X": 4}}], "planners": ["RRTConnect"]})");
  ASSERT_TRUE(r) << support::format_error(r.error().front());
  EXPECT_EQ(r->name, "s");  // the file's stem
  EXPECT_EQ(r->seed, 1u);
  EXPECT_EQ(r->runs, 10u);
  EXPECT_EQ(r->time_limit, 1.0);
  EXPECT_EQ(r->memory_limit_mib, 1024);
  EXPECT_TRUE(r->simplify);
  EXPECT_EQ(r->problems[0].start, "1,2,3");
}

TEST_F(SpecTest, RunSeedsDependOnTheRunOnly) {
  EXPECT_EQ(run_seed(1, "p", "RRT", 0), run_seed(1, "p", "RRT", 0));
  EXPECT_NE(run_seed(1, "p", "RRT", 0), run_seed(1, "p", "RRT", 1));
  EXPECT_NE(run_seed(1, "p", "RRT", 0), run_seed(2, "p", "RRT", 0));
  EXPECT_NE(run_seed(1, "p", "RRT", 0), run_seed(1, "q", "RRT", 0));
  EXPECT_NE(run_seed(1, "p", "RRT", 0), run_seed(1, "p", "EST", 0));
}

TEST_F(SpecTest, TwinsUnderTheTwoCheckersShareTheirSeedName) {
  const auto r = parse(
      "problems:\n"
      "  - {name: hop_field, map: m.bt, start: [1, 2, 3], checker: field}\n"
      "  - {name: hop_fcl, map: m.bt, start: [1, 2, 3], checker: fcl}\n"
      "  - {name: hop2_field, map: m.bt, start: [1, 2, 3]}\n"
      "  - {name: hop2_fcl, map: m.bt, start: [1, 2, 3]}\n"
      "  - {name: _fcl, map: m.bt, start: [1, 2, 3], checker: fcl}\n"
      "  - {name: hop_ompl_fcl, map: m.bt, start: [1, 2, 3], checker: ompl-fcl}\n"
      "planners: [RRTConnect]\n");
  ASSERT_TRUE(r) << support::format_error(r.error().front());
  const auto& p = r->problems;
  EXPECT_EQ(seed_name(p[0]), "hop");
  EXPECT_EQ(seed_name(p[1]), "hop");
  EXPECT_EQ(seed_name(p[2]), "hop2");      // the default checker is the field
  EXPECT_EQ(seed_name(p[3]), "hop2_fcl");  // names a checker it does not use
  EXPECT_EQ(seed_name(p[4]), "_fcl");      // a name is never emptied
  EXPECT_EQ(seed_name(p[5]), "hop");
}

TEST_F(SpecTest, FileLevelErrors) {
  EXPECT_THAT(errors_of("problems: [\n"), HasSubstr("s.yaml:2:1: "));
  EXPECT_EQ(errors_of("- 1\n"),
            "s.yaml:1:1: a bench spec is a map with \"problems\" and \"planners\" lists");
  EXPECT_EQ(errors_of("planners: [RRT]\n"), "s.yaml:1:1: the spec has no \"problems\" list");
  EXPECT_EQ(errors_of("problems: []\nplanners: [RRT]\n"),
            "s.yaml:1:11: \"problems\" must be a non-empty list");
  EXPECT_EQ(errors_of(with_problem("", "")), "s.yaml:1:1: the spec has no \"planners\" list");
  EXPECT_EQ(errors_of(with_problem("", "planners: {}\n")),
            "s.yaml:5:11: \"planners\" must be a non-empty list");
  EXPECT_THAT(errors_of("colour: red\n" + with_problem("")),
              HasSubstr("s.yaml:1:1: unknown key \"colour\" in the bench spec (known: name,"));
  EXPECT_THAT(errors_of(with_problem("") + "name: a b\n"),
              HasSubstr("s.yaml:6:7: name \"a b\": use letters"));
}

TEST_F(SpecTest, ScalarErrors) {
  const std::string p = with_problem("");
  EXPECT_EQ(errors_of("seed: 0\n" + p),
            "s.yaml:1:7: seed must be between 1 and 4294967295 (OMPL's seeds are 32-bit, not 0)");
  EXPECT_THAT(errors_of("seed: x\n" + p), HasSubstr("s.yaml:1:7: seed must be a whole number"));
  EXPECT_EQ(errors_of("runs: 0\n" + p), "s.yaml:1:7: runs must be between 1 and 100000");
  EXPECT_EQ(errors_of("time_limit: -1\n" + p),
            "s.yaml:1:13: time_limit must be greater than 0 (got -1)");
  EXPECT_EQ(errors_of("memory_limit: 10\n" + p),
            "s.yaml:1:15: memory_limit is in MiB and must be from 64 to 1073741824");
  // Beyond these the default budgets, the wall limit and the child's address space overflowed.
  EXPECT_EQ(errors_of("time_limit: 1e300\n" + p), "s.yaml:1:13: time_limit must be at most 1e9 s");
  EXPECT_EQ(errors_of("memory_limit: 1e30\n" + p),
            "s.yaml:1:15: memory_limit is in MiB and must be from 64 to 1073741824");
  EXPECT_EQ(errors_of("simplify: maybe\n" + p), "s.yaml:1:11: simplify must be true or false");
  EXPECT_EQ(errors_of("budget: 5\n" + p),
            "s.yaml:1:9: budget must be a map {checks: N, iterations: N}");
  EXPECT_THAT(errors_of("budget: {work: 5}\n" + p),
              HasSubstr("s.yaml:1:10: unknown key \"work\" in budget"));
  EXPECT_THAT(errors_of("budget: {checks: -5}\n" + p),
              HasSubstr("s.yaml:1:18: budget.checks must be a whole number"));
  EXPECT_EQ(errors_of("plugins: x.so\n" + p),
            "s.yaml:1:10: plugins must be a list of planner plugin files");
  EXPECT_THAT(errors_of("plugins: [x.so]\n" + p),
              HasSubstr("s.yaml:1:11: plugin \"x.so\": no such file"));
}

TEST_F(SpecTest, ProblemErrors) {
  const std::string planners = "planners: [RRTConnect]\n";
  EXPECT_EQ(errors_of("problems: [3]\n" + planners),
            "s.yaml:1:12: a problem must be a map (name, map, start, action, params)");
  EXPECT_EQ(errors_of("problems:\n  - {map: m.bt, start: [1, 2, 3], params: {X: 1}}\n" + planners),
            "s.yaml:2:5: a problem needs a \"name\"");
  EXPECT_THAT(errors_of("problems:\n  - {name: a/b, map: m.bt, start: [1,2,3], params: {X: 1}}\n" +
                        planners),
              HasSubstr("s.yaml:2:12: problem name \"a/b\": use letters"));
  EXPECT_EQ(errors_of("problems:\n  - {name: a, start: [1,2,3], params: {X: 1}}\n" + planners),
            "s.yaml:2:5: a problem needs a \"map\" (an OctoMap .bt file)");
  EXPECT_THAT(errors_of("problems:\n  - {name: a, map: no.bt, start: [1,2,3], params: {X: 1}}\n" +
                        planners),
              HasSubstr("s.yaml:2:20: map \"no.bt\": no such file"));
  EXPECT_EQ(
      errors_of("problems:\n  - {name: a, map: m.bt, params: {X: 1}}\n" + planners),
      "s.yaml:2:5: a problem needs a \"start\" ([x, y, z, yaw°] or a named point of the map)");
  EXPECT_EQ(
      errors_of("problems:\n  - {name: a, map: m.bt, start: [1, 2], params: {X: 1}}\n" + planners),
      "s.yaml:2:33: start must be [x, y, z] or [x, y, z, yaw] (yaw in degrees)");
  EXPECT_EQ(errors_of("problems:\n  - {name: a, map: m.bt, start: [1, b, 3]}\n" + planners),
            "s.yaml:2:37: a start coordinate must be a number");
  EXPECT_THAT(errors_of(with_problem("    colour: red\n")),
              HasSubstr("s.yaml:5:5: unknown key \"colour\" in a problem"));
  EXPECT_EQ(errors_of(with_problem("    checker: quick\n")),
            "s.yaml:5:14: checker \"quick\": use field (the default), fcl or ompl-fcl");
  EXPECT_EQ(parse(with_problem(""))->problems[0].checker, Checker::Field);
  EXPECT_EQ(parse(with_problem("    checker: fcl\n"))->problems[0].checker, Checker::Fcl);
  EXPECT_EQ(parse(with_problem("    checker: field\n"))->problems[0].checker, Checker::Field);
  EXPECT_EQ(parse(with_problem("    checker: ompl-fcl\n"))->problems[0].checker, Checker::OmplFcl);
  EXPECT_THAT(errors_of(with_problem("    if_present: sometimes\n")),
              HasSubstr("s.yaml:5:17: if_present must be true or false"));
  EXPECT_THAT(errors_of(with_problem("    vehicle: ./nothere.yaml\n")),
              HasSubstr("s.yaml:5:14: vehicle \"./nothere.yaml\": no such file"));
  EXPECT_EQ(errors_of(with_problem("    action: fly\n")),
            "s.yaml:5:13: unknown action \"fly\" (known: goto, straight, curve, tunnel)");
  EXPECT_EQ(errors_of(with_problem("    params: {LENGTH: 3}\n")),
            "s.yaml:5:14: goto has no parameter \"LENGTH\" (known: X, Y, Z, YAW, TARGET)");
  EXPECT_EQ(errors_of(with_problem("    params: {X: far}\n")), "s.yaml:5:17: X must be a number");
  EXPECT_EQ(errors_of(with_problem("    params: [1]\n")),
            "s.yaml:5:13: params must be a map of action parameters (KEY: value)");
  EXPECT_EQ(errors_of(with_problem("    action: straight\n    params: {CLIMB: 1}\n")),
            "s.yaml:6:13: straight needs LENGTH");
  EXPECT_EQ(errors_of("problems:\n  - {name: a, map: m.bt, start: [1,2,3]}\n  - {name: a, map: "
                      "m.bt, start: [1,2,3]}\n" +
                      planners),
            "s.yaml:3:12: problem name \"a\" is used twice");
}

TEST_F(SpecTest, PlannerErrors) {
  EXPECT_THAT(errors_of(with_problem("", "planners: [RRTWarp]\n")),
              HasSubstr("s.yaml:5:12: unknown planner \"RRTWarp\" (known: RRTConnect, RRT,"));
  EXPECT_EQ(
      errors_of(with_problem("", "planners: [[RRT]]\n")),
      "s.yaml:5:12: a planner is a name or a map {planner: NAME, name: LABEL, settings: {…}}");
  EXPECT_EQ(errors_of(with_problem("", "planners: [{name: x}]\n")),
            "s.yaml:5:12: a planner entry needs \"planner\" (an OMPL planner name)");
  EXPECT_THAT(errors_of(with_problem("", "planners: [{planner: RRT, speed: 2}]\n")),
              HasSubstr("s.yaml:5:27: unknown key \"speed\" in a planner"));
  EXPECT_EQ(errors_of(with_problem("", "planners: [{planner: RRT, settings: 2}]\n")),
            "s.yaml:5:37: settings must be a map of OMPL planner parameters (range: 2 …)");
  EXPECT_THAT(errors_of(with_problem("", "planners: [{planner: RRT, name: 'a b'}]\n")),
              HasSubstr("s.yaml:5:33: planner name \"a b\": use letters"));
  EXPECT_EQ(errors_of(with_problem("", "planners: [RRT, RRT]\n")),
            "s.yaml:5:17: planner name \"RRT\" is used twice (give each a \"name\")");
}

TEST_F(SpecTest, AnUnreadableFileIsAnError) {
  const auto r = load_bench_spec(dir_ / "none.yaml");
  ASSERT_FALSE(r);
  EXPECT_EQ(support::format_error(r.error().front()),
            (dir_ / "none.yaml").string() + ": cannot open: No such file or directory");
}

}  // namespace
}  // namespace manobra::benchmark::test
