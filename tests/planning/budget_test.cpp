// Planning budgets: TIME_LIMIT's default scales with the leg, ATTEMPTS retries a plan that spent
// its budget with twice the budget, and a failed plan says how much it spent and what to change.
#include <gtest/gtest.h>

#include "actions/legs.h"
#include "room_fixture.h"

namespace manobra::planning {
namespace {

using testing::Outcome;

std::vector<const mission::Event*> plans(const Outcome& o) {
  std::vector<const mission::Event*> out;
  for (const auto& e : o.events)
    if (e.event == "plan") out.push_back(&e);
  return out;
}

const mission::EventField* field(const mission::Event& e, std::string_view key) {
  for (const auto& f : e.fields)
    if (f.key == key) return &f;
  return nullptr;
}

PlanRequest leg(double distance) {
  PlanRequest r;
  r.start.position = {0, 0, 1};
  r.goal.position = {distance, 0, 1};
  return r;
}

TEST(Budget, TheDefaultTimeLimitScalesWithTheLegInVoxels) {
  using actions::default_time_limit;
  // 200 m at 0.2 m is 1000 voxels: ten seconds of work; a short leg keeps the base.
  EXPECT_DOUBLE_EQ(default_time_limit(1.0, leg(200), 0.2), 10.0);
  EXPECT_DOUBLE_EQ(default_time_limit(1.0, leg(5), 0.2), 1.0);
  EXPECT_DOUBLE_EQ(default_time_limit(2.0, leg(200), 0.2), 20.0);  // tunnel's base
  EXPECT_DOUBLE_EQ(default_time_limit(1.0, leg(1e5), 0.2), actions::kMaxDefaultTimeLimit);
  EXPECT_DOUBLE_EQ(default_time_limit(1.0, leg(200), 0.0), 1.0);       // no resolution: the base
  EXPECT_DOUBLE_EQ(default_time_limit(1.0, leg(68.4231), 0.2), 3.43);  // to 0.01 s, up
  EXPECT_DOUBLE_EQ(actions::attempt_time_limit(1.5, 1), 1.5);
  EXPECT_DOUBLE_EQ(actions::attempt_time_limit(1.5, 3), 6.0);
  EXPECT_DOUBLE_EQ(actions::attempt_time_limit(400, 2), 600.0);  // TIME_LIMIT's own bound
}

constexpr const char* kThroughTheDoor = R"(<MMAN="go">
  <MAC="goto" X="8" Y="1" Z="1.5" TIME_LIMIT="0.01" ATTEMPTS="%s"></MAC>
  <TTRANS="done" JPM="END">
  <TTRANS="plan_failed" JPM="END">
</MMAN>)";

Outcome through_the_door(const std::string& attempts) {
  std::string text = kThroughTheDoor;
  text.replace(text.find("%s"), 2, attempts);
  return testing::fly_in_room(text);
}

TEST(Budget, ATooSmallBudgetSaysSoAndWhatToChange) {
  // 1000 checks and 50 iterations do not find the door.
  const Outcome o = through_the_door("1");
  const auto p = plans(o);
  ASSERT_EQ(p.size(), 1u);
  EXPECT_EQ(field(*p[0], "attempt"), nullptr);  // a single plan reads as it always did
  EXPECT_NE(p[0]->message.find("no path found within the planning budget ("), std::string::npos)
      << p[0]->message;
  EXPECT_NE(p[0]->message.find(" at TIME_LIMIT 0.01 s: give a larger TIME_LIMIT, or ATTEMPTS "
                               "above 1 to retry with twice the budget"),
            std::string::npos)
      << p[0]->message;
}

TEST(Budget, AttemptsDoubleTheBudgetUntilOneSolves) {
  const Outcome o = through_the_door("8");
  EXPECT_EQ(o.result.outcome, mission::RunOutcome::Completed) << o.result.message;
  const auto p = plans(o);
  ASSERT_GE(p.size(), 2u);
  for (std::size_t i = 0; i < p.size(); ++i) {
    const auto* a = field(*p[i], "attempt");
    const auto* t = field(*p[i], "time_limit");
    ASSERT_NE(a, nullptr);
    ASSERT_NE(t, nullptr);
    EXPECT_EQ(std::get<std::int64_t>(a->value), static_cast<std::int64_t>(i + 1));
    EXPECT_DOUBLE_EQ(std::get<double>(t->value), 0.01 * double(1 << i));
    const bool last = i + 1 == p.size();
    EXPECT_EQ(p[i]->message == "solved", last) << p[i]->message;
    if (!last) {
      const std::string follows = "; attempt " + std::to_string(i + 1) + " of 8 follows with";
      EXPECT_NE(p[i]->message.find(follows), std::string::npos) << p[i]->message;
    }
  }
}

TEST(Budget, TheLastAttemptNamesWhatWasTried) {
  // A vehicle 1.5 m across (with its margin) does not pass the 1.2 m door: no budget helps.
  testing::FlyOptions wide;
  wide.vehicle_radius = 0.7;
  const Outcome o = testing::fly_in_room(R"(<MMAN="go">
  <MAC="goto" X="8" Y="3" Z="1.5" TIME_LIMIT="0.01" ATTEMPTS="2"></MAC>
  <TTRANS="done" JPM="END">
  <TTRANS="plan_failed" JPM="END">
</MMAN>)",
                                         wide);
  const auto p = plans(o);
  ASSERT_EQ(p.size(), 2u);
  EXPECT_NE(p[1]->message.find("at TIME_LIMIT 0.02 s, after 2 attempts from 0.01 s: the goal may "
                               "lie where the start cannot reach"),
            std::string::npos)
      << p[1]->message;
}

TEST(Budget, ABadGoalIsNotRetried) {
  // Inside the wall: no budget helps, so ATTEMPTS does not spend one.
  const Outcome o = testing::fly_in_room(R"(<MMAN="go">
  <MAC="goto" X="5" Y="2" Z="1.5" ATTEMPTS="4"></MAC>
  <TTRANS="plan_failed" JPM="END">
</MMAN>)");
  EXPECT_EQ(plans(o).size(), 1u);
}

}  // namespace
}  // namespace manobra::planning
