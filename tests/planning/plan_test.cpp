#include "manobra/planning/plan.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>

#include "spheres.h"
#include "threads.h"

namespace manobra::planning {
namespace {

using testing::box;
using testing::path_free_fine;
using testing::SpheresSpace;
using testing::wall_with_gap;

PlanRequest through_wall(std::string planner = "RRTConnect") {
  PlanRequest r;
  r.planner = std::move(planner);
  r.bounds = box(5.0, 5.2, 2.3);
  r.start = {{-4, 0, 0}, 0};
  r.goal = {{4, 0, 0}, 0};
  r.seed = 7;
  return r;
}

TEST(Plan, FindsTheGapInAWall) {
  const SpheresSpace space(wall_with_gap(), 0.2);
  ASSERT_FALSE(space.segment_free(through_wall().start, through_wall().goal));
  const PlanResult r = plan(through_wall(), space);
  ASSERT_EQ(r.status, PlanStatus::Solved) << r.message;
  ASSERT_GE(r.path.size(), 3u);
  EXPECT_TRUE(r.path.front().position.isApprox(through_wall().start.position));
  EXPECT_TRUE(r.path.back().position.isApprox(through_wall().goal.position));
  EXPECT_TRUE(path_free_fine(space, r.path));
  EXPECT_GT(r.min_clearance, 0.0);
  EXPECT_GT(r.length, 8.0);
  EXPECT_NEAR(r.length, path_length(r.path), 1e-9);
  EXPECT_GT(r.checks, 0u);
  EXPECT_GT(r.iterations, 0u);
}

using manobra::test::thread_count;

/// The spheres space, counting its process's threads whenever the planner asks it something.
class ThreadCountingSpace final : public SpaceQuery {
 public:
  explicit ThreadCountingSpace(const SpheresSpace& inner) : inner_(inner) {}
  bool pose_free(const YawPose& p) const override {
    most_ = std::max(most_, thread_count());
    return inner_.pose_free(p);
  }
  double clearance(const YawPose& p) const override {
    most_ = std::max(most_, thread_count());
    return inner_.clearance(p);
  }
  double resolution() const override { return inner_.resolution(); }
  long most() const { return most_; }

