// Spec parsing: the format (YAML and JSON), defaults, seeds, and every error with its place.
#include "manobra/batch/spec.h"

#include "batch_test_util.h"
#include "manobra/support/text.h"

namespace manobra::batch::test {
namespace {

class SpecTest : public BatchTest {
 protected:
  void SetUp() override {
    BatchTest::SetUp();
    write("m.mis", kOneSecond);
  }
  SpecResult parse(const std::string& text) { return parse_spec(text, "s.yaml", dir_); }
  /// The single error of `text`, formatted.
  std::string error_of(const std::string& text) {
    const auto r = parse(text);
    if (r) return "(no error)";
    std::string all;
    for (const auto& e : r.error()) all += (all.empty() ? "" : " | ") + format_error(e);
    return all;
  }
};

TEST_F(SpecTest, ReadsEveryFieldOfACase) {
  write("world.bt", "x");
  write("plug.so", "x");
  const auto r = parse(R"(name: demo
defaults:
  wall_limit: 5
  expect: {result: timeout}
cases:
  - name: full
    mission: m.mis
    map: world.bt
    vehicle: quadrotor
    start: [1, 2, 3.5, 90]
    seeds: {from: 3, to: 6}
    events: ["t=12 box=1,2,3,1,1,1"]
    plugins: [plug.so]
    args: [--realtime]
    time_limit: 200
    step: 0.05
    memory_limit: 512
    expect:
      result: completed
      visited: [a, b]
      not_visited: c
      max_mission_time: 2
      min_clearance: 0.25
      no_collision: true
      trace:
        - {event: transition, target: b, before: 1.5, after: 0.5}
        - {event: error, absent: true}
  - mission: m.mis
    seeds: "7..9"
)");
  ASSERT_TRUE(r) << format_error(r.error().front());
  ASSERT_EQ(r->cases.size(), 2u);
  const Case& c = r->cases[0];
  EXPECT_EQ(c.name, "full");
  EXPECT_EQ(c.mission, (dir_ / "m.mis").string());
  EXPECT_EQ(c.map, (dir_ / "world.bt").string());
  EXPECT_EQ(c.vehicle, "quadrotor");
  EXPECT_EQ(c.start, "1,2,3.5,90");
  EXPECT_EQ(c.seeds, (std::vector<std::uint64_t>{3, 4, 5, 6}));
  EXPECT_EQ(c.events, std::vector<std::string>{"t=12 box=1,2,3,1,1,1"});
  EXPECT_EQ(c.plugins, std::vector<std::string>{(dir_ / "plug.so").string()});
  EXPECT_EQ(c.args, std::vector<std::string>{"--realtime"});
  EXPECT_EQ(c.time_limit, 200);
  EXPECT_EQ(c.step, 0.05);
  EXPECT_EQ(c.wall_limit, 5);
  EXPECT_EQ(c.memory_limit_mib, 512u);
  EXPECT_EQ(c.expect.result, "completed");
  EXPECT_EQ(c.expect.visited, (std::vector<std::string>{"a", "b"}));
  EXPECT_EQ(c.expect.not_visited, std::vector<std::string>{"c"});
  EXPECT_EQ(c.expect.max_mission_time, 2);
  EXPECT_EQ(c.expect.min_clearance, 0.25);
  EXPECT_TRUE(c.expect.no_collision);
  ASSERT_EQ(c.expect.trace.size(), 2u);
  EXPECT_EQ(c.expect.trace[0].event, "transition");
  EXPECT_EQ(c.expect.trace[0].match,
            (std::vector<std::pair<std::string, std::string>>{{"target", "b"}}));
  EXPECT_EQ(c.expect.trace[0].before, 1.5);
  EXPECT_EQ(c.expect.trace[0].after, 0.5);
  EXPECT_TRUE(c.expect.trace[1].absent);
  EXPECT_EQ(c.where, "s.yaml:6:5");
  // The second case: named after its mission, defaults applied, a textual range.
  const Case& d = r->cases[1];
  EXPECT_EQ(d.name, "m");
  EXPECT_EQ(d.seeds, (std::vector<std::uint64_t>{7, 8, 9}));
  EXPECT_EQ(d.wall_limit, 5);
  EXPECT_EQ(d.expect.result, "timeout");
  EXPECT_EQ(d.time_limit, 3600);
}

TEST_F(SpecTest, JsonIsASpecToo) {
  const auto r = parse(R"({"cases": [{"name": "j", "mission": "m.mis", "seeds": [1, 5],
                           "expect": {"result": "any", "visited": ["b"]}}]})");
  ASSERT_TRUE(r);
  EXPECT_EQ(r->cases[0].seeds, (std::vector<std::uint64_t>{1, 5}));
  EXPECT_FALSE(r->cases[0].expect.result.has_value());
}

