// `manobra run`: the real executable on mission files in a temporary directory.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "temp_dir.h"

namespace {

namespace fs = std::filesystem;

struct Output {
  int code = -1;
  std::string text;  // stdout and stderr
};

Output manobra(const std::string& args) {
  Output out;
  // Appended piece by piece: GCC 12's -Warray-bounds misfires on a chain of + here.
  std::string cmd = MANOBRA_EXE;
  cmd.append(" ").append(args).append(" 2>&1");
  FILE* p = popen(cmd.c_str(), "r");
  if (!p) return out;
  char buf[4096];
  std::size_t n = 0;
  while ((n = fread(buf, 1, sizeof buf, p)) > 0) out.text.append(buf, n);
  const int status = pclose(p);
  out.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return out;
}

using manobra::test::slurp;

class RunCommand : public ::testing::Test {
 protected:
  std::string write(const std::string& name, const std::string& text) {
    return dir_.write(name, text).string();
  }
  std::string path(const std::string& name) const { return (dir_ / name).string(); }
  manobra::test::TempDir dir_{"run"};
};

TEST_F(RunCommand, RunsPrintsTimelineAndSummaryAndWritesTheTrace) {
  const auto m = write(
      "ok.mis", R"(<MMAN="a"> <MAC="wait" DURATION="0.5"></MAC> <TTRANS="done" JPM="b"> </MMAN>
<MMAN="b"> <TTRANS="elapsed" SECONDS="0.25" JPM="END"> </MMAN>
)");
  const auto r = manobra("run " + m + " --step 0.05 --trace " + path("t.jsonl"));
  EXPECT_EQ(r.code, 0) << r.text;
  EXPECT_NE(r.text.find("0.5  [main] a --done--> b"), std::string::npos) << r.text;
  EXPECT_NE(r.text.find("result: completed"), std::string::npos) << r.text;
  EXPECT_NE(r.text.find("mission time: 0.75 s"), std::string::npos) << r.text;
  // Where the process's time went: loading (mission, world) apart from the mission's run.
  EXPECT_NE(r.text.find("load time: "), std::string::npos) << r.text;
  EXPECT_NE(r.text.find(" s (mission "), std::string::npos) << r.text;
  EXPECT_NE(r.text.find(" s, world 0.000 s)\n"), std::string::npos) << r.text;
  EXPECT_NE(r.text.find(" s of mission run, "), std::string::npos) << r.text;
  EXPECT_NE(r.text.find(" s since start\n"), std::string::npos) << r.text;
  EXPECT_NE(r.text.find("maneuvers visited (2): a b"), std::string::npos) << r.text;
  const auto trace = slurp(path("t.jsonl"));
  EXPECT_EQ(trace.rfind("{\"t\":0,\"event\":\"mission_start\"", 0), 0u) << trace;
  EXPECT_NE(trace.find("{\"t\":0.75,\"event\":\"mission_end\",\"result\":\"completed\""),
            std::string::npos)
      << trace;
  EXPECT_EQ(slurp(path("ok.log")), "");  // the .log exists and is empty: no load error
}

TEST_F(RunCommand, SameInputsGiveTheSameTraceBytes) {
  const auto m = write(
      "d.mis",
      R"(<MSEQ="x"> <MMAN="a"> <TTRANS="elapsed" SECONDS="0.3" JPM="END" TIME="0.07"> </MMAN> </MSEQ>
<MSEQ="y"> <MMAN="b"> <MAC="wait" DURATION="0.2"></MAC> <TTRANS="done" JPM="END"> </MMAN> </MSEQ>)");
  ASSERT_EQ(manobra("run " + m + " -q --seed 3 --trace " + path("1.jsonl")).code, 0);
  ASSERT_EQ(manobra("run " + m + " -q --seed 3 --trace " + path("2.jsonl")).code, 0);
  EXPECT_FALSE(slurp(path("1.jsonl")).empty());
  EXPECT_EQ(slurp(path("1.jsonl")), slurp(path("2.jsonl")));
}

TEST_F(RunCommand, RefusesAMissionWithLoadErrorsAfterWritingItsLog) {
  const auto m = write("bad.mis", "<MMAN=\"a\"> <MAC=\"fly_to_the_moon\"></MAC> </MMAN>\n");
  const auto r = manobra("run " + m + " --trace " + path("t.jsonl"));
  EXPECT_EQ(r.code, 1) << r.text;
  const auto log = slurp(path("bad.log"));
  EXPECT_EQ(log.rfind("<R> ", 0), 0u) << log;
  EXPECT_NE(log.find("bad.mis:1:"), std::string::npos) << log;
  EXPECT_NE(r.text.find("not running"), std::string::npos) << r.text;
  EXPECT_FALSE(fs::exists(path("t.jsonl")));
}

TEST_F(RunCommand, ExitCodeReflectsTheResult) {
  const auto aborted = write("ab.mis", R"(<MMAN="a"> <TTRANS="always" JPM="ABORT"> </MMAN>)");
  EXPECT_EQ(manobra("run " + aborted + " -q").code, 3);
  const auto forever = write("fo.mis", R"(<MMAN="a"> <MAC="wait" DURATION="100"></MAC> </MMAN>)");
  const auto t = manobra("run " + forever + " --until 1.5");
  EXPECT_EQ(t.code, 4) << t.text;
  EXPECT_NE(t.text.find("result: timeout"), std::string::npos);
  EXPECT_NE(t.text.find("mission time: 1.5 s"), std::string::npos);
  const auto stuck = write("st.mis", R"(<MMAN="a"> <MAC="wait" DURATION="0.1"></MAC> </MMAN>)");
  EXPECT_EQ(manobra("run " + stuck + " -q").code, 1);
}

TEST_F(RunCommand, EndReachedAfterAFailedActionIsNotSuccess) {
  // The set is refused (300 does not fit an unsigned char); failed leads to END all the same.
  const auto m = write("f.mis", R"(<VAR> {N="x" TYPE="unsigned char" VAL="0"}
{N="big" TYPE="int" VAL="300"} </VAR>
<MMAN="a"> <MAC="set" VAR="x" VAL="$big"></MAC> <TTRANS="done" JPM="END">
  <TTRANS="failed" JPM="b"> </MMAN>
<MMAN="b"> <TTRANS="always" JPM="END"> </MMAN>
)");
  const auto r = manobra("run " + m + " --step 0.1 --trace " + path("t.jsonl"));
  EXPECT_EQ(r.code, 5) << r.text;
  EXPECT_NE(r.text.find("result: completed with failures\n"), std::string::npos) << r.text;
  EXPECT_NE(r.text.find("maneuvers visited (2): a b\nfailed actions (1): set in a at 0.1 s\n"),
            std::string::npos)
      << r.text;
  EXPECT_NE(slurp(path("t.jsonl"))
                .find("{\"t\":0.2,\"event\":\"mission_end\",\"result\":\"completed with "
                      "failures\",\"message\":\"every sequence reached END; 1 action failed: set "
                      "in a at 0.1 s\",\"failed_actions\":1}"),
            std::string::npos);
}

TEST_F(RunCommand, UsageErrors) {
  const auto m = write("u.mis", R"(<MMAN="a"> <TTRANS="always" JPM="END"> </MMAN>)");
  EXPECT_EQ(manobra("run " + m + " --step 0").code, 2);
  EXPECT_EQ(manobra("run " + m + " --until -1").code, 2);
  // Times whose microseconds would overflow are refused, not wrapped.
  EXPECT_EQ(manobra("run " + m + " --until 1e300").code, 2);
  EXPECT_EQ(manobra("run " + m + " --until inf").code, 2);
  EXPECT_EQ(manobra("run " + m + " --call-limit 1e300").code, 2);
  EXPECT_EQ(manobra("run " + path("missing.mis")).code, 2);
  EXPECT_EQ(manobra("run " + m + " --plugin " + path("missing.so")).code, 2);
}

TEST_F(RunCommand, UnwritableOutputsAreErrorsButAnEmptyLogOnlyAWarning) {
  const auto m = write("w.mis", R"(<MMAN="a"> <TTRANS="always" JPM="END"> </MMAN>)");
  const auto t = manobra("run " + m + " --trace " + path("no/such/dir/t.jsonl"));
  EXPECT_EQ(t.code, 1);
  EXPECT_NE(t.text.find("cannot write"), std::string::npos) << t.text;
  // A clean mission has nothing to record in its .log: the run goes on.
  const auto l = manobra("run " + m + " --log " + path("no/such/dir/w.log"));
  EXPECT_EQ(l.code, 0) << l.text;
  EXPECT_NE(l.text.find("manobra: warning: " + path("no/such/dir/w.log") + ": cannot write"),
            std::string::npos)
      << l.text;
  EXPECT_NE(l.text.find("result: completed"), std::string::npos) << l.text;
  const auto bad = write("b.mis", R"(<MMAN="a"> <MAC="wiat"></MAC> </MMAN>)");
  const auto e = manobra("run " + bad + " --log " + path("no/such/dir/b.log"));
  EXPECT_EQ(e.code, 1) << e.text;
  EXPECT_EQ(e.text.find("warning"), std::string::npos) << e.text;
}

TEST_F(RunCommand, AnOutputThatIsAnInputOrAnotherOutputIsRefused) {
  const std::string text = R"(<MMAN="a"> <TTRANS="always" JPM="END"> </MMAN>)";
  const auto m = write("m.mis", text);
  auto r = manobra("run " + m + " --log " + m);
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.text.find("manobra: the .log (" + m + ") would overwrite the mission (" + m +
                        "); refusing"),
            std::string::npos)
      << r.text;
  r = manobra("run " + m + " --trace " + m);
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.text.find("the trace (" + m + ") would overwrite the mission"), std::string::npos)
      << r.text;
  r = manobra("run " + m + " --trace " + path("m.log"));  // the .log's own place
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.text.find("manobra: the .log and the trace would both be written to " +
                        path("m.log") + "; give them different paths"),
            std::string::npos)
      << r.text;
  EXPECT_EQ(slurp(m), text);
}

TEST_F(RunCommand, PluginsAddActions) {
  const auto m = write(
      "p.mis", R"(<MMAN="a"> <MAC="countdown" FROM="1"></MAC> <TTRANS="done" JPM="END"> </MMAN>)");
  EXPECT_EQ(manobra("run " + m + " -q").code, 1);  // unknown without the plugin
  const auto r = manobra("run " + m + " --plugin " + EXAMPLE_PLUGIN + " --step 0.1");
  EXPECT_EQ(r.code, 0) << r.text;
  EXPECT_NE(r.text.find("mission time: 0.2 s"), std::string::npos) << r.text;
  const auto bad = manobra("run " + m + " --plugin " + BAD_PLUGIN_1);
  EXPECT_EQ(bad.code, 1);
  EXPECT_NE(bad.text.find("no MANOBRA_PLUGIN entry point"), std::string::npos) << bad.text;
}

}  // namespace
