// The runner reads each child's trace and output as it judges them: block by block, in bounded
// memory, whatever their length. A stand-in child (a script given as the executable) writes
// the files, so that the sizes are the test's own.
#include "manobra/batch/runner.h"

#include <sys/stat.h>

#include "batch_test_util.h"
#include "manobra/batch/job.h"
#include "manobra/batch/spec.h"
#include "manobra/support/text.h"

namespace manobra::batch::test {
namespace {

class RunnerTest : public BatchTest {
 protected:
  /// A child that writes `trace_script`'s output as its trace (the argument after --trace).
  std::vector<JobResult> run_child(const std::string& trace_script) {
    write("m.mis", kOneSecond);
    const fs::path exe = write("child.sh",
                               "#!/bin/bash\n"
                               "while [ $# -gt 0 ]; do [ \"$1\" = --trace ] && "
                               "trace=$2; shift; done\n" +
                                   trace_script);
    ::chmod(exe.c_str(), 0755);
    const auto spec = parse_spec("cases:\n  - name: c\n    mission: m.mis\n", "s.yaml", dir_);
    EXPECT_TRUE(spec);
    if (!spec) return {};
    RunnerOptions o;
    o.executable = exe.string();
    o.out_dir = dir_ / "out";
    o.tail_lines = 2;
    return run_jobs(*spec, all_jobs(*spec), o);
  }
};

TEST_F(RunnerTest, ALineTooLongToReadIsAnErrorAndTheTailIsCut) {
  // 20 MiB on one line, then a mission_end: the line is refused, never read whole.
  const auto r = run_child(
      "{ printf '{\"t\":0,\"event\":\"mission_start\"}\\n'; head -c 20971520 /dev/zero | tr '\\0' "
      "x; printf '\\n{\"t\":1,\"event\":\"mission_end\",\"result\":\"completed\"}\\n'; } "
      ">\"$trace\"\nexit 0\n");
  ASSERT_EQ(r.size(), 1u);
  EXPECT_EQ(r[0].verdict, Verdict::Error);
  ASSERT_FALSE(r[0].failures.empty());
  EXPECT_NE(r[0].failures[0].find("trace line 2: longer than 16777216 bytes"), std::string::npos)
      << r[0].failures[0];
  ASSERT_EQ(r[0].trace_tail.size(), 2u);
  EXPECT_EQ(r[0].trace_tail[0], std::string(4096, 'x') + "… (20971520 bytes)");
  EXPECT_EQ(r[0].trace_tail[1], R"({"t":1,"event":"mission_end","result":"completed"})");
  // The identity is of every byte, read block by block.
  const std::string bytes = slurp(dir_ / "out" / r[0].trace_file);
  EXPECT_EQ(r[0].trace_bytes, bytes.size());
  EXPECT_EQ(r[0].trace_hash, support::hex64(support::fnv1a(bytes)));
}

TEST_F(RunnerTest, ALongTraceIsJudgedLineByLine) {
  // 200 000 events (about 10 MB): the verdict needs only the facts and the last lines.
  const auto r = run_child(
      "{ for i in $(seq 200000); do echo '{\"t\":0,\"event\":\"tick\",\"clearance\":2}'; done; "
      "printf '{\"t\":1,\"event\":\"mission_end\",\"result\":\"completed\"}'; } >\"$trace\"\n"
      "exit 0\n");
  ASSERT_EQ(r.size(), 1u);
  EXPECT_EQ(r[0].verdict, Verdict::Passed) << (r[0].failures.empty() ? "" : r[0].failures[0]);
  EXPECT_EQ(r[0].result, "completed");
  const std::string tick = R"({"t":0,"event":"tick","clearance":2})"
                           "\n";
  const std::string end = R"({"t":1,"event":"mission_end","result":"completed"})";
  EXPECT_EQ(r[0].trace_bytes, 200'000u * tick.size() + end.size());
  ASSERT_EQ(r[0].trace_tail.size(), 2u);  // the last line has no '\n'
  EXPECT_EQ(r[0].trace_tail[1], end);
}

TEST(ChildArguments, TimesAreGivenExactly) {
  Case c;
  c.mission = "/m.mis";
  c.time_limit = 1234567.25;  // six significant digits would make it 1.23457e+06
  c.step = 0.00125;
  const auto a = child_arguments(c, 7, "manobra", "t.jsonl", "t.log");
  const auto after = [&](const std::string& flag) {
    const auto it = std::find(a.begin(), a.end(), flag);
    return it == a.end() || it + 1 == a.end() ? std::string() : *(it + 1);
  };
  EXPECT_EQ(after("--until"), "1234567.25");
  EXPECT_EQ(after("--step"), "0.00125");
  EXPECT_EQ(after("--seed"), "7");
}

}  // namespace
}  // namespace manobra::batch::test