TEST_F(SpecTest, EveryOutcomeIsAResultToExpect) {
  for (const char* result :
       {"completed", "completed with failures", "aborted", "timeout", "failed"}) {
    const auto r =
        parse(std::string("cases:\n  - mission: m.mis\n    expect: {result: ") + result + "}\n");
    ASSERT_TRUE(r) << result;
    EXPECT_EQ(r->cases[0].expect.result, result);
  }
}

TEST_F(SpecTest, DefaultsAreSeedZeroAndCompleted) {
  const auto r = parse("cases:\n  - mission: m.mis\n");
  ASSERT_TRUE(r);
  EXPECT_EQ(r->cases[0].seeds, std::vector<std::uint64_t>{0});
  EXPECT_EQ(r->cases[0].expect.result, "completed");
  EXPECT_EQ(r->cases[0].wall_limit, 60);
}

TEST_F(SpecTest, LoadSpecResolvesPathsFromTheSpecDirectory) {
  write("specs/s.yaml", "cases:\n  - mission: ../m.mis\n");
  const auto r = load_spec(dir_ / "specs/s.yaml");
  ASSERT_TRUE(r);
  EXPECT_EQ(r->cases[0].mission, (dir_ / "m.mis").string());
  EXPECT_EQ(r->hash, support::fnv1a("cases:\n  - mission: ../m.mis\n"));
}

TEST_F(SpecTest, UnreadableFile) {
  const auto r = load_spec(dir_ / "nope.yaml");
  ASSERT_FALSE(r);
  EXPECT_EQ(format_error(r.error()[0]),
            (dir_ / "nope.yaml").string() + ": cannot open: No such file or directory");
}

TEST_F(SpecTest, SyntaxErrorsNameLineAndColumn) {
  EXPECT_EQ(error_of("cases:\n  - mission: [m.mis\n"),
            "s.yaml:3:1: end of sequence flow not found");
  EXPECT_EQ(error_of("{\"cases\": [}"), "s.yaml:1:12: illegal flow end");
}

TEST_F(SpecTest, StructureErrors) {
  EXPECT_EQ(error_of("- a\n"),
            "s.yaml:1:1: a spec is a map with a \"cases\" list (and optional "
            "\"defaults\")");
  EXPECT_EQ(error_of("name: x\n"), "s.yaml:1:1: the spec has no \"cases\" list");
  EXPECT_EQ(error_of("cases: []\n"), "s.yaml:1:8: \"cases\" must be a non-empty list of cases");
  EXPECT_EQ(error_of("cases:\n  - m.mis\n"),
            "s.yaml:2:5: a case must be a map (with at least \"mission\")");
  EXPECT_EQ(error_of("defaults: 3\ncases:\n  - mission: m.mis\n"),
            "s.yaml:1:11: \"defaults\" must be a map of case settings");
  EXPECT_EQ(error_of("cases:\n  - mision: m.mis\n"),
            "s.yaml:2:5: unknown key \"mision\" in a case (known: map, vehicle, start, seeds, "
            "events, plugins, args, time_limit, step, wall_limit, memory_limit, expect, name, "
            "mission) | s.yaml:2:5: a case needs \"mission\" (a mission file)");
  EXPECT_EQ(error_of("kases: []\ncases:\n  - mission: m.mis\n"),
            "s.yaml:1:1: unknown key \"kases\" in the spec (known: name, defaults, cases)");
  EXPECT_EQ(error_of("defaults: {mission: m.mis}\ncases:\n  - mission: m.mis\n"),
            "s.yaml:1:12: unknown key \"mission\" in \"defaults\" (known: map, vehicle, start, "
            "seeds, events, plugins, args, time_limit, step, wall_limit, memory_limit, expect)");
}

TEST_F(SpecTest, FileAndNameErrors) {
  EXPECT_EQ(
      error_of("cases:\n  - mission: gone.mis\n"),
      "s.yaml:2:14: mission \"gone.mis\": no such file (" + (dir_ / "gone.mis").string() + ")");
  EXPECT_EQ(error_of("cases:\n  - {mission: m.mis, map: no.bt}\n"),
            "s.yaml:2:27: map \"no.bt\": no such file (" + (dir_ / "no.bt").string() + ")");
  EXPECT_EQ(
      error_of("cases:\n  - {mission: m.mis, vehicle: v/car.yaml}\n"),
      "s.yaml:2:31: vehicle \"v/car.yaml\": no such file (" + (dir_ / "v/car.yaml").string() + ")");
  EXPECT_EQ(error_of("cases:\n  - {mission: m.mis, plugins: [x.so]}\n"),
            "s.yaml:2:32: plugin \"x.so\": no such file (" + (dir_ / "x.so").string() + ")");
  EXPECT_EQ(error_of("cases:\n  - {mission: m.mis, name: \"a b\"}\n"),
            "s.yaml:2:28: case name \"a b\" must be letters, digits, '_', '-' or '.'");
  EXPECT_EQ(error_of("cases:\n  - mission: m.mis\n  - mission: m.mis\n"),
            "s.yaml:3:5: case name \"m\" is used twice");
}

