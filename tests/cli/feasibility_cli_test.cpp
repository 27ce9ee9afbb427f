// `manobra check --map … [--plan]`, `run`'s check before the first step and `map probe`: over a
// shipped map and its points, the outcomes and every error path of the options.
#include <nlohmann/json.hpp>

#include "cli_test_util.h"

namespace manobra::cli::test {
namespace {

using FeasibilityCli = CliTest;

const std::string kMaps = std::string(MANOBRA_SOURCE_DIR) + "/maps/";

std::string map_args() {
  return "--map '" + kMaps + "warehouse.bt'";
}

constexpr const char* kGoto =
    "<MMAN=\"a\">\n<MAC=\"goto\" TARGET=\"%s\"></MAC>\n<TTRANS=\"done\" JPM=\"END\">\n</MMAN>\n";

std::string mission_to(const std::string& target) {
  std::string m = kGoto;
  m.replace(m.find("%s"), 2, target);
  return m;
}

TEST_F(FeasibilityCli, CheckWithTheMapReportsAnUnknownTarget) {
  write("m.mis", mission_to("dokc_1"));
  const auto r = run("check m.mis " + map_args());
  EXPECT_EQ(r.exit, 1) << r.err;
  EXPECT_NE(r.err.find("<AV> m.mis:2:1: goto: TARGET \"dokc_1\" names no point of the map (did you "
                       "mean \"dock_1\"?)"),
            std::string::npos)
      << r.err;
  EXPECT_EQ(slurp(dir_ / "m.log"), r.err);
  // The language check alone (no --map) knows nothing of the map's points.
  EXPECT_EQ(run("check m.mis").exit, 0);
}

TEST_F(FeasibilityCli, CheckPlanPlansTheLegsAndSaysSo) {
  write("m.mis", mission_to("dock_1"));
  const auto r = run("check m.mis --plan " + map_args());
  EXPECT_EQ(r.exit, 0) << r.err;
  EXPECT_EQ(r.out, "m.mis: ok (1 maneuver, 1 sequence, 1 leg planned)\n");
  const auto j = run("check m.mis --plan --json " + map_args());
  EXPECT_EQ(j.exit, 0) << j.err;
  const auto doc = nlohmann::json::parse(j.out);
  ASSERT_EQ(doc.at(0).at("legs").size(), 1U);
  EXPECT_EQ(doc.at(0).at("legs").at(0).at("status"), "solved");
  EXPECT_EQ(doc.at(0).at("legs").at(0).at("action"), "goto");
}

TEST_F(FeasibilityCli, JsonCarriesTheMapFindings) {
  write("m.mis",
        "<MMAN=\"a\">\n<MAC=\"goto\" X=\"1000\" Y=\"0\" Z=\"1\"></MAC>\n"
        "<TTRANS=\"done\" JPM=\"END\">\n</MMAN>\n");
  const auto r = run("check m.mis --json " + map_args());
  EXPECT_EQ(r.exit, 1);
  const auto doc = nlohmann::json::parse(r.out);
  const auto& d = doc.at(0).at("diagnostics").at(0);
  EXPECT_EQ(d.at("code"), "MAP");
  EXPECT_EQ(d.at("line"), 2);
  EXPECT_NE(d.at("message").get<std::string>().find("is outside the map's bounds by"),
            std::string::npos);
}

TEST_F(FeasibilityCli, PlanWithoutAMapNamesEveryPlanningAction) {
  write("m.mis", mission_to("dock_1"));
  const auto r = run("check m.mis --plan");
  EXPECT_EQ(r.exit, 1);
  EXPECT_EQ(r.err, "<MAP> m.mis:2:1: goto needs a map: give --map FILE\n");
}

TEST_F(FeasibilityCli, BadWorldOptionsAreUsageErrors) {
  write("m.mis", mission_to("dock_1"));
  const auto bad = run("check m.mis --start 1,x,3 " + map_args());
  EXPECT_EQ(bad.exit, 2);
  EXPECT_EQ(bad.err, "manobra: --start: bad pose \"1,x,3\": \"x\" is not a number\n");
  const auto few = run("check m.mis --start 1,2 " + map_args());
  EXPECT_EQ(few.exit, 2);
  EXPECT_NE(few.err.find("give x,y,z or x,y,z,yaw"), std::string::npos);
  const auto no_map = run("check m.mis --start 1,2,3");
  EXPECT_EQ(no_map.exit, 2);
  EXPECT_EQ(no_map.err, "manobra: --start and --points need --map (they are places on the map)\n");
  const auto no_points = run("check m.mis --points nowhere.json " + map_args());
  EXPECT_EQ(no_points.exit, 2);
  EXPECT_NE(no_points.err.find("nowhere.json"), std::string::npos);
  EXPECT_EQ(run("check m.mis --map nowhere.bt").exit, 2);  // CLI11: not an existing file
  const auto vehicle = run("check m.mis --vehicle submarine " + map_args());
  EXPECT_EQ(vehicle.exit, 2);
  EXPECT_NE(vehicle.err.find("submarine"), std::string::npos);
}

TEST_F(FeasibilityCli, RunRefusesToStartOnAnError) {
  write("m.mis", mission_to("dokc_1"));
  const auto r = run("run m.mis -q " + map_args());
  EXPECT_EQ(r.exit, 1);
  EXPECT_NE(r.err.find("<AV> m.mis:2:1: goto: TARGET \"dokc_1\""), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("manobra: m.mis has 1 error(s) (see m.log); not running"),
            std::string::npos);
  EXPECT_EQ(r.out, "");
  EXPECT_NE(slurp(dir_ / "m.log").find("<AV> m.mis:2:1:"), std::string::npos);
  const auto no_map = run("run m.mis -q");
  EXPECT_EQ(no_map.exit, 1);
  EXPECT_NE(no_map.err.find("<MAP> m.mis:2:1: goto needs a map: give --map FILE"),
            std::string::npos);
  write("ok.mis", mission_to("dock_1"));
  const auto ok = run("run ok.mis -q " + map_args());
  EXPECT_EQ(ok.exit, 0) << ok.err;
  EXPECT_EQ(slurp(dir_ / "ok.log"), "");
  // The summary gives the world's load apart: reading the map and building its field take time.
  EXPECT_NE(ok.out.find("load time: "), std::string::npos) << ok.out;
  EXPECT_EQ(ok.out.find(", world 0.000 s)"), std::string::npos) << ok.out;
}

TEST_F(FeasibilityCli, MapProbeSaysWhatAPlaceIs) {
  const auto free_place = run("map probe '" + kMaps + "warehouse.bt' 30,9,1.5 --json");
  ASSERT_EQ(free_place.exit, 0) << free_place.err;
  const auto f = nlohmann::json::parse(free_place.out);
  EXPECT_EQ(f.at("state"), "free");
  EXPECT_EQ(f.at("map"), "free");
  EXPECT_TRUE(f.at("nearest").is_null());
  EXPECT_DOUBLE_EQ(f.at("needed").get<double>(), 0.5);
  const auto outside = run("map probe '" + kMaps + "warehouse.bt' 2,2,100 --json");
  ASSERT_EQ(outside.exit, 0) << outside.err;
  const auto o = nlohmann::json::parse(outside.out);
  EXPECT_EQ(o.at("state"), "outside");
  EXPECT_FALSE(o.at("nearest").is_null());
  EXPECT_GT(o.at("outside_by").at(2).get<double>(), 90.0);
  const auto text = run("map probe '" + kMaps + "warehouse.bt' 2,2,100");
  EXPECT_NE(text.out.find("vehicle     outside the map's bounds by"), std::string::npos)
      << text.out;
  EXPECT_NE(text.out.find("fix         nearest free place for the vehicle: ("), std::string::npos);
  EXPECT_EQ(run("map probe '" + kMaps + "warehouse.bt' 2,2").exit, 2);
  EXPECT_EQ(run("map probe '" + kMaps + "warehouse.bt' 2,2,1 --vehicle submarine").exit, 1);
  EXPECT_EQ(run("map probe nowhere.bt 2,2,1").exit, 1);
}

TEST_F(FeasibilityCli, MapSampleWritesPointsThatCheckUses) {
  const auto r =
      run("map sample '" + kMaps + "warehouse.bt' --free 3 --min-separation 5 --points p.json");
  ASSERT_EQ(r.exit, 0) << r.err;
  EXPECT_EQ(r.out, "p.json: 3 free places for the multirotor\n");
  const auto doc = nlohmann::json::parse(slurp(dir_ / "p.json"));
  ASSERT_EQ(doc.at("points").size(), 3U);
  EXPECT_EQ(run("map sample '" + kMaps + "warehouse.bt' --free 3 --min-separation 5 --json").out,
            slurp(dir_ / "p.json"));
  // The sampled places are TARGETs at once (the start from --start: the file has no home).
  write("m.mis", mission_to("free_2"));
  const auto c = run("check m.mis --plan --points p.json --start 30,9,1.5 " + map_args());
  EXPECT_EQ(c.exit, 0) << c.err;
  EXPECT_EQ(run("map sample '" + kMaps + "warehouse.bt' --free 0").exit, 2);
  EXPECT_EQ(run("map sample '" + kMaps + "warehouse.bt' --free 2 --json --points q.json").exit, 2);
  const auto few = run("map sample '" + kMaps + "warehouse.bt' --free 50 --min-separation 1000");
  EXPECT_EQ(few.exit, 1);
  EXPECT_NE(few.err.find("only 1 of 50 free places found"), std::string::npos) << few.err;
}

}  // namespace
}  // namespace manobra::cli::test

