// What a bench leaves behind: the Planner Arena database (checked against what Debian's
// ompl_benchmark_statistics makes of the same OMPL log), the report, and the command itself.
#include <gmock/gmock.h>
#include <sys/stat.h>
#include <sys/wait.h>

#include <cstdio>

#include "bench_test_util.h"
#include "manobra/support/text.h"

namespace manobra::benchmark::test {
namespace {

using ::testing::HasSubstr;

constexpr const char* kStatistics = "/usr/bin/ompl_benchmark_statistics";

struct Output {
  int exit = -1;
  std::string out;
};

/// Runs a shell command; its stdout and stderr together.
Output shell(const std::string& command) {
  Output o;
  FILE* p = ::popen((command + " 2>&1").c_str(), "r");
  if (p == nullptr) return o;
  char buf[4096];
  while (const std::size_t n = std::fread(buf, 1, sizeof buf, p)) o.out.append(buf, n);
  const int status = ::pclose(p);
  o.exit = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return o;
}

class OutputTest : public BenchTest {
 protected:
  /// One bench over the maze with a crashing planner among the others (a crashed run must
  /// survive every output).
  BenchResults bench() {
    const auto s = parse(small_spec(
        "  - RRTConnect\n  - {planner: RRTstar, settings: {range: 2}}\n  - TroubleSegfault\n",
        "plugins: [" TROUBLE_PLANNERS "]\n"));
    EXPECT_TRUE(s);
    auto r = run_bench(*s);
    EXPECT_TRUE(r);
    return r ? *r : BenchResults{};
  }
};

/// OMPL's progress samples of RRTstar's runs (planner 1 of bench()), as they come when each run
/// is longer than the sampling period (0.05 s): their timing depends on the machine, so the
/// tests of the progress plot set them.
void set_progress(Experiment& e) {
  for (auto& p : e.planners) p.progress.assign(p.runs.size(), {});
  const char* times[] = {"0.05", "0.1", "0.15", "0.2"};
  const char* costs[][4] = {{"inf", "8", "7.5", "7"}, {"inf", "inf", "9", "6.5"}};
  for (std::size_t r = 0; r < e.planners[1].runs.size(); ++r)
    for (std::size_t k = 0; k < 4; ++k)
      e.planners[1].progress[r].push_back({{"time REAL", times[k]},
                                           {"best cost REAL", costs[r % 2][k]},
                                           {"iterations INTEGER", std::to_string(100 * (k + 1))}});
}

TEST_F(OutputTest, DatabaseHasTheSchemaOfOmplBenchmarkStatistics) {
  const auto r = bench();
  ASSERT_EQ(r.experiments.size(), 1u);
  const fs::path log = write("bench.log", ompl_log(r.experiments[0]));
  const fs::path ours = dir_ / "ours.db";
  ASSERT_TRUE(write_database(r.experiments, ours));
  const auto schema = schema_of(ours);
  EXPECT_THAT(schema.at("runs"),
              ::testing::IsSupersetOf({"experimentid", "plannerid", "time", "status", "solved",
                                       "validity_checks", "segment_checks", "min_clearance", "map",
                                       "action", "crash"}));
  EXPECT_EQ(query(ours, "SELECT version FROM experiments"), std::vector<std::string>{"OMPL 1.5.2"});
  EXPECT_EQ(query(ours, "SELECT count(*) FROM runs"), std::vector<std::string>{"6"});
  EXPECT_EQ(query(ours, "SELECT count(*) FROM runs WHERE status = 7"),
            std::vector<std::string>{"2"});
  EXPECT_EQ(query(ours, "SELECT description FROM enums WHERE name = 'status' AND value = 7"),
            std::vector<std::string>{"Crash"});

  if (!fs::exists(kStatistics))
    GTEST_SKIP() << kStatistics << " is not installed (Debian package ompl-demos): the database "
                 << "was checked on its own, not against the reference schema";
  const fs::path reference = dir_ / "reference.db";
  const auto o = shell(std::string(kStatistics) + " " + log.string() + " -d " + reference.string());
  ASSERT_EQ(o.exit, 0) << o.out;
  EXPECT_EQ(schema_of(ours), schema_of(reference));
  for (const char* sql :
       {"SELECT count(*) FROM runs", "SELECT group_concat(solved) FROM runs",
        "SELECT group_concat(status) FROM runs", "SELECT group_concat(crash) FROM runs",
        "SELECT group_concat(name) FROM plannerConfigs",
        "SELECT group_concat(settings, '|') FROM plannerConfigs",
        "SELECT group_concat(validity_checks) FROM runs", "SELECT count(*) FROM progress",
        "SELECT name || runcount || seed || hostname || date FROM experiments",
        "SELECT map || problem || action FROM experiments"})
    EXPECT_EQ(query(ours, sql), query(reference, sql)) << sql;
  // the reference keeps Debian's empty OMPL_VERSION only where the log does: ours is complete
  EXPECT_EQ(query(reference, "SELECT version FROM experiments"),
            std::vector<std::string>{"OMPL 1.5.2"});
}

TEST_F(OutputTest, BytesThatAreNotUtf8AreEscapedInTheLogAndTheDatabase) {
  // An experiment named from a Latin-1 file name: both outputs hold \xE9, both stay UTF-8.
  auto r = bench();
  ASSERT_EQ(r.experiments.size(), 1u);
  r.experiments[0].name = "maze caf\xe9";
  const std::string log = ompl_log(r.experiments[0]);
  EXPECT_TRUE(support::is_utf8(log));
  EXPECT_THAT(log, HasSubstr("maze caf\\xE9"));
  const fs::path db = dir_ / "latin.db";
  ASSERT_TRUE(write_database(r.experiments, db));
  EXPECT_EQ(query(db, "SELECT name FROM experiments"), std::vector<std::string>{"maze caf\\xE9"});
}

TEST_F(OutputTest, ReportHasEveryPlotAndThePage) {
  auto r = bench();
  ASSERT_EQ(r.experiments.size(), 1u);
  set_progress(r.experiments[0]);
  const auto files = write_report(r.experiments, dir_ / "report");
  ASSERT_TRUE(files) << files.error();
  EXPECT_EQ(files->size(), 11u);
  for (const char* metric : {"time", "length", "clearance", "success", "progress"}) {
    const std::string stem = (dir_ / "report" / "maze_hop.").string() + metric;
    EXPECT_EQ(slurp(stem + ".png").substr(0, 8), "\x89PNG\r\n\x1a\n") << metric;
    const std::string svg = slurp(stem + ".svg");
    EXPECT_THAT(svg, HasSubstr("<svg")) << metric;
  }
  const std::string html = slurp(dir_ / "report" / "index.html");
  EXPECT_THAT(html, HasSubstr("<img src=\"maze_hop.time.svg\""));
  EXPECT_THAT(html, HasSubstr("<a href=\"maze_hop.success.png\">"));
  EXPECT_THAT(html,
              HasSubstr("<td>TroubleSegfault</td><td>2</td><td>0</td><td>0 %</td><td>2</td>"));
  EXPECT_THAT(html, HasSubstr("<td>RRTConnect</td><td>2</td><td>2</td><td>100 %</td><td>0</td>"));
  const auto again = write_report(r.experiments, dir_ / "report2");
  ASSERT_TRUE(again);
  EXPECT_EQ(slurp(dir_ / "report" / "maze_hop.length.svg"),
            slurp(dir_ / "report2" / "maze_hop.length.svg"));
}

TEST_F(OutputTest, ReportPlotsTheBestCostOverTimeOnlyOfPlannersThatReportIt) {
  auto r = bench();
  ASSERT_EQ(r.experiments.size(), 1u);
  ASSERT_EQ(r.experiments[0].planners.size(), 3u);
  // RRTstar reports OMPL's progress properties; RRTConnect and the crashing planner do not.
  EXPECT_EQ(r.experiments[0].planners[0].progress,
            std::vector<std::vector<Properties>>(2, std::vector<Properties>{}));
  set_progress(r.experiments[0]);
  const auto files = write_report(r.experiments, dir_ / "with");
  ASSERT_TRUE(files) << files.error();
  EXPECT_THAT(slurp(dir_ / "with" / "index.html"),
              HasSubstr("<img src=\"maze_hop.progress.svg\" alt=\"maze_hop: best cost over time"));
  // Samples without a solution yet (best cost inf) are no line: no planner has one, no plot.
  for (auto& samples : r.experiments[0].planners[1].progress)
    for (auto& sample : samples) sample["best cost REAL"] = "inf";
  const auto without = write_report(r.experiments, dir_ / "without");
  ASSERT_TRUE(without) << without.error();
  EXPECT_EQ(without->size(), 9u);
  EXPECT_FALSE(fs::exists(dir_ / "without" / "maze_hop.progress.svg"));
  EXPECT_THAT(slurp(dir_ / "without" / "index.html"), ::testing::Not(HasSubstr("progress")));
}

TEST_F(OutputTest, UnwritableOutputsAreErrors) {
  const auto r = bench();
  write("file", "x");
  const auto db = write_database(r.experiments, dir_ / "file" / "x.db");
  ASSERT_FALSE(db);
  EXPECT_THAT(db.error(), HasSubstr((dir_ / "file" / "x.db").string()));
  const auto rep = write_report(r.experiments, dir_ / "file" / "report");
  ASSERT_FALSE(rep);
  EXPECT_THAT(rep.error(), HasSubstr("cannot create " + (dir_ / "file" / "report").string()));
}

TEST_F(OutputTest, TheDatabaseNeverReplacesWhatIsNotAFileNorLosesTheOldOne) {
  const auto r = bench();
  // A FIFO, a symbolic link or a directory at the path: refused, left as it was.
  ASSERT_EQ(::mkfifo((dir_ / "fifo").c_str(), 0600), 0);
  const auto fifo = write_database(r.experiments, dir_ / "fifo");
  ASSERT_FALSE(fifo);
  EXPECT_THAT(fifo.error(), HasSubstr("exists and is not a regular file"));
  EXPECT_TRUE(fs::is_fifo(dir_ / "fifo"));
  const fs::path old_db = dir_ / "old.db";
  ASSERT_TRUE(write_database(r.experiments, old_db));
  fs::create_symlink(old_db, dir_ / "link.db");
  EXPECT_FALSE(write_database(r.experiments, dir_ / "link.db"));
  EXPECT_TRUE(fs::is_symlink(dir_ / "link.db"));
  // A database written again replaces the old one whole, and leaves no temporary behind.
  const auto before = query(old_db, "SELECT COUNT(*) FROM runs");
  ASSERT_TRUE(write_database(r.experiments, old_db));
  EXPECT_EQ(query(old_db, "SELECT COUNT(*) FROM runs"), before);
  for (const auto& e : fs::directory_iterator(dir_))
    EXPECT_EQ(e.path().filename().string().find(".tmp-"), std::string::npos) << e.path();
}

TEST_F(OutputTest, CommandRunsTheShippedSmallSpec) {
  const std::string spec = std::string(MANOBRA_SOURCE_DIR) + "/missions/bench/small.yaml";
  const auto o = shell(std::string(MANOBRA_EXE) + " bench " + spec + " --log " +
                       (dir_ / "out" / "small.log").string() + " --db " +
                       (dir_ / "out" / "small.db").string() + " --report " +
                       (dir_ / "out" / "report").string());
  ASSERT_EQ(o.exit, 0) << o.out;
  EXPECT_THAT(o.out, HasSubstr("[1/6] maze_hop RRTConnect run 0: solved"));  // not a terminal
  EXPECT_THAT(o.out, HasSubstr("6 run(s), 0 crashed"));
  EXPECT_THAT(o.out, HasSubstr("bench overhead per run outside the planner"));
  EXPECT_THAT(slurp(dir_ / "out" / "small.log"), ::testing::StartsWith("OMPL version 1.5.2\n"));
  EXPECT_EQ(query(dir_ / "out" / "small.db", "SELECT count(*) FROM runs WHERE solved = 1"),
            std::vector<std::string>{"6"});
  EXPECT_TRUE(fs::exists(dir_ / "out" / "report" / "index.html"));

  const fs::path bad = write("bad.yaml", "runs: 0\n");
  const auto e = shell(std::string(MANOBRA_EXE) + " bench " + bad.string());
  EXPECT_EQ(e.exit, 2);
  EXPECT_THAT(e.out, HasSubstr(bad.string() + ":1:7: runs must be between 1 and 100000"));
}

TEST_F(OutputTest, OutputsOverTheSpecOrOneAnotherAreRefused) {
  const fs::path spec = write("s.yaml", "runs: 1\n");
  auto o = shell(std::string(MANOBRA_EXE) + " bench " + spec.string() + " --db " + spec.string());
  EXPECT_EQ(o.exit, 2);
  EXPECT_THAT(o.out, HasSubstr("manobra bench: --db (" + spec.string() +
                               ") would overwrite the spec (" + spec.string() + "); refusing"));
  const std::string same = (dir_ / "x").string();
  o = shell(std::string(MANOBRA_EXE) + " bench " + spec.string() + " --log " + same + " --db " +
            same);
  EXPECT_EQ(o.exit, 2);
  EXPECT_THAT(o.out, HasSubstr("manobra bench: --log and --db would both be written to " + same));
  EXPECT_EQ(slurp(spec), "runs: 1\n");
}

TEST_F(OutputTest, EveryShippedSpecParses) {
  for (const char* name : {"small", "shipped", "shared"}) {
    const auto r =
        load_bench_spec(std::string(MANOBRA_SOURCE_DIR) + "/missions/bench/" + name + ".yaml");
    EXPECT_TRUE(r) << name << ": " << (r ? "" : support::format_error(r.error().front()));
  }
}

}  // namespace
}  // namespace manobra::benchmark::test
