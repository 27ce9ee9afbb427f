// Planner-backed actions and transitions run by the real engine over a real world, in simulated
// time. Flown paths are re-checked with FCL.
#include <gtest/gtest.h>

#include "room_fixture.h"

namespace manobra::planning {
namespace {

using testing::Outcome;
using world::Point;

Outcome fly(const std::string& text, std::vector<WorldEvent> events = {},
            YawPose start = {{2, 2, 1.5}, 0}) {
  testing::FlyOptions o;
  o.events = std::move(events);
  o.start = start;
  return testing::fly_in_room(text, std::move(o));
}

int count(const Outcome& o, std::string_view event) {
  int n = 0;
  for (const auto& e : o.events) n += e.event == event ? 1 : 0;
  return n;
}

const mission::Event* first(const Outcome& o, std::string_view event) {
  for (const auto& e : o.events) {
    if (e.event == event) return &e;
  }
  return nullptr;
}

TEST(Actions, GotoFliesThroughTheDoorAndArrives) {
  const Outcome o = fly(R"(<MMAN="go">
  <MAC="goto" X="8" Y="2" Z="1.5" SPEED="2"></MAC>
  <TTRANS="done" JPM="END">
  <TTRANS="failed" JPM="ABORT">
</MMAN>)");
  EXPECT_EQ(o.result.outcome, mission::RunOutcome::Completed) << o.result.message;
  EXPECT_EQ(count(o, "plan"), 1);
  EXPECT_EQ(count(o, "arrived"), 1);
  EXPECT_EQ(count(o, "collision"), 0);
  ASSERT_FALSE(o.flown.empty());
  EXPECT_TRUE(o.flown.back().position.isApprox(Eigen::Vector3d(8, 2, 1.5)));
}

TEST(Actions, WholeRunIsDeterministic) {
  const std::string text = R"(<MMAN="go">
  <MAC="goto" TARGET="far_corner" SPEED="2"></MAC>
  <TTRANS="done" JPM="back">
</MMAN>
<MMAN="back">
  <MAC="home" SPEED="3"></MAC>
  <TTRANS="done" JPM="END">
</MMAN>)";
  const Outcome a = fly(text);
  const Outcome b = fly(text);
  EXPECT_EQ(a.result.outcome, mission::RunOutcome::Completed) << a.result.message;
  EXPECT_EQ(a.jsonl, b.jsonl);
  EXPECT_TRUE(a.flown.back().position.isApprox(Eigen::Vector3d(2, 2, 1.5)));
}

TEST(Actions, GoalInsideTheWallFiresPlanFailed) {
  const Outcome o = fly(R"(<MMAN="go">
  <MAC="goto" X="5" Y="2" Z="1.5"></MAC>
  <TTRANS="plan_failed" JPM="END">
</MMAN>)");
  EXPECT_EQ(o.result.outcome, mission::RunOutcome::CompletedWithFailures) << o.result.message;
  ASSERT_NE(first(o, "plan_failed"), nullptr);
  EXPECT_NE(first(o, "plan_failed")->message.find("goal"), std::string::npos);
}

TEST(Actions, UnknownTargetFails) {
  const Outcome o = fly(R"(<MMAN="go">
  <MAC="goto" TARGET="nowhere"></MAC>
  <TTRANS="failed" JPM="END">
</MMAN>)");
  ASSERT_NE(first(o, "plan_failed"), nullptr);
  EXPECT_NE(first(o, "plan_failed")->message.find("nowhere"), std::string::npos);
}

TEST(Actions, StraightAndCurve) {
  const Outcome o = fly(R"(<MMAN="leg">
  <MAC="straight" LENGTH="1" SPEED="1"></MAC>
  <TTRANS="done" JPM="turn">
</MMAN>
<MMAN="turn">
  <MAC="curve" ANGLE="90" RADIUS="1"></MAC>
  <TTRANS="done" JPM="END">
</MMAN>)");
  EXPECT_EQ(o.result.outcome, mission::RunOutcome::Completed) << o.result.message;
  EXPECT_EQ(count(o, "arrived"), 2) << o.jsonl;
  // 1 m ahead of (2,2) then a quarter circle of radius 1 to the left: (4, 3) heading +y.
  EXPECT_TRUE(o.flown.back().position.isApprox(Eigen::Vector3d(4, 3, 1.5), 1e-6))
      << o.flown.back().position.transpose();
}

const mission::EventPoints* plan_path(const mission::Event& e) {
  for (const auto& f : e.fields)
    if (f.key == "path") return std::get_if<mission::EventPoints>(&f.value);
  return nullptr;
}

TEST(Actions, PlanCarriesThePathFlownToTheMillimetre) {
  const Outcome o = fly(R"(<MMAN="go">
  <MAC="goto" X="8" Y="2" Z="1.5" SPEED="2"></MAC>
  <TTRANS="done" JPM="END">
</MMAN>)",
                        {}, {{2.0004, 2, 1.5}, 0});
  ASSERT_NE(first(o, "plan"), nullptr);
  const mission::EventPoints* path = plan_path(*first(o, "plan"));
  ASSERT_NE(path, nullptr) << o.jsonl;
  ASSERT_GE(path->size(), 3U) << o.jsonl;  // round the wall, through the door
  EXPECT_EQ(path->front(), (std::array<double, 3>{2, 2, 1.5}));
  EXPECT_EQ(path->back(), (std::array<double, 3>{8, 2, 1.5}));
  for (const auto& p : *path)
    for (const double v : p) EXPECT_EQ(v, std::round(v * 1000) / 1000) << v;
  EXPECT_NE(o.jsonl.find(R"("path":[[2,2,1.5],)"), std::string::npos) << o.jsonl;
}

