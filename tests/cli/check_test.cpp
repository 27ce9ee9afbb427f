// `manobra check`: the .log beside the mission, the same lines on stderr, exit codes, --json.
#include <nlohmann/json.hpp>

#include "cli_test_util.h"

namespace manobra::cli::test {
namespace {

using CheckCli = CliTest;

TEST_F(CheckCli, CleanMissionExitsZeroWithAnEmptyLog) {
  write("ok.mis", kClean);
  const auto r = run("check ok.mis");
  EXPECT_EQ(r.exit, 0) << r.err;
  EXPECT_EQ(r.err, "");
  EXPECT_EQ(r.out, "ok.mis: ok (2 maneuvers, 1 sequence)\n");
  ASSERT_TRUE(fs::exists(dir_ / "ok.log"));
  EXPECT_EQ(slurp(dir_ / "ok.log"), "");
}

TEST_F(CheckCli, ErrorsGoToTheLogAndStderr) {
  write("m/bad.mis", kBroken);
  const auto r = run("check bad.mis", dir_ / "m");
  EXPECT_EQ(r.exit, 1);
  EXPECT_EQ(r.err, kBrokenLog);
  EXPECT_EQ(slurp(dir_ / "m" / "bad.log"), kBrokenLog);
}

TEST_F(CheckCli, LogOptionAndSeveralFiles) {
  write("bad.mis", kBroken);
  write("ok.mis", kClean);
  const auto r = run("check ok.mis bad.mis --log all.log");
  EXPECT_EQ(r.exit, 1);
  EXPECT_EQ(slurp(dir_ / "all.log"), kBrokenLog);
  EXPECT_FALSE(fs::exists(dir_ / "bad.log"));
  // One line per clean file on stdout; none for the broken one.
  EXPECT_EQ(r.out, "ok.mis: ok (2 maneuvers, 1 sequence)\n");
  const auto two = run("check ok.mis ok.mis");
  EXPECT_EQ(two.exit, 0);
  EXPECT_EQ(two.out,
            "ok.mis: ok (2 maneuvers, 1 sequence)\nok.mis: ok (2 maneuvers, 1 sequence)\n");
}

TEST_F(CheckCli, OkLineCountsSubManeuversAndSequences) {
  write("two.mis",
        "<MSEQ=\"s\"><MMAN=\"a\"><MAC=\"sub\"><MMAN=\"x\"><TTRANS=\"always\" JPM=\"END\">"
        "</MMAN></MAC><TTRANS=\"done\" JPM=\"END\"></MMAN></MSEQ>"
        "<MSEQ=\"t\"><MMAN=\"b\"><TTRANS=\"always\" JPM=\"END\"></MMAN></MSEQ>");
  const auto r = run("check two.mis");
  EXPECT_EQ(r.exit, 0) << r.err;
  EXPECT_EQ(r.out, "two.mis: ok (3 maneuvers, 2 sequences)\n");
}

TEST_F(CheckCli, RootOptionConfinesLfile) {
  write("r/sub/top.mis", "<MMAN=\"a\"><LFILE=\"../t.mis\"></MMAN>");
  write("r/t.mis", "<TTRANS=\"always\" JPM=\"END\">");
  const auto narrow = run("check r/sub/top.mis");
  EXPECT_EQ(narrow.exit, 1);
  EXPECT_EQ(narrow.err, "<LF> r/sub/top.mis:1:11: LFILE \"../t.mis\" leaves the mission root\n");
  const auto wide = run("check r/sub/top.mis --root r");
  EXPECT_EQ(wide.exit, 0) << wide.err;
}

TEST_F(CheckCli, JsonReport) {
  write("bad.mis", kBroken);
  const auto r = run("check bad.mis --json");
  EXPECT_EQ(r.exit, 1);
  EXPECT_EQ(r.err, "");
  const auto j = nlohmann::json::parse(r.out);
  ASSERT_EQ(j.size(), 1u);
  EXPECT_EQ(j[0]["file"], "bad.mis");
  EXPECT_EQ(j[0]["status"], "errors");
  EXPECT_EQ(j[0]["log"], "bad.log");
  ASSERT_EQ(j[0]["diagnostics"].size(), 2u);
  const auto& d = j[0]["diagnostics"][1];
  EXPECT_EQ(d["code"], "TJPM");
  EXPECT_EQ(d["file"], "bad.mis");
  EXPECT_EQ(d["line"], 3);
  EXPECT_EQ(d["column"], 23);
  EXPECT_EQ(d["message"], "JPM \"zz\": no such maneuver (nor END or ABORT)");
  EXPECT_TRUE(d["included_from"].empty());
  EXPECT_EQ(slurp(dir_ / "bad.log"), kBrokenLog);  // the .log is written with --json too
}

TEST_F(CheckCli, ANameThatIsNotUtf8IsEscapedInEveryOutput) {
  // A Latin-1 file name: the .log, stderr and --json show the byte as \xE9; the JSON parses.
  write("caf\xe9.mis", kBroken);
  const auto r = run("check 'caf\xe9.mis' --json");
  EXPECT_EQ(r.exit, 1);
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j[0]["file"], "caf\\xE9.mis");
  EXPECT_EQ(j[0]["diagnostics"][1]["file"], "caf\\xE9.mis");
  const std::string log = slurp(dir_ / "caf\xe9.log");
  EXPECT_EQ(log.substr(0, log.find('\n')),
            "<R> caf\\xE9.mis:2:7: unknown action \"wiat\" (did you mean \"wait\"?)");
  const auto plain = run("check 'caf\xe9.mis'");
  EXPECT_EQ(plain.err, log);

