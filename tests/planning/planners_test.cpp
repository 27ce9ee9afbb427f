#include <gtest/gtest.h>

#include <set>

#include "manobra/planning/plan.h"
#include "manobra/planning/planners.h"
#include "spheres.h"

namespace manobra::planning {
namespace {

TEST(Planners, CatalogueIsListableAndUnique) {
  const auto names = planner_names();
  ASSERT_FALSE(names.empty());
  EXPECT_EQ(names.front(), kDefaultPlanner);
  EXPECT_EQ(std::set<std::string>(names.begin(), names.end()).size(), names.size());
  for (std::string_view n :
       {"RRT", "RRTstar", "InformedRRTstar", "BITstar", "ABITstar", "PRM", "PRMstar", "LazyPRMstar",
        "KPIECE1", "BKPIECE1", "LBKPIECE1", "EST", "SBL", "STRIDE", "FMT", "BFMT"}) {
    EXPECT_NE(find_planner(n), nullptr) << n;
  }
  ASSERT_NE(find_planner(kDefaultOptimizingPlanner), nullptr);
  EXPECT_TRUE(find_planner(kDefaultOptimizingPlanner)->optimizing);
  EXPECT_EQ(find_planner("rrtconnect"), nullptr);
  EXPECT_EQ(find_planner(""), nullptr);
}

class EveryPlanner : public ::testing::TestWithParam<std::string> {};

TEST_P(EveryPlanner, SolvesAnEasyQueryAndIsDeterministicWhenItSaysSo) {
  const testing::SpheresSpace space({{{0, 0, 0}, 1.0}, {{0, 2.5, 1}, 0.8}}, 0.2);
  PlanRequest req;
  req.planner = GetParam();
  req.bounds = testing::box(4.0, 4.0, 2.0);
  req.start = {{-3, 0, 0}, 0};
  req.goal = {{3, 0.5, 0}, 1.0};
  req.seed = 11;
  req.goal_tolerance = 0.2;
  req.budget.max_checks = 20'000;
  // Optimising planners use their whole budget: keep it small. FMT samples its batch and
  // SPARStwo grows a sparse roadmap, one termination test per step: they need more steps.
  const std::set<std::string> slow_starters{"FMT", "SPARStwo"};
  if (slow_starters.count(req.planner) != 0) {
    req.budget.max_iterations = 100'000;
    req.budget.max_checks = 200'000;
  } else {
    req.budget.max_iterations = 1'500;
  }
  const PlanResult a = plan(req, space);
  ASSERT_EQ(a.status, PlanStatus::Solved)
      << a.message << " after " << a.checks << " checks, " << a.iterations << " iterations; "
      << (a.planner_messages.empty() ? "" : a.planner_messages.front());
  EXPECT_TRUE(testing::path_free_fine(space, a.path));
  EXPECT_TRUE(a.path.front().position.isApprox(req.start.position));
  EXPECT_LE((a.path.back().position - req.goal.position).norm(), req.goal_tolerance);
  if (!find_planner(req.planner)->deterministic) return;
  const PlanResult b = plan(req, space);
  ASSERT_EQ(b.status, PlanStatus::Solved);
  ASSERT_EQ(a.path.size(), b.path.size());
  for (std::size_t i = 0; i < a.path.size(); ++i) {
    ASSERT_EQ(a.path[i].position, b.path[i].position) << i;
  }
  EXPECT_EQ(a.checks, b.checks);
}

INSTANTIATE_TEST_SUITE_P(All, EveryPlanner, ::testing::ValuesIn(planner_names()),
                         [](const auto& info) { return info.param; });

}  // namespace
}  // namespace manobra::planning