namespace manobra::cli::test {
namespace {

TEST_F(FeasibilityCli, MapInfoCountsTheConnectedFreeSpace) {
  const std::string maze = "map info '" + kMaps + "maze.bt'";
  const auto j = run(maze + " --json");
  ASSERT_EQ(j.exit, 0) << j.err;
  const auto c = nlohmann::json::parse(j.out).at("connectivity");
  EXPECT_EQ(c.at("vehicle"), "multirotor");
  EXPECT_GE(c.at("components").get<int>(), 1);
  EXPECT_GT(c.at("free").get<long>(), 0);
  EXPECT_LE(c.at("largest").get<long>(), c.at("free").get<long>());
  EXPECT_TRUE(c.at("fine").get<bool>());
  const auto text = run(maze);
  ASSERT_EQ(text.exit, 0) << text.err;
  EXPECT_NE(text.out.find("free space  for the multirotor vehicle: "), std::string::npos)
      << text.out;
  EXPECT_NE(text.out.find(" connected; the largest has "), std::string::npos) << text.out;
  // Without it no world is built; a vehicle that is neither kind nor file is an error.
  const auto bare = run(maze + " --no-connectivity --json");
  ASSERT_EQ(bare.exit, 0) << bare.err;
  EXPECT_FALSE(nlohmann::json::parse(bare.out).contains("connectivity"));
  const auto bad = run(maze + " --vehicle submarine");
  EXPECT_EQ(bad.exit, 1);
  EXPECT_NE(bad.err.find("submarine: neither a vehicle kind"), std::string::npos) << bad.err;
}

}  // namespace
}  // namespace manobra::cli::test
