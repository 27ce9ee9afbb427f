// `manobra graph`: DOT, Mermaid and SVG (through Graphviz), to stdout or -o.
#include <sys/stat.h>

#include <vector>

#include "cli_test_util.h"

namespace manobra::cli::test {
namespace {

using GraphCli = CliTest;

TEST_F(GraphCli, DotToStdoutAndFile) {
  write("ok.mis", kClean);
  const auto r = run("graph ok.mis");
  EXPECT_EQ(r.exit, 0) << r.err;
  EXPECT_TRUE(r.out.starts_with("digraph mission {\n")) << r.out;
  EXPECT_NE(r.out.find("m0 -> m1 [label=\"done\\nevery 0.5 s\"];"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("m1 -> s0_end [label=\"always\"];"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("s0_start -> m0"), std::string::npos);
  EXPECT_EQ(run("graph ok.mis -o g.dot").exit, 0);
  EXPECT_EQ(slurp(dir_ / "g.dot"), r.out);
  EXPECT_EQ(run("graph ok.mis --format dot").out, r.out);  // the same bytes every time
}

TEST_F(GraphCli, Mermaid) {
  write("ok.mis", kClean);
  const auto r = run("graph ok.mis --format mermaid");
  EXPECT_EQ(r.exit, 0) << r.err;
  EXPECT_TRUE(r.out.starts_with("flowchart TB\n"));
  EXPECT_NE(r.out.find("m0 -->|\"done, every 0.5 s\"| m1"), std::string::npos) << r.out;
}

TEST_F(GraphCli, SvgThroughGraphviz) {
  write("ok.mis", kClean);
  const auto r = run("graph ok.mis --format svg");
  EXPECT_EQ(r.exit, 0) << r.err;
  EXPECT_NE(r.out.find("<svg"), std::string::npos);
  EXPECT_NE(r.out.find("every 0.5 s"), std::string::npos);
  EXPECT_EQ(run("graph ok.mis --format svg -o g.svg").exit, 0);
  EXPECT_NE(slurp(dir_ / "g.svg").find("</svg>"), std::string::npos);
}

TEST_F(GraphCli, OutputsAreAtomicAndNeverReplaceWhatIsNotAFile) {
  write("ok.mis", kClean);
  write("g.dot", "old");
  ASSERT_EQ(::mkfifo((dir_ / "fifo").c_str(), 0600), 0);
  for (const char* format : {"dot", "svg"}) {
    const auto r = run(std::string("graph ok.mis --format ") + format + " -o fifo");
    EXPECT_EQ(r.exit, 1) << format;
    EXPECT_NE(r.err.find("fifo: exists and is not a regular file"), std::string::npos) << r.err;
    EXPECT_TRUE(fs::is_fifo(dir_ / "fifo")) << format;  // refused, never removed or written
  }
  // A directory that does not exist and cannot be made: the old file beside is untouched.
  write("blocker", "a file where a directory would go");
  EXPECT_EQ(run("graph ok.mis -o blocker/g.dot").exit, 1);
  EXPECT_EQ(run("graph ok.mis -o g.dot").exit, 0);
  EXPECT_NE(slurp(dir_ / "g.dot"), "old");
  std::vector<std::string> names;
  for (const auto& e : fs::directory_iterator(dir_)) names.push_back(e.path().filename().string());
  for (const auto& n : names) EXPECT_EQ(n.find(".tmp-"), std::string::npos) << n;  // no leftovers
}

TEST_F(GraphCli, AGraphWrittenOverItsMissionIsRefused) {
  write("ok.mis", kClean);
  const auto r = run("graph ok.mis -o ok.mis");
  EXPECT_EQ(r.exit, 2);
  EXPECT_EQ(r.err, "manobra: -o (ok.mis) would overwrite the mission (ok.mis); refusing\n");
  EXPECT_EQ(slurp(dir_ / "ok.mis"), kClean);
}

TEST_F(GraphCli, ShippedMissionWithSequencesAndSubManeuvers) {
  const fs::path missions = fs::path(MANOBRA_SOURCE_DIR) / "missions";
  const auto r = run("graph industrial_robot.mis", missions);
  EXPECT_EQ(r.exit, 0) << r.err;
  EXPECT_NE(r.out.find("label=\"sequence route\""), std::string::npos);
  EXPECT_NE(r.out.find("label=\"sequence arm\""), std::string::npos);
  const auto v = run("graph vacuum_robot.mis", missions);
  EXPECT_NE(v.out.find("subgraph cluster_a1"), std::string::npos) << v.out;
}

TEST_F(GraphCli, ErrorsAndUsage) {
  write("bad.mis", kBroken);
  const auto r = run("graph bad.mis");
  EXPECT_EQ(r.exit, 1);
  EXPECT_EQ(r.out, "");
  EXPECT_EQ(r.err, kBrokenLog);
  write("ok.mis", kClean);
  EXPECT_EQ(run("graph ok.mis --format png").exit, 2);
  EXPECT_EQ(run("graph").exit, 2);
  EXPECT_EQ(run("graph ok.mis -o no/such/dir/g.dot").exit, 1);
}

}  // namespace
}  // namespace manobra::cli::test
