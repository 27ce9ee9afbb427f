// `manobra batch` end to end: real `manobra run` children, crashes, hangs, out of memory,
// outputs, exit codes, sharding and merge.
#include "batch_test_util.h"
#include "slowdown.h"

namespace manobra::batch::test {
namespace {

class Command : public BatchTest {
 protected:
  void SetUp() override {
    BatchTest::SetUp();
    write("ok.mis", kOneSecond);
    write("crash.mis", one_action("crash"));
    write("hang.mis", one_action("hang"));
    write("hog.mis", one_action("hog"));
    write("report.mis", one_action("report", " CLEARANCE=\"0.2\""));
    write("collide.mis", one_action("collide"));
    write("broken.mis", one_action("wiat"));
  }
  std::string plugin() const { return std::string("    plugins: [") + TROUBLE_PLUGIN + "]\n"; }
};

TEST_F(Command, PassingCasesExitZeroAndKeepNoTraces) {
  write("s.yaml",
        "cases:\n  - mission: ok.mis\n    seeds: {from: 1, to: 4}\n    expect:\n"
        "      visited: [a, b]\n      max_mission_time: 1.5\n"
        "      trace: [{event: transition, target: b, before: 1.01}]\n");
  const auto r = manobra("batch s.yaml -j 2 --json r.json --junit r.xml");
  EXPECT_EQ(r.exit, 0) << r.out << r.err;
  EXPECT_NE(r.out.find("4 job(s): 4 passed, 0 failed"), std::string::npos) << r.out;
  EXPECT_NE(r.err.find("[4/4] passed ok seed="), std::string::npos) << r.err;  // not a terminal
  const auto j = json_file("r.json");
  ASSERT_EQ(j["jobs"].size(), 4u);
  EXPECT_EQ(j["jobs"][3]["seed"], 4);
  EXPECT_EQ(j["jobs"][3]["verdict"], "passed");
  EXPECT_EQ(j["jobs"][3]["mission_time"], 1.5);
  EXPECT_FALSE(fs::exists(dir_ / "batch-out/ok/seed-1.jsonl"));
  EXPECT_NE(slurp(dir_ / "r.xml").find("tests=\"4\" failures=\"0\" errors=\"0\""),
            std::string::npos);
  // The missions' own .log stays untouched: children write theirs into the output directory.
  EXPECT_FALSE(fs::exists(dir_ / "ok.log"));
}

TEST_F(Command, FailedExpectationsKeepTheTraceAndExitOne) {
  write("s.yaml",
        "cases:\n  - mission: ok.mis\n    expect: {result: aborted, not_visited: [b], "
        "max_mission_time: 1}\n");
  const auto r = manobra("batch s.yaml --json r.json --out out");
  EXPECT_EQ(r.exit, 1) << r.out << r.err;
  const auto j = json_file("r.json")["jobs"][0];
  EXPECT_EQ(j["verdict"], "failed");
  EXPECT_EQ(j["failures"], (nlohmann::json{"result completed (expected aborted)",
                                           "maneuver b was visited (it must not be)",
                                           "mission time 1.5 s (at most 1 s)"}));
  EXPECT_EQ(j["trace_file"], "ok/seed-0.jsonl");
  const std::string trace = slurp(dir_ / "out/ok/seed-0.jsonl");
  EXPECT_NE(trace.find("\"event\":\"mission_end\",\"result\":\"completed\""), std::string::npos);
  EXPECT_EQ(j["trace_tail"].back(),
            trace.substr(trace.rfind('\n', trace.size() - 2) + 1,
                         trace.size() - trace.rfind('\n', trace.size() - 2) - 2));
}

TEST_F(Command, ARunThatFailedOnTheWayToEndIsNotCompleted) {
  // The set is refused (300 does not fit an unsigned char); failed leads to END all the same.
  write("f.mis", R"(<VAR> {N="x" TYPE="unsigned char" VAL="0"} {N="big" TYPE="int" VAL="300"} </VAR>
<MMAN="a"> <MAC="set" VAR="x" VAL="$big"></MAC> <TTRANS="failed" JPM="END"> </MMAN>
)");
  write("s.yaml",
        "cases:\n  - {name: plain, mission: f.mis}\n"
        "  - {name: owned, mission: f.mis, expect: {result: completed with failures}}\n");
  const auto r = manobra("batch s.yaml --json r.json");
  EXPECT_EQ(r.exit, 1) << r.out << r.err;
  const auto jobs = json_file("r.json")["jobs"];
  ASSERT_EQ(jobs.size(), 2u);
  EXPECT_EQ(jobs[0]["verdict"], "failed");
  EXPECT_EQ(jobs[0]["result"], "completed with failures");
  EXPECT_EQ(jobs[0]["exit_code"], 5);
  EXPECT_EQ(jobs[0]["failures"],
            (nlohmann::json{"result completed with failures (expected completed): every "
                            "sequence reached END; 1 action failed: set in a at 0.01 s"}));
  EXPECT_EQ(jobs[1]["verdict"], "passed") << jobs[1].dump();
  EXPECT_EQ(jobs[1]["result"], "completed with failures");
}

TEST_F(Command, ClearanceAndCollisionFromTheChildsTrace) {
  // report: min_clearance 0.2 + 0.1 × seed → seeds 0 and 1 are below 0.3, 2 and 3 are not.
  write("s.yaml", "cases:\n  - mission: report.mis\n    seeds: [0, 1, 2, 3]\n" + plugin() +
                      "    expect: {min_clearance: 0.35, no_collision: true}\n"
                      "  - mission: collide.mis\n" +
                      plugin() + "    expect: {no_collision: true}\n");
  const auto r = manobra("batch s.yaml --json r.json");
  EXPECT_EQ(r.exit, 1) << r.out << r.err;
  const auto jobs = json_file("r.json")["jobs"];
  ASSERT_EQ(jobs.size(), 5u);
  EXPECT_EQ(jobs[0]["failures"][0], "minimum clearance 0.2 m (at least 0.35 m)");
  EXPECT_EQ(jobs[1]["verdict"], "failed");
  EXPECT_EQ(jobs[2]["verdict"], "passed");
  EXPECT_EQ(jobs[3]["verdict"], "passed");
  EXPECT_EQ(jobs[4]["failures"][0], "1 collision(s), the first at 0 s");
}

TEST_F(Command, CrashHangAndOutOfMemoryAreResultsAndTheBatchGoesOn) {
  write("s.yaml", "defaults:\n  wall_limit: 20\ncases:\n  - mission: crash.mis\n" + plugin() +
                      "  - mission: hang.mis\n    wall_limit: 1.5\n" + plugin() +
                      "  - mission: hog.mis\n    memory_limit: 400\n" + plugin() +
                      "  - mission: broken.mis\n  - mission: ok.mis\n");
  const auto r = manobra("batch s.yaml -j 2 --grace 0.5 --json r.json --junit r.xml");
  EXPECT_EQ(r.exit, 1) << r.out << r.err;
  const auto jobs = json_file("r.json")["jobs"];
  ASSERT_EQ(jobs.size(), 5u);
  EXPECT_EQ(jobs[0]["verdict"], "crashed");
  EXPECT_EQ(jobs[0]["signal"], "SIGSEGV");
  EXPECT_EQ(jobs[0]["failures"][0], "crashed: SIGSEGV (Segmentation fault)");
  // What the child wrote before it died is kept (manobra run buffers its trace until the end).
  EXPECT_TRUE(jobs[0]["trace_tail"].is_array());
  if (manobra::test::kAddressSanitizer) {
    // There the limit is AddressSanitizer's RSS limit (batch/src/runner.cpp): it ends the child
    // itself, which the batch reports as it reports any failed run, and the batch goes on.
    EXPECT_EQ(jobs[2]["verdict"], "error") << jobs[2].dump();
    EXPECT_EQ(jobs[2]["failures"][0], "manobra run exited 1 (the trace has no mission_end)");
  } else {
    EXPECT_NE(jobs[2]["output_tail"].dump().find("std::bad_alloc"), std::string::npos);
    EXPECT_EQ(jobs[2]["verdict"], "out_of_memory");
    EXPECT_EQ(jobs[2]["failures"][0], "out of memory (limit 400 MiB); killed by SIGABRT");
  }
  // hang ignores SIGTERM (its step never returns, and a simulated run has no call limit unless
  // given one): SIGKILL after the grace.
  EXPECT_EQ(jobs[1]["verdict"], "timed_out");
  EXPECT_EQ(jobs[1]["signal"], "SIGKILL");
  EXPECT_EQ(jobs[1]["failures"][0], "wall limit of 1.5 s exceeded; stopped by SIGKILL");
  EXPECT_GE(jobs[1]["wall_time"].get<double>(), 1.5);
  EXPECT_EQ(jobs[3]["verdict"], "error");
  EXPECT_EQ(jobs[3]["failures"][0], "manobra run exited 1 (the trace has no mission_end)");
  EXPECT_NE(jobs[3]["failures"].dump().find("unknown action \\\"wiat\\\""), std::string::npos)
      << jobs[3].dump();
  EXPECT_EQ(jobs[4]["verdict"], "passed");
  const std::string x = slurp(dir_ / "r.xml");
  EXPECT_NE(x.find("tests=\"5\" failures=\"0\" errors=\"4\""), std::string::npos) << x;
  // No child outlives the batch (the hanging one was killed, every one reaped).
  EXPECT_EQ(processes_mentioning((dir_ / "hang.mis").string()), 0);
  EXPECT_EQ(processes_mentioning((dir_ / "hog.mis").string()), 0);
}

TEST_F(Command, ResultsOverTheSpecOrOneAnotherAreRefused) {
  const std::string text = "cases:\n  - mission: ok.mis\n";
  write("s.yaml", text);
  auto r = manobra("batch s.yaml --json s.yaml");
  EXPECT_EQ(r.exit, 2);
  EXPECT_EQ(r.err, "manobra batch: --json (s.yaml) would overwrite the spec (s.yaml); refusing\n");
  r = manobra("batch s.yaml --json r.out --junit r.out");
  EXPECT_EQ(r.exit, 2);
  EXPECT_EQ(r.err,
            "manobra batch: --json and --junit would both be written to r.out; give them "
            "different paths\n");
  r = manobra("batch merge s.yaml --json s.yaml");
  EXPECT_EQ(r.exit, 2);
  EXPECT_EQ(r.err,
            "manobra batch: --json (s.yaml) would overwrite the results (s.yaml); refusing\n");
  EXPECT_EQ(slurp(dir_ / "s.yaml"), text);
}

TEST_F(Command, ALimitTooSmallToStartTheChildIsOutOfMemoryNotACrash) {
  if (manobra::test::kAddressSanitizer)
    GTEST_SKIP() << "there the limit is AddressSanitizer's RSS limit";
  // 1 MiB of address space: the kernel cannot even load manobra and kills it with SIGSEGV.
  write("ok.mis", one_action("wait", " DURATION=\"1\""));
  write("s.yaml", "cases:\n  - {mission: ok.mis, memory_limit: 1}\n");
  const auto r = manobra("batch s.yaml --json r.json");
  EXPECT_EQ(r.exit, 1) << r.out << r.err;
  const auto j = json_file("r.json")["jobs"][0];
  EXPECT_EQ(j["verdict"], "out_of_memory") << j.dump();
  EXPECT_EQ(j["failures"][0],
            "out of memory (limit 1 MiB); killed by SIGSEGV before it started: the limit is too "
            "small to load manobra")
      << j.dump();
}

TEST_F(Command, WithACallLimitAHangingStepFailsItsActionAndTheRunEndsByItself) {
  // The engine abandons the step after 0.3 s of wall time: the action fails, so `done` (all the
  // mission has left) can never fire and the run ends `failed` by itself, and manobra run exits
  // without waiting for the step (no signal needed).
  write("s.yaml",
        "cases:\n  - mission: hang.mis\n    wall_limit: 20\n    args: [--call-limit, "
        "'0.3']\n" +
            plugin() + "    expect: {result: failed, max_mission_time: 0.02}\n");
  const auto r = manobra("batch s.yaml --json r.json --out out");
  EXPECT_EQ(r.exit, 0) << r.out << r.err;
  const auto j = json_file("r.json")["jobs"][0];
  EXPECT_EQ(j["verdict"], "passed") << j.dump();
  EXPECT_EQ(j["exit_code"], 1) << j.dump();
  EXPECT_EQ(j["result"], "failed") << j.dump();
  EXPECT_EQ(j["signal"], "") << j.dump();  // it ended by itself: neither SIGTERM nor SIGKILL
  EXPECT_LT(j["wall_time"].get<double>(), 20.0);
  EXPECT_NE(j["output_tail"].dump().find("1 call(s) into actions or transitions never returned"),
            std::string::npos)
      << j.dump();
  EXPECT_EQ(processes_mentioning((dir_ / "hang.mis").string()), 0);
}

TEST_F(Command, AStopByTermIsATimeoutWhenTheRunEndsCleanly) {
  // A realtime mission of 60 s with a wall limit of 0.5 s: manobra run stops at SIGTERM.
  write("long.mis", one_action("wait", " DURATION=\"60\""));
  write("s.yaml", "cases:\n  - {mission: long.mis, wall_limit: 0.5, args: [--realtime]}\n");
  const auto r = manobra("batch s.yaml --json r.json");
  EXPECT_EQ(r.exit, 1);
  const auto j = json_file("r.json")["jobs"][0];
  EXPECT_EQ(j["verdict"], "timed_out");
  EXPECT_EQ(j["exit_code"], 3);  // aborted, trace complete
  EXPECT_EQ(j["failures"][0], "wall limit of 0.5 s exceeded; stopped by SIGTERM");
  EXPECT_EQ(j["result"], "aborted");
}

TEST_F(Command, SpecErrorsAndUsageExitTwo) {
  write("bad.yaml", "cases:\n  - mission: nope.mis\n");
  auto r = manobra("batch bad.yaml");
  EXPECT_EQ(r.exit, 2);
  EXPECT_NE(r.err.find("bad.yaml:2:14: mission \"nope.mis\": no such file"), std::string::npos)
      << r.err;
  r = manobra("batch");
  EXPECT_EQ(r.exit, 2);
  write("s.yaml", "cases:\n  - mission: ok.mis\n");
  r = manobra("batch s.yaml --shard-index 4 --shard-count 2");
  EXPECT_EQ(r.exit, 2);
  EXPECT_NE(r.err.find("shard index 4 is not below the shard count 2"), std::string::npos);
  r = manobra("batch s.yaml", "SLURM_ARRAY_TASK_ID=1");
  EXPECT_EQ(r.exit, 2);
  EXPECT_NE(r.err.find("SLURM_ARRAY_TASK_COUNT is not"), std::string::npos) << r.err;
  r = manobra("batch s.yaml --runner /nonexistent/runner --json r.json");
  EXPECT_EQ(r.exit, 1);
  EXPECT_EQ(json_file("r.json")["jobs"][0]["exit_code"], 127);
}

TEST_F(Command, PicturesAndFlownPathsAreKeptForRunsThatDidNotPassOnly) {
  // Over a map the child draws its picture and writes its flown path beside its trace.
  write("m.mis",
        R"(<MMAN="a"> <MAC="hover" DURATION="0.5"></MAC> <TTRANS="done" JPM="END"> </MMAN>)");
  write("s.yaml", "cases:\n  - name: c\n    mission: m.mis\n    map: " MANOBRA_SOURCE_DIR
                  "/maps/maze.bt\n    seeds: [1, 2]\n    expect: {max_mission_time: 10}\n"
                  "  - name: d\n    mission: m.mis\n    map: " MANOBRA_SOURCE_DIR
                  "/maps/maze.bt\n    expect: {max_mission_time: 0.1}\n");
  const auto r = manobra("batch s.yaml -j 2");
  EXPECT_EQ(r.exit, 1) << r.err;
  for (const char* ext : {".jsonl", ".flown.csv", ".flown.ply", ".png"}) {
    EXPECT_FALSE(fs::exists(dir_ / ("batch-out/c/seed-1" + std::string(ext)))) << ext;
    EXPECT_TRUE(fs::exists(dir_ / ("batch-out/d/seed-0" + std::string(ext)))) << ext;
  }
  // --keep-all keeps them for every run.
  EXPECT_EQ(manobra("batch s.yaml -j 2 --keep-all").exit, 1);
  EXPECT_TRUE(fs::exists(dir_ / "batch-out/c/seed-2.png"));
  EXPECT_TRUE(fs::exists(dir_ / "batch-out/c/seed-2.flown.csv"));
}

TEST_F(Command, ARunThatCannotStartSaysWhyOnTheProgressLine) {
  // "quadrotor" is no vehicle kind: the child's own reason, not only "exited 2".
  write("m.mis", kOneSecond);
  write("s.yaml", "cases:\n  - name: c\n    mission: m.mis\n    map: " MANOBRA_SOURCE_DIR
                  "/maps/maze.bt\n    vehicle: quadrotor\n");
  const auto r = manobra("batch s.yaml");
  EXPECT_EQ(r.exit, 1);
  EXPECT_NE(r.err.find("error c seed=0"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("exited 2 (the trace has no mission_end) | manobra: quadrotor: neither a "
                       "vehicle kind (multirotor, auv, fixed-wing, ground) nor a vehicle file"),
            std::string::npos)
      << r.out << r.err;
}

TEST_F(Command, ShardsUnionIsTheSingleRunAndMergeRebuildsIt) {
  write("s.yaml",
        "cases:\n  - {mission: ok.mis, seeds: \"0..6\"}\n"
        "  - {mission: report.mis, seeds: [3, 9, 4], plugins: [" TROUBLE_PLUGIN
        "],\n"
        "     expect: {min_clearance: 0.6}}\n"
        "  - {mission: ok.mis, name: ok_fail, seeds: [2], expect: {result: timeout}}\n");
  auto whole = manobra("batch s.yaml -j 2 --keep-traces --out whole --json whole.json");
  EXPECT_EQ(whole.exit, 1) << whole.err;
  std::string shard_files;
  for (int i = 0; i < 3; ++i) {
    const auto s = manobra(
        "batch s.yaml -j 2 --keep-traces --out part --json part" + std::to_string(i) + ".json",
        "GTEST_SHARD_INDEX=" + std::to_string(i) + " GTEST_TOTAL_SHARDS=3");
    EXPECT_EQ(s.exit, i == 1 ? 1 : 0) << i << s.err;  // shard 1 holds both failing jobs
    shard_files += " part" + std::to_string(i) + ".json";
  }
  const auto m = manobra("batch merge" + shard_files + " --json merged.json --junit merged.xml");
  EXPECT_EQ(m.exit, 1) << m.err;
  auto a = json_file("whole.json"), b = json_file("merged.json");
  ASSERT_EQ(a["jobs"].size(), 11u);
  ASSERT_EQ(b["jobs"].size(), 11u);
  for (std::size_t i = 0; i < a["jobs"].size(); ++i) {
    for (const char* k : {"case", "seed", "verdict", "result", "mission_time", "failures",
                          "trace_hash", "trace_bytes", "trace_tail", "trace_file"})
      EXPECT_EQ(a["jobs"][i][k], b["jobs"][i][k]) << i << " " << k;
    const std::string rel = a["jobs"][i]["trace_file"];
    EXPECT_EQ(slurp(dir_ / "whole" / rel), slurp(dir_ / "part" / rel)) << rel;
    EXPECT_FALSE(slurp(dir_ / "whole" / rel).empty());
  }
  EXPECT_EQ(a["totals"], b["totals"]);
  EXPECT_NE(slurp(dir_ / "merged.xml").find("tests=\"11\" failures=\"2\" errors=\"0\""),
            std::string::npos);
  // A missing shard is refused.
  const auto partial = manobra("batch merge part0.json part2.json --json x.json");
  EXPECT_EQ(partial.exit, 2);
  EXPECT_NE(partial.err.find("shard 1 of 3 is missing"), std::string::npos) << partial.err;
  write("junk.json", "{\"format\": 3");
  EXPECT_EQ(manobra("batch merge junk.json").exit, 2);
}

TEST_F(Command, ListShowsTheShardsJobs) {
  write("s.yaml", "cases:\n  - {mission: ok.mis, seeds: \"0..4\"}\n");
  const auto r = manobra("batch s.yaml --list",
                         "SLURM_ARRAY_TASK_ID=11 SLURM_ARRAY_TASK_MIN=10 "
                         "SLURM_ARRAY_TASK_COUNT=2");
  EXPECT_EQ(r.exit, 0) << r.err;
  EXPECT_EQ(r.out, "ok seed=1\nok seed=3\n");
}

TEST_F(Command, ShippedSpecPasses) {
  const auto r = manobra(std::string("batch ") + MANOBRA_SOURCE_DIR +
                         "/missions/batch/shipped.yaml --json r.json");
  EXPECT_EQ(r.exit, 0) << r.out << r.err;
  EXPECT_GE(json_file("r.json")["jobs"].size(), 40u);
}

}  // namespace
}  // namespace manobra::batch::test
