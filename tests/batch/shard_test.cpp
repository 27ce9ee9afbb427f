// Shard selection from options and from each scheduler's environment.
#include "manobra/batch/shard.h"

#include <gtest/gtest.h>

#include <map>

namespace manobra::batch::test {
namespace {

EnvLookup env(std::map<std::string, std::string> vars) {
  return [vars](const std::string& k) -> std::optional<std::string> {
    const auto it = vars.find(k);
    return it == vars.end() ? std::nullopt : std::optional<std::string>(it->second);
  };
}

std::string describe(const tl::expected<Shard, std::string>& s) {
  if (!s) return "error: " + s.error();
  return std::to_string(s->index) + "/" + std::to_string(s->count) + " " + s->source;
}

TEST(Shard, NoneMeansEverything) {
  EXPECT_EQ(describe(resolve_shard({}, {}, env({}))), "0/1 none");
}

TEST(Shard, OptionsWin) {
  EXPECT_EQ(describe(resolve_shard(2, 3, env({{"SLURM_ARRAY_TASK_ID", "0"}}))), "2/3 options");
  EXPECT_EQ(describe(resolve_shard(3, 3, env({}))),
            "error: shard index 3 is not below the shard count 3 (from options)");
  EXPECT_EQ(describe(resolve_shard(1, {}, env({}))),
            "error: --shard-index and --shard-count go together");
}

TEST(Shard, SlurmArraysCountFromTheirMinimum) {
  EXPECT_EQ(describe(resolve_shard(
                {}, {}, env({{"SLURM_ARRAY_TASK_ID", "1"}, {"SLURM_ARRAY_TASK_COUNT", "4"}}))),
            "1/4 SLURM_ARRAY_TASK_ID");
  EXPECT_EQ(describe(resolve_shard({}, {},
                                   env({{"SLURM_ARRAY_TASK_ID", "12"},
                                        {"SLURM_ARRAY_TASK_MIN", "10"},
                                        {"SLURM_ARRAY_TASK_COUNT", "3"}}))),
            "2/3 SLURM_ARRAY_TASK_ID");
  EXPECT_EQ(describe(resolve_shard(
                {}, {}, env({{"SLURM_ARRAY_TASK_ID", "x"}, {"SLURM_ARRAY_TASK_COUNT", "3"}}))),
            "error: SLURM_ARRAY_TASK_ID=\"x\" is not a whole number");
  EXPECT_EQ(describe(resolve_shard({}, {}, env({{"SLURM_ARRAY_TASK_ID", "1"}}))),
            "error: SLURM_ARRAY_TASK_ID is set but SLURM_ARRAY_TASK_COUNT is not (nor "
            "--shard-count)");
  EXPECT_EQ(describe(resolve_shard({}, {},
                                   env({{"SLURM_ARRAY_TASK_ID", "1"},
                                        {"SLURM_ARRAY_TASK_MIN", "2"},
                                        {"SLURM_ARRAY_TASK_COUNT", "3"}}))),
            "error: SLURM_ARRAY_TASK_ID=1 is below SLURM_ARRAY_TASK_MIN=2");
}

TEST(Shard, KubernetesIndexedJobsTakeTheCountFromAnOptionOrVariable) {
  EXPECT_EQ(describe(resolve_shard({}, 5, env({{"JOB_COMPLETION_INDEX", "4"}}))),
            "4/5 JOB_COMPLETION_INDEX");
  EXPECT_EQ(describe(resolve_shard(
                {}, {}, env({{"JOB_COMPLETION_INDEX", "1"}, {"MANOBRA_SHARD_COUNT", "2"}}))),
            "1/2 JOB_COMPLETION_INDEX");
  EXPECT_EQ(describe(resolve_shard({}, {}, env({{"JOB_COMPLETION_INDEX", "1"}}))),
            "error: JOB_COMPLETION_INDEX is set but MANOBRA_SHARD_COUNT is not (nor "
            "--shard-count)");
}

TEST(Shard, GtestVariables) {
  EXPECT_EQ(describe(resolve_shard({}, {},
                                   env({{"GTEST_SHARD_INDEX", "0"}, {"GTEST_TOTAL_SHARDS", "0"}}))),
            "error: shard count 0 (from GTEST_SHARD_INDEX)");
  EXPECT_EQ(describe(resolve_shard({}, {},
                                   env({{"GTEST_SHARD_INDEX", "1"}, {"GTEST_TOTAL_SHARDS", "2"}}))),
            "1/2 GTEST_SHARD_INDEX");
}

TEST(Shard, RoundRobinCoversEveryJobOnce) {
  Spec spec;
  Case a, b;
  a.name = "a";
  a.seeds = {5, 1, 9};
  b.name = "b";
  b.seeds = {0, 1};
  spec.cases = {a, b};
  const auto jobs = all_jobs(spec);
  ASSERT_EQ(jobs.size(), 5u);
  EXPECT_EQ(jobs[2].case_name, "a");
  EXPECT_EQ(jobs[2].seed, 9u);
  EXPECT_EQ(jobs[3].case_index, 1u);
  std::vector<int> seen(jobs.size(), 0);
  for (std::size_t i = 0; i < 3; ++i)
    for (const auto& j : select_shard(jobs, {i, 3, "t"})) {
      EXPECT_EQ(j.index % 3, i);
      ++seen[j.index];
    }
  EXPECT_EQ(seen, std::vector<int>(5, 1));
}

}  // namespace
}  // namespace manobra::batch::test
