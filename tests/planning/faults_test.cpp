// A planner that finds nothing: the goal is free but unreachable (the door of the room is shut).
// The budget (checks and iterations derived from TIME_LIMIT) is honoured, as the plan event
// reports it, and plan_failed fires.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "room_fixture.h"

namespace manobra::planning {
namespace {

using testing::Outcome;
using world::Point;

const mission::Event* first(const Outcome& o, std::string_view event) {
  for (const auto& e : o.events)
    if (e.event == event) return &e;
  return nullptr;
}

template <class T>
T field(const mission::Event& e, std::string_view key) {
  for (const auto& f : e.fields)
    if (f.key == key && std::holds_alternative<T>(f.value)) return std::get<T>(f.value);
  ADD_FAILURE() << "no field " << key;
  return T{};
}

/// One plan (ATTEMPTS 1), so that its budget is the one measured.
Outcome unreachable(const std::string& planner, double time_limit) {
  testing::FlyOptions o;
  // The door (x 4.8–5.2, y 4–5.2) shut from the start: (8, 2, 1.5) is free and unreachable.
  o.events.push_back({0, world::Obstacle::box(Point(5, 4.6, 1.5), {0.6, 1.6, 3.2}), false});
  return testing::fly_in_room(R"(<MMAN="go">
  <MAC="goto" X="8" Y="2" Z="1.5" PLANNER=")" +
                                  planner + R"(" TIME_LIMIT=")" + std::to_string(time_limit) +
                                  R"(" ATTEMPTS="1"></MAC>
  <TTRANS="plan_failed" JPM="hold">
  <TTRANS="done" JPM="ABORT">
</MMAN>
<MMAN="hold"> <TTRANS="elapsed" SECONDS="0.1" JPM="END"> </MMAN>)",
                              std::move(o));
}

// The planning budget per second of TIME_LIMIT (planning/src/actions/fly.h).
constexpr double kChecksPerSecond = 100'000;
constexpr double kIterationsPerSecond = 5'000;

void expect_budget_honoured(const Outcome& o, double time_limit, bool optimizing) {
  ASSERT_EQ(o.result.outcome, mission::RunOutcome::CompletedWithFailures)
      << o.result.message << o.jsonl;
  const mission::Event* plan = first(o, "plan");
  ASSERT_NE(plan, nullptr) << o.jsonl;
  EXPECT_EQ(field<std::string>(*plan, "status"), "no_solution");
  // The planner stopped at its budget: the checks it made are at most the budget plus what one
  // iteration (one motion, checked pose by pose) may add past it.
  const double budget = std::ceil(time_limit * kChecksPerSecond);
  const auto checks = static_cast<double>(field<std::int64_t>(*plan, "checks"));
  EXPECT_LE(checks, budget + 1000) << plan->message;
  // It stopped because the budget was spent (checks or iterations), not before.
  unsigned long said_checks = 0, iterations = 0;
  ASSERT_EQ(std::sscanf(plan->message.c_str(),
                        "no path found within the planning budget (%lu checks, %lu iterations)",
                        &said_checks, &iterations),
            2)
      << plan->message;
  EXPECT_EQ(static_cast<double>(said_checks), checks);
  const double max_iterations = std::ceil(time_limit * kIterationsPerSecond);
  EXPECT_TRUE(checks >= budget || static_cast<double>(iterations) >= max_iterations)
      << plan->message;
  EXPECT_LE(static_cast<double>(iterations), max_iterations + 1) << plan->message;
  // Planning time as the trace reports it: an optimising planner spends TIME_LIMIT, any other
  // is charged one engine step; never more than TIME_LIMIT and one step.
  const double planning = field<double>(*plan, "planning_time");
  EXPECT_LE(planning, time_limit + 0.01 + 1e-9);
  if (optimizing) {
    EXPECT_NEAR(planning, time_limit, 0.01 + 1e-9);
  }
  const mission::Event* failed = first(o, "plan_failed");
  ASSERT_NE(failed, nullptr) << o.jsonl;
  EXPECT_NE(failed->message.find("no path found within the planning budget"), std::string::npos)
      << failed->message;
  EXPECT_EQ(failed->t, plan->t);
  EXPECT_NE(std::find(o.result.visited.begin(), o.result.visited.end(), "hold"),
            o.result.visited.end());
}

TEST(PlanningFaults, AnUnreachableGoalSpendsTheBudgetAndFiresPlanFailed) {
  expect_budget_honoured(unreachable("RRTConnect", 0.3), 0.3, false);
}

TEST(PlanningFaults, AnOptimisingPlannerSpendsExactlyItsTimeLimit) {
  expect_budget_honoured(unreachable("RRTstar", 0.3), 0.3, true);
}

}  // namespace
}  // namespace manobra::planning
