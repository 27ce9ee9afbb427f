// Scenario files: obstacles appearing and vanishing at mission times, every error located.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "manobra/planning/binding.h"

namespace manobra::planning {
namespace {

/// The single error of `text`, or a failure when it parses or has several.
std::string error_of(const std::string& text) {
  auto r = parse_scenario(text, "s.yaml");
  EXPECT_FALSE(r) << text;
  if (r) return {};
  EXPECT_EQ(r.error().size(), 1U) << support::format_errors(r.error());
  return support::format_error(r.error()[0]);
}

TEST(Scenario, BoxesAndSpheresAppearAndVanish) {
  auto r = parse_scenario(R"(obstacles:
  - box: [1, 2, 3, 0.5, 1, 2]
    appear: 12.5
  - sphere: [4, 5, 6, 0.75]
    appear: 2
    vanish: 20
)",
                          "s.yaml");
  ASSERT_TRUE(r) << support::format_error(r.error()[0]);
  ASSERT_EQ(r->size(), 3U);
  const WorldEvent& box = (*r)[0];
  EXPECT_EQ(box.t, 12'500'000);
  EXPECT_FALSE(box.remove);
  EXPECT_EQ(box.obstacle.kind, world::Obstacle::Kind::Box);
  EXPECT_TRUE(box.obstacle.center.isApprox(Eigen::Vector3d(1, 2, 3)));
  EXPECT_TRUE(box.obstacle.size.isApprox(Eigen::Vector3d(0.5, 1, 2)));
  EXPECT_EQ((*r)[1].t, 2'000'000);
  EXPECT_EQ((*r)[1].obstacle.kind, world::Obstacle::Kind::Sphere);
  EXPECT_DOUBLE_EQ((*r)[1].obstacle.radius, 0.75);
  EXPECT_FALSE((*r)[1].remove);
  EXPECT_EQ((*r)[2].t, 20'000'000);
  EXPECT_TRUE((*r)[2].remove);
  EXPECT_TRUE((*r)[2].obstacle.center.isApprox(Eigen::Vector3d(4, 5, 6)));
}

TEST(Scenario, AnEmptyListIsNoEvents) {
  auto r = parse_scenario("obstacles: []\n", "s.yaml");
  ASSERT_TRUE(r);
  EXPECT_TRUE(r->empty());
}

TEST(Scenario, SyntaxErrorIsLocated) {
  EXPECT_EQ(error_of("obstacles:\n  - box: [1, 2\n"), "s.yaml:3:1: end of sequence flow not found");
}

TEST(Scenario, TopLevelMustBeAMapWithObstacles) {
  EXPECT_EQ(error_of("- 1\n- 2\n"), "s.yaml:1:1: a scenario is a map with obstacles: [...]");
  EXPECT_EQ(error_of(""), "s.yaml: a scenario is a map with obstacles: [...]");
  auto both = parse_scenario("other: 1\n", "s.yaml");
  ASSERT_FALSE(both);
  ASSERT_EQ(both.error().size(), 2U);
  EXPECT_EQ(support::format_error(both.error()[0]),
            "s.yaml:1:1: unknown key \"other\" in a scenario (known: obstacles)");
  EXPECT_EQ(support::format_error(both.error()[1]),
            "s.yaml:1:1: a scenario needs obstacles: [...]");
  EXPECT_EQ(error_of("obstacles: 3\n"), "s.yaml:1:12: obstacles must be a list");
}

TEST(Scenario, EntryMustBeAMapOfKnownKeys) {
  EXPECT_EQ(error_of("obstacles:\n  - 3\n"),
            "s.yaml:2:5: each obstacle is a map with box or sphere, appear and optionally vanish");
  EXPECT_EQ(error_of("obstacles:\n  - box: [0, 0, 0, 1, 1, 1]\n    appear: 1\n    colour: red\n"),
            "s.yaml:4:5: unknown key \"colour\" in an obstacle (known: box, sphere, appear, "
            "vanish)");
}

TEST(Scenario, ShapeErrors) {
  EXPECT_EQ(error_of("obstacles:\n  - appear: 1\n"),
            "s.yaml:2:5: an obstacle needs box: [x, y, z, sx, sy, sz] or sphere: [x, y, z, r]");
  EXPECT_EQ(error_of("obstacles:\n  - box: [0, 0, 0, 1, 1, 1]\n    sphere: [0, 0, 0, 1]\n"
                     "    appear: 1\n"),
            "s.yaml:3:13: an obstacle is a box or a sphere, not both");
  EXPECT_EQ(error_of("obstacles:\n  - box: [0, 0, 0, 1, 1]\n    appear: 1\n"),
            "s.yaml:2:10: box must be a list of 6 numbers [x, y, z, size_x, size_y, size_z]");
  EXPECT_EQ(error_of("obstacles:\n  - box: [0, 0, zero, 1, 1, 1]\n    appear: 1\n"),
            "s.yaml:2:17: each number of box must be a number");
  EXPECT_EQ(error_of("obstacles:\n  - box: [0, 0, 0, 1, 0, 1]\n    appear: 1\n"),
            "s.yaml:2:10: box sizes must be positive");
  EXPECT_EQ(error_of("obstacles:\n  - sphere: [0, 0, 0]\n    appear: 1\n"),
            "s.yaml:2:13: sphere must be a list of 4 numbers [x, y, z, radius]");
  EXPECT_EQ(error_of("obstacles:\n  - sphere: [0, 0, 0, -1]\n    appear: 1\n"),
            "s.yaml:2:13: sphere radius must be positive");
}

TEST(Scenario, SizesBeyondThePhysicalBoundAreRefused) {
  // A sphere of radius 1e308 was accepted and hung the picture writer.
  EXPECT_EQ(error_of("obstacles:\n  - sphere: [0, 0, 0, 1e308]\n    appear: 1\n"),
            "s.yaml:2:13: sphere radius must be at most 10000 m (got 1e+308)");
  EXPECT_EQ(error_of("obstacles:\n  - box: [0, 0, 0, 1, 20000, 1]\n    appear: 1\n"),
            "s.yaml:2:10: box sizes must be at most 10000 m (got 20000)");
  EXPECT_TRUE(
      parse_scenario("obstacles:\n  - sphere: [0, 0, 0, 10000]\n    appear: 1\n", "s.yaml"));
}

TEST(Scenario, TimeErrors) {
  EXPECT_EQ(error_of("obstacles:\n  - sphere: [0, 0, 0, 1]\n"),
            "s.yaml:2:5: an obstacle needs appear: SECONDS (the mission time it appears)");
  EXPECT_EQ(error_of("obstacles:\n  - sphere: [0, 0, 0, 1]\n    appear: soon\n"),
            "s.yaml:3:13: appear must be a number");
  EXPECT_EQ(error_of("obstacles:\n  - sphere: [0, 0, 0, 1]\n    appear: -1\n"),
            "s.yaml:3:13: appear must be seconds >= 0");
  EXPECT_EQ(error_of("obstacles:\n  - sphere: [0, 0, 0, 1]\n    appear: 5\n    vanish: 5\n"),
            "s.yaml:4:13: vanish must come after appear");
  EXPECT_EQ(error_of("obstacles:\n  - sphere: [0, 0, 0, 1]\n    appear: 5\n    vanish: -2\n"),
            "s.yaml:4:13: vanish must be seconds >= 0");
  // Times beyond what microseconds hold once wrapped to a negative time (found by fuzzing).
  EXPECT_EQ(error_of("obstacles:\n  - sphere: [0, 0, 0, 1]\n    appear: 1e300\n"),
            "s.yaml:3:13: appear must be at most 1000000000 seconds");
  EXPECT_EQ(error_of("obstacles:\n  - sphere: [0, 0, 0, 1]\n    appear: 1\n    vanish: 9.3e12\n"),
            "s.yaml:4:13: vanish must be at most 1000000000 seconds");
  auto edge = parse_scenario("obstacles:\n  - {sphere: [0, 0, 0, 1], appear: 1e9}\n", "s.yaml");
  ASSERT_TRUE(edge);
  EXPECT_EQ(edge->at(0).t, 1'000'000'000'000'000);
}

TEST(Scenario, EveryErrorIsReported) {
  auto r = parse_scenario(
      "obstacles:\n  - box: [0, 0, 0, 1, 1, -1]\n    appear: 1\n  - sphere: [0, 0, 0, 1]\n",
      "s.yaml");
  ASSERT_FALSE(r);
  ASSERT_EQ(r.error().size(), 2U);
  EXPECT_EQ(support::format_error(r.error()[0]), "s.yaml:2:10: box sizes must be positive");
  EXPECT_EQ(support::format_error(r.error()[1]),
            "s.yaml:4:5: an obstacle needs appear: SECONDS (the mission time it appears)");
}

TEST(Scenario, MissingFileIsAnError) {
  auto r = load_scenario("/nonexistent/s.yaml");
  ASSERT_FALSE(r);
  EXPECT_EQ(support::format_error(r.error().at(0)),
            "/nonexistent/s.yaml: cannot open: No such file or directory");
}

TEST(Scenario, ShippedForestScenarioLoads) {
  auto r = load_scenario(std::filesystem::path(MANOBRA_SOURCE_DIR) /
                         "missions/planning/forest_transit.scenario.yaml");
  ASSERT_TRUE(r) << support::format_error(r.error()[0]);
  ASSERT_EQ(r->size(), 4U);
  EXPECT_EQ((*r)[0].t, 8'000'000);
  EXPECT_EQ((*r)[1].t, 31'000'000);
  EXPECT_TRUE((*r)[3].remove);
}

}  // namespace
}  // namespace manobra::planning
