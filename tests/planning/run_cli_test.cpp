// `manobra run` over a shipped map: the picture beside the trace or where --picture says (PNG
// and SVG), --scenario, and their error paths; outputs that would overwrite each other; a stop
// request during a long plan, scenario obstacle insertion and map loading. Runs the binary.
#include <manobra/world/map.h>
#include <signal.h>

#include "../cli/cli_test_util.h"
#include "child.h"

namespace manobra::cli::test {
namespace {

using RunPicture = CliTest;

const std::string kSource = MANOBRA_SOURCE_DIR;

/// A short flight over the shipped maze: from its home 2 m east along the first corridor.
constexpr const char* kMazeHop =
    "<MMAN=\"hop\">\n<MAC=\"straight\" LENGTH=\"2\" SPEED=\"2\"></MAC>\n"
    "<TTRANS=\"failed\" JPM=\"ABORT\">\n<TTRANS=\"done\" JPM=\"END\">\n</MMAN>\n";

std::string maze() {
  return "--map '" + kSource + "/maps/maze.bt'";
}

TEST_F(RunPicture, PictureGoesBesideTheTraceByDefault) {
  write("hop.mis", kMazeHop);
  const auto r = run("run hop.mis -q " + maze() + " --trace out.jsonl");
  ASSERT_EQ(r.exit, 0) << r.err << r.out;
  EXPECT_NE(r.out.find("picture: out.png\n"), std::string::npos) << r.out;
  EXPECT_EQ(slurp(dir_ / "out.png").substr(0, 8), "\x89PNG\r\n\x1a\n");
  EXPECT_TRUE(fs::exists(dir_ / "out.flown.csv"));
}

TEST_F(RunPicture, PictureWhereAskedAsPngOrSvgAndNoneWithoutTrace) {
  write("hop.mis", kMazeHop);
  auto r = run("run hop.mis -q " + maze());
  ASSERT_EQ(r.exit, 0) << r.err;
  EXPECT_EQ(r.out.find("picture:"), std::string::npos) << r.out;
  r = run("run hop.mis -q " + maze() + " --picture hop.svg");
  ASSERT_EQ(r.exit, 0) << r.err;
  EXPECT_NE(r.out.find("picture: hop.svg\n"), std::string::npos) << r.out;
  EXPECT_NE(slurp(dir_ / "hop.svg").find("<svg"), std::string::npos);
  r = run("run hop.mis -q " + maze() + " --picture a.png --trace t.jsonl");
  ASSERT_EQ(r.exit, 0) << r.err;
  EXPECT_TRUE(fs::exists(dir_ / "a.png"));
  EXPECT_FALSE(fs::exists(dir_ / "t.png"));
}

TEST_F(RunPicture, PictureErrors) {
  write("hop.mis", kMazeHop);
  auto r = run("run hop.mis -q --picture a.png");
  EXPECT_EQ(r.exit, 2);
  EXPECT_EQ(r.err, "manobra: --picture needs --map (it draws the mission over the map)\n");
  r = run("run hop.mis -q " + maze() + " --picture a.jpg");
  EXPECT_EQ(r.exit, 2);
  EXPECT_EQ(r.err, "manobra: --picture a.jpg: give a .png or .svg file\n");
  r = run("run hop.mis -q " + maze() + " --picture nodir/a.png");
  EXPECT_EQ(r.exit, 1);
  EXPECT_NE(r.err.find("manobra: nodir/a.png: cannot write"), std::string::npos) << r.err;
}

TEST_F(RunPicture, ScenarioErrorsAreLocatedAndStopTheRun) {
  write("hop.mis", kMazeHop);
  write("bad.yaml", "obstacles:\n  - box: [1, 1, 1, 1, 1]\n    appear: 2\n  - appear: 3\n");
  auto r = run("run hop.mis -q " + maze() + " --scenario bad.yaml");
  EXPECT_EQ(r.exit, 2);
  EXPECT_EQ(r.err,
            "manobra: bad.yaml:2:10: box must be a list of 6 numbers [x, y, z, size_x, size_y, "
            "size_z]\nbad.yaml:4:5: an obstacle needs box: [x, y, z, sx, sy, sz] or sphere: "
            "[x, y, z, r]\n");
  r = run("run hop.mis -q --scenario bad.yaml");
  EXPECT_EQ(r.exit, 2);
  EXPECT_EQ(r.err, "manobra: --scenario needs --map (its obstacles are added to the map)\n");
}

TEST_F(RunPicture, PointsFileErrors) {
  write("hop.mis", kMazeHop);
  auto r = run("run hop.mis -q " + maze() + " --points missing.json");
  EXPECT_EQ(r.exit, 2);
  EXPECT_EQ(r.err, "manobra: missing.json: cannot open: No such file or directory\n");
  r = run("run hop.mis -q --points missing.json");
  EXPECT_EQ(r.exit, 2);
  EXPECT_EQ(r.err, "manobra: --points needs --map (they are places on the map)\n");
  write("p.json", "{\"points\": {\"home\": [1.4, 1.4, 1.5]}}");
  r = run("run hop.mis -q " + maze() + " --points p.json");
  EXPECT_EQ(r.exit, 0) << r.err;
}

TEST_F(RunPicture, ScenarioObstacleOnTheWayFailsTheStraight) {
  // The hop's end point (2 m east of home) is inside a sphere appearing at once: the straight
  // cannot reach it and the mission aborts, where without the scenario it completes.
  write("hop.mis", kMazeHop);
  write("wall.yaml", "obstacles:\n  - sphere: [3.5, 1, 1.5, 0.9]\n    appear: 0\n");
  auto r = run("run hop.mis -q " + maze() + " --scenario wall.yaml --trace t.jsonl");
  EXPECT_EQ(r.exit, 3) << r.out << r.err;
  EXPECT_NE(slurp(dir_ / "t.jsonl").find("plan_failed"), std::string::npos);
  EXPECT_EQ(slurp(dir_ / "t.png").substr(0, 4), "\x89PNG");  // nothing flown, still drawn
  r = run("run hop.mis -q " + maze());
  EXPECT_EQ(r.exit, 0) << r.out << r.err;
}

TEST_F(RunPicture, AScenarioObstacleTheWorldRefusesIsAnErrorInTheTraceAndOnTheTerminal) {
  // A sphere far outside the maze: refused when it is due, and said so; the hop still flies.
  write("hop.mis", kMazeHop);
  write("far.yaml", "obstacles:\n  - sphere: [500, 500, 1.5, 0.5]\n    appear: 0\n");
  const auto r = run("run hop.mis " + maze() + " --scenario far.yaml --trace t.jsonl");
  EXPECT_EQ(r.exit, 0) << r.out << r.err;
  EXPECT_NE(r.out.find("error in hop: the scenario's obstacle due at 0 s was refused: "),
            std::string::npos)
      << r.out;
  const std::string trace = slurp(dir_ / "t.jsonl");
  EXPECT_NE(trace.find("\"event\":\"error\",\"sequence\":\"main\",\"maneuver\":\"hop\""),
            std::string::npos)
      << trace;
  EXPECT_NE(trace.find("was refused: "), std::string::npos) << trace;
}

TEST_F(RunPicture, TraceAndPictureSharingAFileAreRefused) {
  // --trace t.png: the picture beside the trace would have replaced it.
  write("hop.mis", kMazeHop);
  const auto r = run("run hop.mis -q " + maze() + " --trace t.png");
  EXPECT_EQ(r.exit, 2);
  EXPECT_EQ(r.err,
            "manobra: the trace and the picture would both be written to t.png; give them "
            "different paths\n");
  EXPECT_FALSE(fs::exists(dir_ / "t.png"));
}

/// `manobra run MISSION -q --trace t.jsonl ARGS` in the scratch directory, as a child.
std::unique_ptr<manobra::test::Child> start_run(const fs::path& dir, const std::string& mission,
                                                std::vector<std::string> args) {
  std::vector<std::string> argv = {MANOBRA_BIN, "run", mission, "-q", "--trace", "t.jsonl"};
  argv.insert(argv.end(), args.begin(), args.end());
  return std::make_unique<manobra::test::Child>(
      argv, manobra::test::ChildOptions{dir / "out.txt", dir, -1, -1});
}

void expect_stopped(const std::string& trace) {
  EXPECT_TRUE(manobra::test::ends_with_mission_end(trace, "aborted", "stop requested"))
      << manobra::test::last_event(trace);
}

/// Once the run's action has started and worked 0.3 s, SIGTERM ends the run at once, aborted.
void expect_prompt_stop(manobra::test::Child& child, const fs::path& dir) {
  ASSERT_TRUE(manobra::test::wait_until(
      [&] { return slurp(dir / "t.jsonl").find("\"action_start\"") != std::string::npos; },
      30 * manobra::test::kSlowdown));
  std::this_thread::sleep_for(std::chrono::milliseconds(300));
  const auto e = child.finish(SIGTERM, 20 * manobra::test::kSlowdown);
  ASSERT_TRUE(e.in_time) << "still running " << e.seconds << " s after SIGTERM";
  EXPECT_EQ(e.code, 3) << slurp(dir / "out.txt");
  expect_stopped(slurp(dir / "t.jsonl"));
}

TEST_F(RunPicture, StopDuringALongOptimisingPlanIsHonouredAtOnce) {
  // RRT* over a budget of 600 s: before, the stop waited for the whole budget.
  write("far.mis",
        "<MMAN=\"go\">\n<MAC=\"goto\" TARGET=\"maze_centre\" PLANNER=\"RRTstar\" "
        "TIME_LIMIT=\"600\"></MAC>\n<TTRANS=\"done\" JPM=\"END\">\n</MMAN>\n");
  auto child = start_run(dir_, "far.mis", {"--map", kSource + "/maps/maze.bt"});
  expect_prompt_stop(*child, dir_);
}

TEST_F(RunPicture, StopDuringScenarioObstacleInsertionIsHonouredAtOnce) {
  // 1 000 boxes appearing at 0, inserted one by one when the hover starts: before, the stop
  // waited for every one of them (over a minute).
  std::string yaml = "obstacles:\n";
  for (int i = 0; i < 1000; ++i)
    yaml += "  - box: [" + std::to_string(5 + i % 30) + ".25, " +
            std::to_string(5 + (i / 30) % 30) + ".75, 2, 0.5, 0.5, 0.5]\n    appear: 0\n";
  write("many.yaml", yaml);
  write("h.mis",
        "<MMAN=\"a\"><MAC=\"hover\" DURATION=\"600\"></MAC>"
        "<TTRANS=\"done\" JPM=\"END\"></MMAN>\n");
  auto child =
      start_run(dir_, "h.mis", {"--map", kSource + "/maps/maze.bt", "--scenario", "many.yaml"});
  expect_prompt_stop(*child, dir_);
}

TEST_F(RunPicture, StopWhileTheMapLoadsEndsTheRunWithMissionEnd) {
  // Two voxels 40 m apart on the diagonal at 0.1 m: a field of 400^3 cells takes a while.
  world::Map map(0.1);
  map.set_voxel({0.05, 0.05, 0.05}, world::Occupancy::Occupied);
  map.set_voxel({40.05, 40.05, 40.05}, world::Occupancy::Occupied);
  map.set_box({{1, 1, 1}, {3, 3, 3}}, world::Occupancy::Free);
  map.prune();
  ASSERT_TRUE(map.save(dir_ / "far.bt"));
  write("w.mis",
        "<MMAN=\"a\"><MAC=\"wait\" DURATION=\"600\"></MAC>"
        "<TTRANS=\"done\" JPM=\"END\"></MMAN>\n");
  auto child = start_run(dir_, "w.mis", {"--realtime", "--map", "far.bt", "--start", "2,2,2"});
  // The .log is written once the mission is loaded, just before the map.
  ASSERT_TRUE(manobra::test::wait_until([&] { return fs::exists(dir_ / "w.log"); },
                                        30 * manobra::test::kSlowdown));
  std::this_thread::sleep_for(std::chrono::milliseconds(100));
  const auto e = child->finish(SIGTERM, 20 * manobra::test::kSlowdown);
  ASSERT_TRUE(e.in_time) << "still running " << e.seconds << " s after SIGTERM";
  EXPECT_EQ(e.signal, 0);
  EXPECT_EQ(e.code, 3) << slurp(dir_ / "out.txt");
  const std::string t = slurp(dir_ / "t.jsonl");
  EXPECT_NE(t.find("\"event\":\"mission_start\""), std::string::npos) << t;
  expect_stopped(t);
}

}  // namespace
}  // namespace manobra::cli::test
