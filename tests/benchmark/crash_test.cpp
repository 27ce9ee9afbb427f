// Crash isolation with real failures: planners from a test plugin segfault, throw, hang and
// exhaust memory inside their child; each run is recorded as OMPL records a crashed run and
// the benchmark goes on with the next.
#include <fmt/format.h>
#include <gmock/gmock.h>

#include "bench_test_util.h"
#include "slowdown.h"

namespace manobra::benchmark::test {
namespace {

using ::testing::HasSubstr;

class CrashTest : public BenchTest {};

const std::string& status_of(const Properties& run) {
  return run.at("status ENUM");
}

TEST_F(CrashTest, ASegfaultOrAnUncaughtExceptionIsOneCrashedRun) {
  const auto s = parse(small_spec("  - TroubleSegfault\n  - TroubleThrow\n  - RRTConnect\n",
                                  "plugins: [" TROUBLE_PLANNERS "]\n"));
  ASSERT_TRUE(s) << support::format_error(s.error().front());
  const auto r = run_bench(*s);
  ASSERT_TRUE(r) << support::format_error(r.error().front());
  EXPECT_EQ(r->runs, 6u);
  EXPECT_EQ(r->crashed, 4u);
  const auto& planners = r->experiments.at(0).planners;
  ASSERT_EQ(planners.size(), 3u);
  for (const auto& run : planners[0].runs) {
    EXPECT_EQ(status_of(run), "7");  // ompl::base::PlannerStatus::CRASH
    EXPECT_EQ(run.at("solved BOOLEAN"), "0");
    EXPECT_THAT(run.at("crash STRING"), HasSubstr("SIGSEGV"));
    EXPECT_EQ(run.at("map STRING"), "maze.bt");
  }
  for (const auto& run : planners[1].runs) {
    EXPECT_EQ(status_of(run), "7");
    EXPECT_THAT(run.at("crash STRING"), HasSubstr("TroubleThrow: a planner bug"));
  }
  for (const auto& run : planners[2].runs) EXPECT_EQ(run.at("solved BOOLEAN"), "1");
  // one valid log: the crashed runs are rows like any other
  const std::string log = ompl_log(r->experiments[0]);
  EXPECT_THAT(log, HasSubstr("\ngeometric_TroubleSegfault\n"));
  EXPECT_THAT(log, HasSubstr("\ncrash STRING\n"));
  EXPECT_THAT(log, HasSubstr("\n3 planners\n"));
}

/// The spec of one run of each planner under `time_limit` and 128 MiB.
std::string one_run(const std::string& planners, const std::string& time_limit) {
  std::string spec = small_spec(planners, "plugins: [" TROUBLE_PLANNERS "]\n");
  spec.replace(spec.find("runs: 2"), 7, "runs: 1");
  spec.replace(spec.find("time_limit: 2"), 13, "time_limit: " + time_limit);
  spec.replace(spec.find("memory_limit: 1024"), 18, "memory_limit: 128");
  return spec;
}

TEST_F(CrashTest, AHangIsKilledAtTheWallLimit) {
  const auto s = parse(one_run("  - TroubleHang\n  - RRTConnect\n", "0.4"));
  ASSERT_TRUE(s) << support::format_error(s.error().front());
  BenchOptions o;
  // The wall limit is 1.25 × 0.4 s plus the grace: 1 s, longer where the build runs slower, so
  // that the RRTConnect run beside the hang is never cut.
  o.grace = 0.5 * manobra::test::kSlowdown;
  const std::string limit = fmt::format("wall limit {:g} s exceeded", 0.4 * 1.25 + o.grace);
  std::vector<RunOutcome> outcomes;
  o.progress = [&](const RunEvent& e) { outcomes.push_back(e.outcome); };
  const auto r = run_bench(*s, o);
  ASSERT_TRUE(r) << support::format_error(r.error().front());
  EXPECT_EQ(outcomes, (std::vector<RunOutcome>{RunOutcome::WallLimit, RunOutcome::Completed}));
  const auto& planners = r->experiments.at(0).planners;
  EXPECT_THAT(planners[0].runs[0].at("crash STRING"), HasSubstr(limit));
  EXPECT_EQ(planners[0].runs[0].at("status ENUM"), "7");
  EXPECT_EQ(planners[1].runs[0].at("solved BOOLEAN"), "1");
}

TEST_F(CrashTest, RunningOutOfMemoryIsRecordedAsSuch) {
  const auto s = parse(one_run("  - TroubleHog\n  - RRTConnect\n", "2"));
  ASSERT_TRUE(s) << support::format_error(s.error().front());
  std::vector<RunOutcome> outcomes;
  BenchOptions o;
  o.progress = [&](const RunEvent& e) { outcomes.push_back(e.outcome); };
  const auto r = run_bench(*s, o);
  ASSERT_TRUE(r) << support::format_error(r.error().front());
  EXPECT_EQ(outcomes, (std::vector<RunOutcome>{RunOutcome::OutOfMemory, RunOutcome::Completed}));
  const auto& planners = r->experiments.at(0).planners;
  EXPECT_THAT(planners[0].runs[0].at("crash STRING"), HasSubstr("out of memory, limit 128 MiB"));
  EXPECT_EQ(planners[1].runs[0].at("solved BOOLEAN"), "1");
}

}  // namespace
}  // namespace manobra::benchmark::test
