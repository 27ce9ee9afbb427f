// A run's scenario: obstacles appearing and vanishing at mission times, named by the run request
// as a file under --root (confined as missions are), given to the run, and in its trace as
// `obstacle` events with their shape and place; refused without a map and outside the root.
#include "service_test_util.h"

namespace manobra::service::test {
namespace {

class Scenario : public ::testing::Test {
 protected:
  TempDir dir_{"service_scenario"};
};

constexpr const char* kScenario =
    "obstacles:\n"
    "  - box: [20, 20, 9, 2, 2, 1]\n"
    "    appear: 0.5\n"
    "    vanish: 1.5\n"
    "  - sphere: [30, 25, 9, 1.5]\n"
    "    appear: 1\n";

TEST_F(Scenario, ARunTakesItAndItsTraceHasTheObstacles) {
  const fs::path root = dir_ / "root";
  write_file(root / "s.yaml", kScenario);
  Served s(dir_.path(), {}, root.string());
  const auto id = s.submit({{"mission_text", one_action("hover", " DURATION=\"3\"")},
                            {"map", "cave.bt"},
                            {"scenario", "s.yaml"}});
  ASSERT_GT(id, 0) << s.output();
  ASSERT_EQ(s.wait_ended(id), "completed") << s.run(id);
  const Http trace = s.call("GET", "/api/v1/runs/" + std::to_string(id) + "/trace");
  ASSERT_EQ(trace.status, 200);
  std::vector<json> obstacles;
  std::istringstream lines(trace.body);
  for (std::string line; std::getline(lines, line);) {
    const json e = json::parse(line);
    if (e["event"] == "obstacle") obstacles.push_back(e);
  }
  ASSERT_EQ(obstacles.size(), 3u) << trace.body;
  EXPECT_EQ(obstacles[0]["message"], "added");
  EXPECT_EQ(obstacles[0]["shape"], "box");
  EXPECT_EQ(obstacles[0]["x"], 20);
  EXPECT_EQ(obstacles[0]["size_z"], 1);
  EXPECT_EQ(obstacles[0]["due"], 0.5);
  EXPECT_EQ(obstacles[1]["message"], "added");
  EXPECT_EQ(obstacles[1]["shape"], "sphere");
  EXPECT_EQ(obstacles[1]["radius"], 1.5);
  EXPECT_EQ(obstacles[2]["message"], "removed");
  EXPECT_EQ(obstacles[2]["shape"], "box");
  EXPECT_EQ(obstacles[2]["due"], 1.5);
}

TEST_F(Scenario, OutsideTheRootIs403AndWithoutAMap400) {
  const fs::path root = dir_ / "root";
  write_file(root / "s.yaml", kScenario);
  write_file(dir_ / "outside.yaml", kScenario);
  Served s(dir_.path(), {}, root.string());
  const std::string mission = one_action("hover", " DURATION=\"1\"");
  for (const std::string& f : {std::string("../outside.yaml"), (dir_ / "outside.yaml").string()}) {
    const Http h =
        s.call("POST", "/api/v1/runs",
               json{{"mission_text", mission}, {"map", "cave.bt"}, {"scenario", f}}.dump());
    EXPECT_EQ(h.status, 403) << f << ": " << h.body;
  }
  const Http none = s.call("POST", "/api/v1/runs",
                           json{{"mission_text", mission}, {"scenario", "s.yaml"}}.dump());
  EXPECT_EQ(none.status, 400) << none.body;
  EXPECT_NE(none.body.find("\\\"scenario\\\" needs a \\\"map\\\""), std::string::npos) << none.body;
  const Http missing =
      s.call("POST", "/api/v1/runs",
             json{{"mission_text", mission}, {"map", "cave.bt"}, {"scenario", "none.yaml"}}.dump());
  EXPECT_EQ(missing.status, 404) << missing.body;
  // A check never runs, so it takes no scenario.
  const Http check = s.call("POST", "/api/v1/check",
                            json{{"mission_text", mission}, {"scenario", "s.yaml"}}.dump());
  EXPECT_EQ(check.status, 400) << check.body;
}

}  // namespace
}  // namespace manobra::service::test