TEST_F(SpecTest, SeedErrors) {
  const std::string head = "cases:\n  - mission: m.mis\n    seeds: ";
  EXPECT_EQ(error_of(head + "[]\n"), "s.yaml:3:12: \"seeds\" is an empty list");
  EXPECT_EQ(error_of(head + "[1, -2]\n"),
            "s.yaml:3:16: a seed must be a whole number ≥ 0 (got \"-2\")");
  EXPECT_EQ(error_of(head + "{from: 5, to: 2}\n"),
            "s.yaml:3:12: seed range 5..2 is empty (from > to)");
  EXPECT_EQ(error_of(head + "{from: 5}\n"),
            "s.yaml:3:12: a seed range needs \"from\" and \"to\" (both included)");
  EXPECT_EQ(error_of(head + "{from: 0, to: 5000000}\n"),
            "s.yaml:3:12: seed range 0..5000000 has more than 1000000 seeds");
  EXPECT_EQ(error_of(head + "1..x\n"),
            "s.yaml:3:12: \"seeds\" \"1..x\" is not a range FROM..TO of whole numbers");
  EXPECT_EQ(error_of(head + "{from: 1, to: 2, step: 1}\n"),
            "s.yaml:3:29: unknown key \"step\" in a seed range (known: from, to)");
  // Each seed names one trace file: a seed listed twice ran twice into the same one.
  EXPECT_EQ(error_of(head + "[4, 7, 4]\n"),
            "s.yaml:3:19: seed 4 is listed twice (first at line 3, column 13)");
}

TEST_F(SpecTest, TheJobCountIsCapped) {
  // The defaults' seeds are copied into every case: 10^9 jobs from a few hundred bytes.
  std::string spec = "defaults:\n  seeds: 0..999999\ncases:\n";
  for (int i = 0; i < 1000; ++i) spec += "  - {mission: m.mis, name: c" + std::to_string(i) + "}\n";
  EXPECT_EQ(error_of(spec),
            "s.yaml:5:5: the spec makes more than 1000000 jobs (cases times seeds) by this case; "
            "split it into several specs");
  spec =
      "defaults:\n  seeds: 0..499999\ncases:\n  - {mission: m.mis, name: a}\n"
      "  - {mission: m.mis, name: b}\n";
  const auto r = parse(spec);
  ASSERT_TRUE(r);
  EXPECT_EQ(r->cases.size(), 2u);
}

TEST_F(SpecTest, ValueErrors) {
  const std::string head = "cases:\n  - mission: m.mis\n    ";
  EXPECT_EQ(error_of(head + "wall_limit: 0\n"),
            "s.yaml:3:17: \"wall_limit\" must be greater than 0 (got 0)");
  EXPECT_EQ(error_of(head + "time_limit: soon\n"), "s.yaml:3:17: \"time_limit\" must be a number");
  EXPECT_EQ(error_of(head + "time_limit: -1\n"),
            "s.yaml:3:17: \"time_limit\" must be ≥ 0 (0: no limit)");
  EXPECT_EQ(error_of(head + "step: -0.1\n"),
            "s.yaml:3:11: \"step\" must be greater than 0 (got -0.1)");
  // Beyond these the child's --until/--step microseconds and RLIMIT_AS bytes overflowed.
  EXPECT_EQ(error_of(head + "time_limit: 1e300\n"),
            "s.yaml:3:17: \"time_limit\" must be at most 1e9 s");
  // The step is what every child's --step takes: 1e-6 to 60 s (each child refused 1e-7 or 61).
  EXPECT_EQ(
      error_of(head + "step: 2e9\n"),
      "s.yaml:3:11: \"step\" must be from 1e-06 to 60 s (as manobra run --step), not 2000000000");
  EXPECT_EQ(error_of(head + "step: 61\n"),
            "s.yaml:3:11: \"step\" must be from 1e-06 to 60 s (as manobra run --step), not 61");
  EXPECT_EQ(error_of(head + "step: 0.0000001\n"),
            "s.yaml:3:11: \"step\" must be from 1e-06 to 60 s (as manobra run --step), not 1e-07");
  EXPECT_TRUE(parse(head + "step: 0.000001\n"));
  EXPECT_TRUE(parse(head + "step: 60\n"));
  EXPECT_EQ(error_of(head + "wall_limit: 1e10\n"),
            "s.yaml:3:17: \"wall_limit\" must be at most 1e9 s");
  EXPECT_EQ(error_of(head + "memory_limit: 17592186044416\n"),
            "s.yaml:3:19: \"memory_limit\" must be at most 1073741824 MiB");
  EXPECT_EQ(error_of(head + "memory_limit: 1.5\n"),
            "s.yaml:3:19: \"memory_limit\" (MiB) must be a whole number ≥ 0 (got \"1.5\")");
  EXPECT_EQ(error_of(head + "start: [1, 2]\n"),
            "s.yaml:3:12: \"start\" must be x,y,z or x,y,z,yaw (numbers; a list or a text)");
  EXPECT_EQ(error_of(head + "start: \"1,2,x\"\n"),
            "s.yaml:3:12: \"start\" must be x,y,z or x,y,z,yaw (numbers; a list or a text)");
  EXPECT_EQ(error_of(head + "events: {t: 1}\n"),
            "s.yaml:3:13: \"events\" must be a text or a list of texts");
  EXPECT_EQ(error_of(head + "args: [[x]]\n"),
            "s.yaml:3:12: \"args\" entry must be a non-empty text");
}

