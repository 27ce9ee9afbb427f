// The waypoints action run by the real engine over a real in-memory world, in simulated time.
#include <gtest/gtest.h>

#include "room_fixture.h"

namespace manobra::planning {
namespace {

using testing::Outcome;

Outcome fly_text(const std::string& text) {
  testing::FlyOptions o;
  o.points = {{"far_corner", {9, 1, 1}}, {"near_door", {3, 4.6, 1.5}}};
  o.seed = 7;
  return testing::fly_in_room(text, std::move(o));
}

Outcome fly(const std::string& points) {
  return fly_text("<MMAN=\"go\">\n  <MAC=\"waypoints\" POINTS=\"" + points +
                  "\" SPEED=\"2\"></MAC>\n  <TTRANS=\"failed\" JPM=\"ABORT\">\n"
                  "  <TTRANS=\"done\" JPM=\"END\">\n</MMAN>\n");
}

std::vector<const mission::Event*> all(const Outcome& o, std::string_view event) {
  std::vector<const mission::Event*> out;
  for (const auto& e : o.events) {
    if (e.event == event) out.push_back(&e);
  }
  return out;
}

double field(const mission::Event& e, std::string_view key) {
  for (const auto& f : e.fields) {
    if (f.key == key) return std::get<double>(f.value);
  }
  ADD_FAILURE() << "no field " << key;
  return 0;
}

TEST(Waypoints, ReachesEveryWaypointInOrderThroughTheDoor) {
  const Outcome o = fly("3,4.6,1.5; 8,2,1.5 ; far_corner; 2, 2, 1.5;");
  EXPECT_EQ(o.result.outcome, mission::RunOutcome::Completed) << o.result.message;
  const auto arrived = all(o, "arrived");
  ASSERT_EQ(arrived.size(), 4U);
  const Eigen::Vector3d expected[4] = {{3, 4.6, 1.5}, {8, 2, 1.5}, {9, 1, 1}, {2, 2, 1.5}};
  for (int i = 0; i < 4; ++i) {
    const Eigen::Vector3d at(field(*arrived[i], "x"), field(*arrived[i], "y"),
                             field(*arrived[i], "z"));
    EXPECT_TRUE(at.isApprox(expected[i], 1e-6)) << i << ": " << at.transpose();
  }
  EXPECT_EQ(all(o, "plan").size(), 4U);
  EXPECT_EQ(all(o, "waypoint").size(), 4U);
  EXPECT_TRUE(all(o, "collision").empty());
  ASSERT_FALSE(o.flown.empty());
  EXPECT_TRUE(o.flown.back().position.isApprox(Eigen::Vector3d(2, 2, 1.5)));
}

TEST(Waypoints, BadItemsFailTheActionNamingTheItem) {
  const std::pair<std::string, std::string> cases[] = {
      {"1,2,3; 8,2", "item 2 \"8,2\": expected three numbers"},
      {"1,2,3; 8,2,1,4", "item 2 \"8,2,1,4\": expected three numbers"},
      {"1,x,3", "item 1 \"1,x,3\": \"x\" is not a number"},
      {"nowhere", "item 1 \"nowhere\": unknown named point"},
      {"1,2,3;; 4,5,1", "item 2 \"\": empty item"},
      {"", "item 1 \"\": empty item"},
      {"a b", "item 1 \"a b\": not x,y,z nor a point name"},
  };
  for (const auto& [points, message] : cases) {
    const Outcome o = fly(points);
    EXPECT_EQ(o.result.outcome, mission::RunOutcome::Aborted) << points;
    const auto failed = all(o, "plan_failed");
    ASSERT_EQ(failed.size(), 1U) << points;
    EXPECT_NE(failed[0]->message.find(message), std::string::npos)
        << points << " → " << failed[0]->message;
    EXPECT_EQ(o.flown.size(), 1U) << points;  // the start pose only
  }
}

TEST(Waypoints, UnreachableWaypointFailsThatLeg) {
  const Outcome o = fly("3,2,1.5; 5,2,1.5; 8,2,1.5");
  EXPECT_EQ(o.result.outcome, mission::RunOutcome::Aborted);
  EXPECT_EQ(all(o, "arrived").size(), 1U);
  ASSERT_EQ(all(o, "plan_failed").size(), 1U);
}

TEST(Waypoints, LeavingTheManeuverStopsTheRemainingLegs) {
  // After 3 s the mission leaves for `back`: the waypoints action is halted mid-leg and flies
  // no further leg; `home` then takes the vehicle back.
  const Outcome o = fly_text(R"(<MMAN="go">
  <MAC="waypoints" POINTS="3,4.6,1.5; 8,2,1.5; far_corner" SPEED="1"></MAC>
  <TTRANS="elapsed" SECONDS="3" JPM="back">
  <TTRANS="done" JPM="ABORT">
</MMAN>
<MMAN="back">
  <MAC="home" SPEED="2"></MAC>
  <TTRANS="done" JPM="END">
</MMAN>)");
  EXPECT_EQ(o.result.outcome, mission::RunOutcome::Completed) << o.result.message;
  int legs = 0;
  for (const auto& e : o.events) legs += e.event == "waypoint" ? 1 : 0;
  EXPECT_EQ(legs, 2);  // the first leg (2.8 m at 1 m/s) ends before 3 s, the second is halted
  int arrived_in_go = 0;
  for (const auto* e : all(o, "arrived")) arrived_in_go += e->maneuver == "go" ? 1 : 0;
  EXPECT_EQ(arrived_in_go, 1);
  ASSERT_FALSE(o.flown.empty());
  EXPECT_TRUE(o.flown.back().position.isApprox(Eigen::Vector3d(2, 2, 1.5)));
}

TEST(Waypoints, MissingPointsIsALoadError) {
  mission::Registry registry;
  ASSERT_EQ(mission::register_builtins(registry), mission::RegisterStatus::Ok);
  ASSERT_EQ(register_planning(registry), mission::RegisterStatus::Ok);
  ASSERT_TRUE(registry.find_action("waypoints").has_value());
  auto loaded = mission::load_mission_text(R"(<MMAN="go">
  <MAC="waypoints" SPEED="2"></MAC>
  <TTRANS="done" JPM="END">
</MMAN>)",
                                           registry);
  EXPECT_NE(loaded.status, mission::LoadStatus::Ok);
  ASSERT_FALSE(loaded.diagnostics.empty());
  EXPECT_NE(mission::format_diagnostic(loaded.diagnostics[0]).find("POINTS"), std::string::npos)
      << mission::format_diagnostic(loaded.diagnostics[0]);
}

}  // namespace
}  // namespace manobra::planning
