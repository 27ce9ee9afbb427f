// A bench in shards: each shard runs its round-robin slice of the runs, OMPL's logs of the shards
// read back and merged give the single run, run for run; a missing or repeated shard is an error.
#include <gmock/gmock.h>

#include "bench_test_util.h"
#include "command.h"
#include "manobra/benchmark/merge.h"

namespace manobra::benchmark::test {
namespace {

using ::testing::HasSubstr;

class ShardTest : public BenchTest {
 protected:
  BenchResults run(const std::string& text, support::Shard shard = {}) {
    const auto s = parse(text);
    EXPECT_TRUE(s) << (s ? "" : support::format_error(s.error().front()));
    if (!s) return {};
    BenchOptions o;
    o.shard = shard;
    auto r = run_bench(*s, o);
    EXPECT_TRUE(r) << (r ? "" : support::format_error(r.error().front()));
    return r ? *r : BenchResults{};
  }
  /// Every shard's experiments, each through OMPL's log and back.
  std::vector<Experiment> shards(const std::string& text, std::size_t count) {
    std::vector<Experiment> parts;
    for (std::size_t i = 0; i < count; ++i)
      for (const auto& e : run(text, {i, count, "test"}).experiments) {
        auto back = parse_ompl_log(ompl_log(e), "shard.log");
        EXPECT_TRUE(back) << back.error();
        if (back) parts.push_back(std::move(*back));
      }
    return parts;
  }
};

// Two problems (the second with RRTstar's progress), two planners, three runs: 12 runs.
std::string two_problems() {
  std::string spec = small_spec(
      "  - RRTConnect\n  - {planner: RRTstar, name: RRTstar_r2, settings: {range: 2}}\n");
  spec.replace(spec.find("runs: 2"), 7, "runs: 3");
  spec.replace(spec.find("planners:"), 0,
               "  - {name: maze_far, map: " + maps_dir() +
                   "/maze.bt, start: home, params: {X: 7, Y: 1.4, Z: 1.5}}\n");
  return spec;
}

/// The properties of a run that do not depend on the machine's speed or load.
const std::vector<std::string> kStable{"solved BOOLEAN",          "status ENUM",
                                       "solution length REAL",    "graph states INTEGER",
                                       "validity checks INTEGER", "min clearance REAL",
                                       "fcl verified BOOLEAN",    "seed INTEGER",
                                       "run index INTEGER",       "planner iterations INTEGER"};

TEST_F(ShardTest, AShardRunsItsRoundRobinSliceAndListsEveryPlanner) {
  const std::string spec = two_problems();
  std::size_t total = 0;
  for (std::size_t i = 0; i < 5; ++i) {
    const auto r = run(spec, {i, 5, "test"});
    ASSERT_EQ(r.experiments.size(), 2u);
    // 12 runs over 5 shards: 3, 3, 2, 2, 2.
    EXPECT_EQ(r.runs, i < 2 ? 3u : 2u) << "shard " << i;
    total += r.runs;
    for (std::size_t k = 0; k < 2; ++k) {
      ASSERT_EQ(r.experiments[k].planners.size(), 2u);
      for (std::size_t p = 0; p < 2; ++p)
        for (const auto& one : r.experiments[k].planners[p].runs) {
          const std::size_t index = std::stoul(one.at("run index INTEGER"));
          EXPECT_EQ(((k * 2 + p) * 3 + index) % 5, i);
        }
    }
  }
  EXPECT_EQ(total, 12u);
}

TEST_F(ShardTest, TheMergedShardsAreTheSingleRunRunForRun) {
  const std::string spec = two_problems();
  const auto single = run(spec);
  const auto merged = merge_shards(shards(spec, 5));
  ASSERT_TRUE(merged) << merged.error();
  ASSERT_EQ(merged->size(), single.experiments.size());
  for (std::size_t k = 0; k < merged->size(); ++k) {
    const Experiment& m = (*merged)[k];
    const Experiment& s = single.experiments[k];
    EXPECT_EQ(m.name, s.name);
    EXPECT_EQ(m.problem, s.problem);
    EXPECT_EQ(m.parameters, s.parameters);
    EXPECT_EQ(m.run_count, s.run_count);
    ASSERT_EQ(m.planners.size(), s.planners.size());
    for (std::size_t p = 0; p < m.planners.size(); ++p) {
      EXPECT_EQ(m.planners[p].name, s.planners[p].name);
      EXPECT_EQ(m.planners[p].common, s.planners[p].common);
      ASSERT_EQ(m.planners[p].runs.size(), 3u);
      ASSERT_EQ(m.planners[p].progress.size(), 3u);
      for (std::size_t r = 0; r < 3; ++r) {
        EXPECT_EQ(m.planners[p].runs[r].at("run index INTEGER"), std::to_string(r));
        for (const auto& key : kStable)
          EXPECT_EQ(m.planners[p].runs[r].count(key) ? m.planners[p].runs[r].at(key) : "-",
                    s.planners[p].runs[r].count(key) ? s.planners[p].runs[r].at(key) : "-")
              << key << " of " << m.name << " " << m.planners[p].name << " run " << r;
      }
    }
  }
  // Written out, the merge is one bench: one experiment per problem, every run once.
  const fs::path db = dir_ / "merged.db";
  ASSERT_TRUE(write_database(*merged, db));
  EXPECT_EQ(query(db, "SELECT count(*) FROM experiments"), std::vector<std::string>{"2"});
  EXPECT_EQ(query(db, "SELECT count(*) FROM plannerConfigs"), std::vector<std::string>{"2"});
  EXPECT_EQ(query(db, "SELECT count(*) FROM runs"), std::vector<std::string>{"12"});
  EXPECT_EQ(query(db, "SELECT group_concat(run_index) FROM runs"),
            std::vector<std::string>{"0,1,2,0,1,2,0,1,2,0,1,2"});
}

TEST_F(ShardTest, OmplsLogReadsBackAsItWasWritten) {
  const auto r = run(two_problems());
  ASSERT_EQ(r.experiments.size(), 2u);
  for (const auto& e : r.experiments) {
    const std::string log = ompl_log(e);
    const auto back = parse_ompl_log(log, "x.log");
    ASSERT_TRUE(back) << back.error();
    EXPECT_EQ(ompl_log(*back), log);
  }
  // A run without progress samples (shorter than OMPL's sampling period, or crashed) is written
  // with OMPL's filler sample and read back without samples, as it was recorded.
  Experiment e = r.experiments[0];
  ASSERT_EQ(e.planners[1].name, "geometric_RRTstar_r2");
  ASSERT_EQ(e.planners[1].progress.size(), 3u);
  e.planners[1].progress[0] = {
      {{"time REAL", "0"}, {"best cost REAL", "inf"}, {"iterations INTEGER", "0"}},
      {{"time REAL", "0.05"}, {"best cost REAL", "7.25"}, {"iterations INTEGER", "312"}}};
  e.planners[1].progress[1].clear();
  e.planners[1].progress[2] = {
      {{"time REAL", "0"}, {"best cost REAL", "nan"}, {"iterations INTEGER", "nan"}}};
  const auto back = parse_ompl_log(ompl_log(e), "x.log");
  ASSERT_TRUE(back) << back.error();
  EXPECT_EQ(back->planners[1].progress[0], e.planners[1].progress[0]);
  EXPECT_TRUE(back->planners[1].progress[1].empty());
  EXPECT_EQ(back->planners[1].progress[2].size(), 0u);  // the filler itself: nothing known
  EXPECT_EQ(ompl_log(*back), ompl_log(e));
  EXPECT_TRUE(back->planners[0].progress[0].empty());  // RRTConnect reports none
  EXPECT_THAT(
      parse_ompl_log("OMPL version 1.5.2\nExperiment a\n2 experiment properties\nx = 1\n", "x.log")
          .error(),
      HasSubstr("x.log:5: expected \"name = value\", found the end"));
  EXPECT_THAT(parse_ompl_log("not a log\n", "y.log").error(),
              HasSubstr("y.log:1: expected \"OMPL version…\""));
}

TEST_F(ShardTest, AMissingOrRepeatedShardIsAnError) {
  std::string spec = small_spec("  - RRTConnect\n");
  const auto parts = shards(spec, 2);
  ASSERT_EQ(parts.size(), 2u);
  const auto missing = merge_shards({parts[0]});
  ASSERT_FALSE(missing);
  EXPECT_THAT(missing.error(),
              HasSubstr("small.maze_hop geometric_RRTConnect: run 1 of 2 is in no shard"));
  const auto twice = merge_shards({parts[0], parts[1], parts[1]});
  ASSERT_FALSE(twice);
  EXPECT_THAT(twice.error(), HasSubstr("run 1 is given twice"));
  Experiment other = parts[1];
  other.seed += 1;
  const auto differ = merge_shards({parts[0], other});
  ASSERT_FALSE(differ);
  EXPECT_THAT(differ.error(), HasSubstr("the shards of small.maze_hop differ in their seed"));
  EXPECT_TRUE(merge_shards({parts[1], parts[0]}));
}

TEST_F(ShardTest, TheCommandTakesItsShardFromSlurmAndMergesTheLogs) {
  const fs::path spec = write("s.yaml", two_problems());
  const std::string exe = MANOBRA_EXE;
  // Shard 1 of 2 from a Slurm array task's variables (indices 3..4), shard 0 from the options.
  auto o = manobra::test::run_command(
      "SLURM_ARRAY_TASK_ID=4 SLURM_ARRAY_TASK_MIN=3 SLURM_ARRAY_TASK_COUNT=2 " + exe + " bench " +
          spec.string() + " --log " + (dir_ / "s1" / "b.log").string(),
      dir_);
  ASSERT_EQ(o.exit, 0) << o.err;
  EXPECT_THAT(o.err, HasSubstr(", shard 1 of 2 (SLURM_ARRAY_TASK_ID)"));
  EXPECT_THAT(o.out, HasSubstr("6 run(s), 0 crashed"));
  o = manobra::test::run_command(exe + " bench " + spec.string() +
                                     " --shard-index 0 --shard-count 2 --log " +
                                     (dir_ / "s0" / "b.log").string(),
                                 dir_);
  ASSERT_EQ(o.exit, 0) << o.err;
  const std::string logs = (dir_ / "s0" / "b.maze_hop.log").string() + " " +
                           (dir_ / "s0" / "b.maze_far.log").string() + " " +
                           (dir_ / "s1" / "b.maze_hop.log").string() + " " +
                           (dir_ / "s1" / "b.maze_far.log").string();
  o = manobra::test::run_command(exe + " bench merge " + logs + " --db " +
                                     (dir_ / "m.db").string() + " --log " +
                                     (dir_ / "m.log").string(),
                                 dir_);
  ASSERT_EQ(o.exit, 0) << o.err;
  EXPECT_THAT(o.out, HasSubstr("4 shard log(s), 2 experiment(s), 12 run(s), 0 crashed"));
  EXPECT_EQ(query(dir_ / "m.db", "SELECT count(*) FROM runs"), std::vector<std::string>{"12"});
  EXPECT_THAT(slurp(dir_ / "m.maze_hop.log"), HasSubstr("\n3 runs per planner\n"));
  // Half the shards: which run is missing is named, nothing is written.
  o = manobra::test::run_command(exe + " bench merge " + (dir_ / "s0" / "b.maze_hop.log").string() +
                                     " --db " + (dir_ / "half.db").string(),
                                 dir_);
  EXPECT_EQ(o.exit, 2);
  EXPECT_THAT(o.err, HasSubstr("manobra bench merge: small.maze_hop geometric_RRTConnect: run 1 "
                               "of 3 is in no shard"));
  EXPECT_FALSE(fs::exists(dir_ / "half.db"));
  o = manobra::test::run_command(
      exe + " bench " + spec.string() + " --shard-index 2 --shard-count 2", dir_);
  EXPECT_EQ(o.exit, 2);
  EXPECT_THAT(o.err, HasSubstr("shard index 2 is not below the shard count 2"));
}

}  // namespace
}  // namespace manobra::benchmark::test