TEST_F(SpecTest, ExpectationErrors) {
  const std::string head = "cases:\n  - mission: m.mis\n    expect: ";
  EXPECT_EQ(error_of(head + "completed\n"),
            "s.yaml:3:13: \"expect\" must be a map of expectations");
  EXPECT_EQ(error_of(head + "{result: done}\n"),
            "s.yaml:3:22: \"result\" must be completed, completed with failures, aborted, "
            "timeout, failed or any (got \"done\")");
  EXPECT_EQ(error_of(head + "{max_mission_time: -3}\n"),
            "s.yaml:3:32: \"max_mission_time\" must be greater than 0 (got -3)");
  EXPECT_EQ(error_of(head + "{min_clearance: wide}\n"),
            "s.yaml:3:29: \"min_clearance\" must be a number");
  EXPECT_EQ(error_of(head + "{no_collision: maybe}\n"),
            "s.yaml:3:28: \"no_collision\" must be true or false");
  EXPECT_EQ(error_of(head + "{visited: {a: 1}}\n"),
            "s.yaml:3:23: \"visited\" must be a text or a list of texts");
  EXPECT_EQ(error_of(head + "{collisions: 0}\n"),
            "s.yaml:3:14: unknown key \"collisions\" in \"expect\" (known: result, visited, "
            "not_visited, max_mission_time, min_clearance, no_collision, trace)");
  EXPECT_EQ(error_of(head + "{trace: {event: x}}\n"),
            "s.yaml:3:21: \"trace\" must be a list of trace conditions");
  EXPECT_EQ(error_of(head + "{trace: [x]}\n"),
            "s.yaml:3:22: a trace condition is a map: {event: NAME, KEY: VALUE…, before: T, "
            "after: T}");
  EXPECT_EQ(error_of(head + "{trace: [{target: b}]}\n"),
            "s.yaml:3:22: a trace condition needs \"event\" (the trace's event name)");
  EXPECT_EQ(error_of(head + "{trace: [{event: x, before: soon}]}\n"),
            "s.yaml:3:41: \"before\" must be a number");
  EXPECT_EQ(error_of(head + "{trace: [{event: x, after: 3, before: 2}]}\n"),
            "s.yaml:3:22: \"after\" must be earlier than \"before\"");
  EXPECT_EQ(error_of(head + "{trace: [{event: x, target: [a]}]}\n"),
            "s.yaml:3:41: trace key \"target\" must be matched by a single value");
  EXPECT_EQ(error_of(head + "{trace: [{event: x, absent: often}]}\n"),
            "s.yaml:3:41: \"absent\" must be true or false");
}

TEST_F(SpecTest, EveryErrorOfAFileIsReported) {
  const auto r = parse("cases:\n  - mission: a.mis\n  - mission: m.mis\n    seeds: [x]\n");
  ASSERT_FALSE(r);
  ASSERT_EQ(r.error().size(), 2u);
  EXPECT_EQ(r.error()[0].line, 2);
  EXPECT_EQ(r.error()[1].line, 4);
}

}  // namespace
}  // namespace manobra::batch::test