 private:
  const SpheresSpace& inner_;
  mutable long most_ = 0;
};

TEST(Plan, ASolveStartsNoThread) {
  // The budget and stop request are tested in the solving thread: no thread is started to
  // watch the time, as OMPL's timed termination conditions do.
  const SpheresSpace spheres(wall_with_gap(), 0.2);
  for (const char* planner : {"RRTConnect", "KPIECE1", "BKPIECE1"}) {
    const ThreadCountingSpace space(spheres);
    const long before = thread_count();
    const PlanResult r = plan(through_wall(planner), space);
    ASSERT_EQ(r.status, PlanStatus::Solved) << planner << ": " << r.message;
    EXPECT_EQ(space.most(), before) << planner;
  }
}

TEST(Plan, HeadingOfExactlyHalfATurnIsAValidStart) {
  // A vehicle facing -x (yaw = pi, e.g. after a 180 degree curve from heading 0) plans like any
  // other heading, in both state spaces.
  const SpheresSpace space(wall_with_gap(), 0.2);
  for (const SpaceKind kind : {SpaceKind::PositionYaw, SpaceKind::DubinsAltitude}) {
    for (const double yaw : {std::numbers::pi, -std::numbers::pi, 3.0 * std::numbers::pi}) {
      PlanRequest req = through_wall();
      req.space = kind;
      req.turn_radius = 0.5;
      req.start.yaw = yaw;
      req.goal.yaw = yaw;
      const PlanResult r = plan(req, space);
      EXPECT_EQ(r.status, PlanStatus::Solved) << "yaw " << yaw << ": " << r.message;
    }
  }
}

TEST(Plan, SameSeedSamePathDifferentSeedDifferentPath) {
  const SpheresSpace space(wall_with_gap(), 0.2);
  PlanRequest req = through_wall("RRT");
  req.simplify = false;
  const PlanResult a = plan(req, space);
  const PlanResult b = plan(req, space);
  req.seed = 8;
  const PlanResult c = plan(req, space);
  ASSERT_EQ(a.status, PlanStatus::Solved);
  ASSERT_EQ(b.status, PlanStatus::Solved);
  ASSERT_EQ(c.status, PlanStatus::Solved);
  ASSERT_EQ(a.path.size(), b.path.size());
  for (std::size_t i = 0; i < a.path.size(); ++i) {
    EXPECT_EQ(a.path[i].position, b.path[i].position);
    EXPECT_EQ(a.path[i].yaw, b.path[i].yaw);
  }
  EXPECT_EQ(a.checks, b.checks);
  bool differs = a.path.size() != c.path.size();
  for (std::size_t i = 0; !differs && i < a.path.size(); ++i) {
    differs = a.path[i].position != c.path[i].position;
  }
  EXPECT_TRUE(differs);
}

TEST(Plan, OptimisingPlannerStopsByBudgetNotTime) {
  // RRT* never declares itself done: the budget alone ends it, so two runs do the same work.
  const SpheresSpace space(wall_with_gap(), 0.2);
  PlanRequest req = through_wall("RRTstar");
  req.budget.max_checks = 8'000;
  const PlanResult a = plan(req, space);
  const PlanResult b = plan(req, space);
  ASSERT_EQ(a.status, PlanStatus::Solved);
  EXPECT_EQ(a.iterations, b.iterations);
  EXPECT_EQ(a.checks, b.checks);
  EXPECT_EQ(a.length, b.length);
  EXPECT_GE(a.checks, req.budget.max_checks);
}

TEST(Plan, IterationBudgetAlsoEndsPlanning) {
  const SpheresSpace space(wall_with_gap(), 0.2);
  PlanRequest req = through_wall("RRTstar");
  req.budget.max_iterations = 300;
  const PlanResult r = plan(req, space);
  EXPECT_LE(r.iterations, 302u);
  EXPECT_GE(r.iterations, 300u);
}

TEST(Plan, GoalInsideAnObstacleIsReportedWithoutPlanning) {
  const SpheresSpace space({{{4, 0, 0}, 0.5}}, 0.2);
  const PlanResult r = plan(through_wall(), space);
  EXPECT_EQ(r.status, PlanStatus::InvalidGoal);
  EXPECT_FALSE(r.message.empty());
  EXPECT_TRUE(r.path.empty());
}

TEST(Plan, StartInsideAnObstacle) {
  const SpheresSpace space({{{-4, 0, 0}, 0.5}}, 0.2);
  EXPECT_EQ(plan(through_wall(), space).status, PlanStatus::InvalidStart);
}

TEST(Plan, StartOutsideTheBounds) {
  const SpheresSpace space({}, 0.2);
  PlanRequest req = through_wall();
  req.start.position.x() = -9.0;
  EXPECT_EQ(plan(req, space).status, PlanStatus::InvalidStart);
}

TEST(Plan, EnclosedGoalRunsOutOfBudget) {
  // The goal sits in a closed shell of spheres: free, yet unreachable.
  std::vector<testing::Sphere> shell;
  for (int i = 0; i < 40; ++i) {
    for (int j = 0; j < 20; ++j) {
      const double th = 2 * std::numbers::pi * i / 40, ph = std::numbers::pi * (j + 0.5) / 20;
      shell.push_back({Eigen::Vector3d(4 + 1.2 * std::sin(ph) * std::cos(th),
                                       1.2 * std::sin(ph) * std::sin(th), 1.2 * std::cos(ph)),
                       0.3});
    }
  }
  shell.push_back({{4, 0, 1.2}, 0.35});
  shell.push_back({{4, 0, -1.2}, 0.35});
  const SpheresSpace space(shell, 0.2);
  PlanRequest req = through_wall();
  req.budget.max_checks = 5'000;
  const PlanResult r = plan(req, space);
  EXPECT_EQ(r.status, PlanStatus::NoSolution);
  EXPECT_NE(r.message.find("budget"), std::string::npos);
}

TEST(Plan, UnknownPlanner) {
  const SpheresSpace space({}, 0.2);
  const PlanResult r = plan(through_wall("RRTfast"), space);
  EXPECT_EQ(r.status, PlanStatus::UnknownPlanner);
  EXPECT_NE(r.message.find("RRTfast"), std::string::npos);
}

TEST(Plan, InvalidRequests) {
  const SpheresSpace space({}, 0.2);
  PlanRequest empty = through_wall();
  empty.bounds = world::Aabb{world::Point::Zero(), world::Point::Zero()};
  EXPECT_EQ(plan(empty, space).status, PlanStatus::InvalidRequest);
  PlanRequest radius = through_wall();
  radius.space = SpaceKind::DubinsAltitude;
  radius.turn_radius = 0.0;
  EXPECT_EQ(plan(radius, space).status, PlanStatus::InvalidRequest);
  PlanRequest budget = through_wall();
  budget.budget.max_checks = 0;
  EXPECT_EQ(plan(budget, space).status, PlanStatus::InvalidRequest);
  PlanRequest nan = through_wall();
  nan.goal.yaw = std::nan("");
  EXPECT_EQ(plan(nan, space).status, PlanStatus::InvalidRequest);
  PlanRequest dev = through_wall();
  dev.max_deviation = -1.0;
  EXPECT_EQ(plan(dev, space).status, PlanStatus::InvalidRequest);
  const SpheresSpace zero_res({}, 0.2, 0.0);
  EXPECT_EQ(plan(through_wall(), zero_res).status, PlanStatus::InvalidRequest);
}

TEST(Plan, StopRequestEndsPlanning) {
  const SpheresSpace space(wall_with_gap(), 0.2);
  std::stop_source source;
  source.request_stop();
  const PlanResult r = plan(through_wall("RRTstar"), space, source.get_token());
  EXPECT_EQ(r.status, PlanStatus::Stopped);
}

TEST(Plan, CorridorKeepsTheDetourClose) {
  // One obstacle on the line; a 1.5 m corridor allows going round it, but not via the far gap.
  const SpheresSpace space({{{0, 0, 0}, 0.5}}, 0.2);
  PlanRequest req = through_wall();
  req.max_deviation = 1.5;
  const PlanResult r = plan(req, space);
  ASSERT_EQ(r.status, PlanStatus::Solved) << r.message;
  EXPECT_TRUE(path_free_fine(space, r.path));
  for (const YawPose& p : r.path) EXPECT_LE(std::hypot(p.position.y(), p.position.z()), 1.5 + 1e-9);
  // A corridor too narrow to pass the obstacle: no path.
  req.max_deviation = 0.5;
  req.budget.max_checks = 5'000;
  EXPECT_EQ(plan(req, space).status, PlanStatus::NoSolution);
}

TEST(Plan, DubinsPathsNeverTurnTighterThanTheRadius) {
  const SpheresSpace space(wall_with_gap(), 0.2);
  PlanRequest req = through_wall();
  req.space = SpaceKind::DubinsAltitude;
  req.turn_radius = 1.5;
  req.start.yaw = 0.0;
  req.goal.yaw = 0.0;
  req.budget.max_checks = 400'000;
  const PlanResult r = plan(req, space);
  ASSERT_EQ(r.status, PlanStatus::Solved) << r.message;
  EXPECT_TRUE(path_free_fine(space, r.path));
  for (std::size_t i = 1; i < r.path.size(); ++i) {
    const Eigen::Vector3d d = r.path[i].position - r.path[i - 1].position;
    const double ds = std::hypot(d.x(), d.y());
    if (ds < 1e-6) continue;
    // A chord ds of a circle of radius R turns the heading by 2·asin(ds / 2R): no more allowed.
    const double allowed = 2.0 * std::asin(std::min(1.0, ds / 3.0));
    EXPECT_LE(std::abs(angle_diff(r.path[i - 1].yaw, r.path[i].yaw)), allowed + 1e-9) << i;
  }
  EXPECT_NEAR(r.path.back().yaw, 0.0, 1e-6);
}

// Simplification reports the planner's length beside the simplified one; it never lengthens the
// path nor lets it touch an obstacle, and a Dubins path keeps to its turn radius. Shortcuts in
// the Dubins space itself shorten curve paths over a few seeds.
TEST(Plan, SimplifiedPathsAreShorterFreeAndKeepTheTurnRadius) {
  const SpheresSpace space(wall_with_gap(), 0.2);
  for (const SpaceKind kind : {SpaceKind::PositionYaw, SpaceKind::DubinsAltitude}) {
    double raw = 0.0, simplified = 0.0;
    for (std::uint32_t seed = 1; seed <= 6; ++seed) {
      PlanRequest req = through_wall();
      req.space = kind;
      req.turn_radius = 1.0;
      req.seed = seed;
      req.budget.max_checks = 400'000;
      const PlanResult r = plan(req, space);
      ASSERT_EQ(r.status, PlanStatus::Solved) << r.message;
      EXPECT_TRUE(path_free_fine(space, r.path)) << "seed " << seed;
      EXPECT_GT(r.raw_length, 0.0);
      EXPECT_LE(r.length, r.raw_length + 1e-6) << "seed " << seed;
      raw += r.raw_length;
      simplified += r.length;
      req.simplify = false;
      const PlanResult plain = plan(req, space);
      ASSERT_EQ(plain.status, PlanStatus::Solved) << plain.message;
      EXPECT_NEAR(plain.raw_length, r.raw_length, 1e-9) << "the same planner's path";
      if (kind != SpaceKind::DubinsAltitude) continue;
      for (std::size_t i = 1; i < r.path.size(); ++i) {
        const Eigen::Vector3d d = r.path[i].position - r.path[i - 1].position;
        const double ds = std::hypot(d.x(), d.y());
        if (ds < 1e-6) continue;
        const double allowed = 2.0 * std::asin(std::min(1.0, ds / 2.0));
        ASSERT_LE(std::abs(angle_diff(r.path[i - 1].yaw, r.path[i].yaw)), allowed + 1e-9)
            << "seed " << seed << " pose " << i;
      }
    }
    EXPECT_LT(simplified, raw) << (kind == SpaceKind::DubinsAltitude ? "Dubins" : "R3 x yaw");
  }
}

TEST(Plan, ClearanceObjectiveBeatsRRTConnectInAPassage) {
  // A 2.4 m wide passage between two rows of spheres; the shortest path hugs a row.
  std::vector<testing::Sphere> rows;
  for (double x = -3.0; x <= 3.01; x += 0.5) {
    rows.push_back({{x, 1.2 + 0.4, 0}, 0.4});
    rows.push_back({{x, -1.2 - 0.4, 0}, 0.4});
  }
  rows.push_back({{0, 0.9, 0}, 0.4});  // a bulge pushes the straight line off-centre
  const SpheresSpace space(rows, 0.2);
  PlanRequest req;
  req.bounds = box(4.0, 2.0, 0.5);
  req.start = {{-3.8, 0.6, 0}, 0};
  req.goal = {{3.8, 0.6, 0}, 0};
  req.seed = 3;
  const PlanResult fast = plan(req, space);
  req.planner = "RRTstar";
  req.objective = Objective::ClearanceAndLength;
  req.clearance_weight = 2.0;
  req.budget.max_checks = 40'000;
  const PlanResult safe = plan(req, space);
  ASSERT_EQ(fast.status, PlanStatus::Solved);
  ASSERT_EQ(safe.status, PlanStatus::Solved) << safe.message;
  EXPECT_TRUE(path_free_fine(space, safe.path));
  EXPECT_GT(safe.min_clearance, fast.min_clearance);
}

}  // namespace
}  // namespace manobra::planning