  // The run's trace stays JSON Lines.
  write("caf\xe9ok.mis", kClean);
  const auto ran = run("run 'caf\xe9ok.mis' -q --trace t.jsonl");
  EXPECT_EQ(ran.exit, 0) << ran.err;
  std::istringstream lines(slurp(dir_ / "t.jsonl"));
  std::string line;
  int n = 0;
  while (std::getline(lines, line)) {
    const auto e = nlohmann::json::parse(line);  // throws (and fails the test) when not JSON
    if (n++ == 0) {
      EXPECT_NE(e["message"].get<std::string>().find("caf\\xE9ok.mis"), std::string::npos);
    }
  }
  EXPECT_GT(n, 2);
}

TEST_F(CheckCli, WarningsGoToTheLogAndStderrAndChangeTheExitCodeOnlyWithWerror) {
  // b is never entered: a warning, not an error.
  write("w.mis",
        "<MMAN=\"a\"><TTRANS=\"always\" JPM=\"END\"></MMAN>\n"
        "<MMAN=\"b\"><TTRANS=\"always\" JPM=\"END\"></MMAN>\n");
  const std::string line =
      "warning: w.mis:2:1: maneuver \"b\" is never entered: it is not its list's INIT and no "
      "transition of a maneuver that can be entered jumps to it\n";
  const auto r = run("check w.mis");
  EXPECT_EQ(r.exit, 0) << r.err;
  EXPECT_EQ(r.err, line);
  EXPECT_EQ(r.out, "w.mis: ok (2 maneuvers, 1 sequence, 1 warning)\n");
  EXPECT_EQ(slurp(dir_ / "w.log"), line);
  EXPECT_EQ(run("check w.mis --werror").exit, 1);
  EXPECT_EQ(run("check ok.mis --werror", {}).exit, 1);  // a missing file is still an error
  write("ok.mis", kClean);
  EXPECT_EQ(run("check ok.mis --werror").exit, 0);
  const auto j = nlohmann::json::parse(run("check w.mis --json").out);
  ASSERT_EQ(j[0]["warnings"].size(), 1u);
  EXPECT_EQ(j[0]["warnings"][0]["line"], 2);
  EXPECT_EQ(j[0]["warnings"][0]["line_text"], line.substr(0, line.size() - 1));
  EXPECT_EQ(j[0]["status"], "ok");
  // run writes them to its .log too, and runs.
  const auto ran = run("run w.mis -q");
  EXPECT_EQ(ran.exit, 0) << ran.err;
  EXPECT_EQ(slurp(dir_ / "w.log"), line);
}

TEST_F(CheckCli, JsonHasNoOkLine) {
  write("ok.mis", kClean);
  const auto r = run("check ok.mis --json");
  EXPECT_EQ(r.exit, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);  // nothing but the JSON on stdout
  ASSERT_EQ(j.size(), 1u);
  EXPECT_EQ(j[0]["status"], "ok");
}

TEST_F(CheckCli, MissingFileIsAnError) {
  const auto r = run("check nope.mis");
  EXPECT_EQ(r.exit, 1);
  EXPECT_EQ(r.err, "<LF> nope.mis:1:1: cannot read nope.mis: no such file\n");
}

TEST_F(CheckCli, UnwritableLogIsAWarningWithoutErrorsAndAnErrorWithThem) {
  // A clean mission loses nothing when its empty .log cannot be written: "ok", exit 0.
  write("ok.mis", kClean);
  auto r = run("check ok.mis --log no/such/dir/x.log");
  EXPECT_EQ(r.exit, 0) << r.err;
  EXPECT_EQ(r.out, "ok.mis: ok (2 maneuvers, 1 sequence)\n");
  EXPECT_NE(r.err.find("manobra: warning: no/such/dir/x.log: cannot write"), std::string::npos)
      << r.err;
  write("bad.mis", kBroken);
  r = run("check bad.mis --log no/such/dir/x.log");
  EXPECT_EQ(r.exit, 1);
  EXPECT_NE(r.err.find("manobra: no/such/dir/x.log: cannot write"), std::string::npos) << r.err;
  EXPECT_EQ(r.err.find("warning"), std::string::npos) << r.err;
}

TEST_F(CheckCli, AnOutputThatIsAnInputIsRefusedAndTheInputKept) {
  write("x.log", kClean);  // its .log beside it would be itself
  auto r = run("check x.log");
  EXPECT_EQ(r.exit, 2);
  EXPECT_EQ(r.err,
            "manobra: the .log of x.log (x.log) would overwrite the mission (x.log); "
            "refusing\n");
  EXPECT_EQ(slurp(dir_ / "x.log"), kClean);
  write("m.mis", kClean);
  r = run("check m.mis --log m.mis");
  EXPECT_EQ(r.exit, 2);
  EXPECT_EQ(r.err, "manobra: --log (m.mis) would overwrite the mission (m.mis); refusing\n");
  EXPECT_EQ(slurp(dir_ / "m.mis"), kClean);
  fs::create_symlink("m.mis", dir_ / "link.log");  // the same file by another name
  r = run("check m.mis --log link.log");
  EXPECT_EQ(r.exit, 2);
  EXPECT_NE(r.err.find("would overwrite the mission (m.mis)"), std::string::npos) << r.err;
  EXPECT_EQ(slurp(dir_ / "m.mis"), kClean);
}

TEST_F(CheckCli, TwoMissionsSharingOneLogAreRefused) {
  write("a.mis", kClean);
  write("a.txt", kBroken);
  const auto r = run("check a.mis a.txt");
  EXPECT_EQ(r.exit, 2);
  EXPECT_EQ(r.err,
            "manobra: the .log of a.mis and the .log of a.txt would both be written to "
            "a.log; give them different paths\n");
  EXPECT_FALSE(fs::exists(dir_ / "a.log"));
}

TEST_F(CheckCli, UsageErrorsExitTwo) {
  EXPECT_EQ(run("check").exit, 2);
  write("ok.mis", kClean);
  EXPECT_EQ(run("check ok.mis --bogus").exit, 2);
  EXPECT_EQ(run("check ok.mis --root does/not/exist").exit, 2);
  EXPECT_EQ(run("nosuchcommand").exit, 2);
}

TEST_F(CheckCli, GoldenLogs) {
  const fs::path golden = fs::path(MANOBRA_SOURCE_DIR) / "tests/mission/lang/golden";
  for (const char* name : {"clean", "every_code", "reading", "includes"}) {
    SCOPED_TRACE(name);
    const auto log = dir_ / (std::string(name) + ".log");
    const auto r = run(std::string("check ") + name + ".mis --log '" + log.string() + "'", golden);
    EXPECT_EQ(r.exit, std::string(name) == "clean" ? 0 : 1);
    EXPECT_EQ(slurp(log), slurp(golden / (std::string(name) + ".log")));
    EXPECT_EQ(r.err, slurp(log));
  }
}

TEST_F(CheckCli, ShippedMissions) {
  const fs::path missions = fs::path(MANOBRA_SOURCE_DIR) / "missions";
  for (const char* name : {"vacuum_robot.mis", "industrial_robot.mis", "includes.mis"}) {
    const auto r =
        run(std::string("check ") + name + " --log '" + (dir_ / "x.log").string() + "'", missions);
    EXPECT_EQ(r.exit, 0) << name << "\n" << r.err;
  }
}

}  // namespace
}  // namespace manobra::cli::test