TEST(Actions, ALongArcsPlanPathIsDecimatedToItsCap) {
  // Five turns of radius 1: 314 points at one every 0.1 m, decimated to 256 with both ends.
  const Outcome o = fly(R"(<MMAN="turn">
  <MAC="curve" ANGLE="1800" RADIUS="1" SPEED="3"></MAC>
  <TTRANS="done" JPM="END">
</MMAN>)");
  EXPECT_EQ(o.result.outcome, mission::RunOutcome::Completed) << o.result.message;
  ASSERT_NE(first(o, "plan"), nullptr);
  const mission::EventPoints* path = plan_path(*first(o, "plan"));
  ASSERT_NE(path, nullptr);
  EXPECT_EQ(path->size(), 256U);
  EXPECT_EQ(path->front(), (std::array<double, 3>{2, 2, 1.5}));
  EXPECT_EQ(path->back(), (std::array<double, 3>{2, 2, 1.5}));
  for (const auto& p : *path)  // every point on the circle round (2, 3)
    EXPECT_NEAR(std::hypot(p[0] - 2, p[1] - 3), 1.0, 1e-3);
}

TEST(Actions, ObstacleAheadFiresWhenABoxAppears) {
  WorldEvent box{3'000'000, world::Obstacle::box(Point(7, 2, 1.5), {1.0, 1.0, 1.0}), false};
  const Outcome o = fly(R"(<MMAN="go">
  <MAC="goto" X="8.5" Y="2" Z="1.5" SPEED="1"></MAC>
  <TTRANS="obstacle_ahead" DISTANCE="100" JPM="stop">
  <TTRANS="done" JPM="END">
</MMAN>
<MMAN="stop">
  <MAC="hover" DURATION="1"></MAC>
  <TTRANS="done" JPM="END">
</MMAN>)",
                        {box});
  const mission::Event* fired = nullptr;
  for (const auto& e : o.events) {
    if (e.event == "transition" && e.transition == "obstacle_ahead") fired = &e;
  }
  ASSERT_NE(fired, nullptr);
  EXPECT_EQ(fired->t, 3'000'000);
}

TEST(Actions, BlockedPathIsReplannedAndTheGoalReached) {
  WorldEvent box{2'000'000, world::Obstacle::box(Point(7, 2, 1.5), {1.0, 1.6, 3.0}), false};
  const Outcome o = fly(R"(<MMAN="go">
  <MAC="goto" X="8.5" Y="2" Z="1.5" SPEED="1" REPLAN="1"></MAC>
  <TTRANS="done" JPM="END">
  <TTRANS="failed" JPM="ABORT">
</MMAN>)",
                        {box});
  EXPECT_EQ(o.result.outcome, mission::RunOutcome::Completed) << o.result.message;
  EXPECT_GE(count(o, "replan"), 1);
  EXPECT_EQ(count(o, "arrived"), 1);
  EXPECT_EQ(count(o, "collision"), 0);
}

TEST(Actions, LowLightSwitchesTheLightsOnUnderTheRoof) {
  const Outcome o = fly(R"(<MMAN="wait">
  <MAC="hover" DURATION="1"></MAC>
  <TTRANS="low_light" EXEC="1" TIME="0.5">
  <TTRANS="done" JPM="END">
</MMAN>)");
  EXPECT_TRUE(o.lights);
  EXPECT_EQ(count(o, "lights"), 1);
}

TEST(Actions, WithoutAWorldActionsFailAndSayWhy) {
  mission::Registry registry;
  ASSERT_EQ(mission::register_builtins(registry), mission::RegisterStatus::Ok);
  ASSERT_EQ(register_planning(registry), mission::RegisterStatus::Ok);
  auto loaded = mission::load_mission_text(
      "<MMAN=\"go\">\n<MAC=\"goto\" X=\"1\"></MAC>\n<TTRANS=\"failed\" JPM=\"END\">\n</MMAN>\n",
      registry);
  ASSERT_EQ(loaded.status, mission::LoadStatus::Ok);
  mission::MissionRun run(*loaded.mission);
  mission::RecordingSink rec;
  run.add_sink(rec);
  EXPECT_EQ(run.run().outcome, mission::RunOutcome::CompletedWithFailures);
  bool said = false;
  for (const auto& e : rec.events()) said |= e.message.find("--map") != std::string::npos;
  EXPECT_TRUE(said);
}

TEST(Actions, UnknownPlannerIsALoadError) {
  mission::Registry registry;
  ASSERT_EQ(mission::register_builtins(registry), mission::RegisterStatus::Ok);
  ASSERT_EQ(register_planning(registry), mission::RegisterStatus::Ok);
  auto loaded = mission::load_mission_text(
      "<MMAN=\"go\">\n<MAC=\"goto\" X=\"1\" PLANNER=\"RRTfast\"></MAC>\n</MMAN>\n", registry);
  ASSERT_EQ(loaded.status, mission::LoadStatus::Failed);
  EXPECT_NE(mission::format_diagnostic(loaded.diagnostics.at(0)).find("RRTfast"),
            std::string::npos);
}

TEST(Actions, RegisteringTwiceIsRefused) {
  mission::Registry registry;
  ASSERT_EQ(register_planning(registry), mission::RegisterStatus::Ok);
  EXPECT_EQ(register_planning(registry), mission::RegisterStatus::DuplicateName);
  EXPECT_TRUE(registry.find_action("túnel"));
  EXPECT_TRUE(registry.find_action("recta"));
  EXPECT_TRUE(registry.find_transition("low_light")->execute);
}

}  // namespace
}  // namespace manobra::planning
