// OMPL side of a plan: state spaces, conversions, validity and motion checking over a SpaceQuery,
// the clearance objective. Internal to planning/.
#pragma once

#include <ompl/base/MotionValidator.h>
#include <ompl/base/OptimizationObjective.h>
#include <ompl/base/SpaceInformation.h>
#include <ompl/base/StateValidityChecker.h>
#include <ompl/geometric/PathGeometric.h>

#include <atomic>
#include <cstdint>
#include <memory>
#include <optional>

#include "manobra/planning/plan.h"
#include "manobra/planning/space_query.h"

namespace manobra::planning::detail {

namespace ob = ompl::base;

/// Work counters shared by the checkers of one plan (atomic: some planners use helper threads).
struct Counters {
  std::atomic<std::uint64_t> checks{0};
  std::atomic<std::uint64_t> iterations{0};
};

/// The space for a request, bounds set, with a position projection registered as default.
ob::StateSpacePtr make_space(const PlanRequest& request);

void to_state(SpaceKind kind, const YawPose& pose, ob::State* state);
YawPose from_state(SpaceKind kind, const ob::State* state);

/// The path as flown: its states, and over a Dubins space the points of its curves at most
/// `max_step` apart (along the space's own interpolation), so that following the result by
/// straight segments stays on the curves. Straight motions are left as one segment.
Path to_poses(const ompl::geometric::PathGeometric& path, SpaceKind kind, double max_step);

/// Optional corridor around the segment a→b (straight's MAX_DEVIATION).
struct Corridor {
  Eigen::Vector3d a;
  Eigen::Vector3d b;
  double radius;
  bool contains(const Eigen::Vector3d& p) const;
};

class QueryValidityChecker final : public ob::StateValidityChecker {
 public:
  QueryValidityChecker(const ob::SpaceInformationPtr& si, const SpaceQuery& query, SpaceKind kind,
                       std::optional<Corridor> corridor, Counters& counters);
  bool isValid(const ob::State* state) const override;
  double clearance(const ob::State* state) const override;
  /// Validity without counting (for the start/goal test and the final re-check).
  bool valid_pose(const YawPose& pose) const;
  /// Inside the corridor, when there is one.
  bool in_region(const YawPose& pose) const;

 private:
  const SpaceQuery& query_;
  SpaceKind kind_;
  std::optional<Corridor> corridor_;
  Counters& counters_;
};

/// Walks a motion along the space's own interpolation (Dubins curves included). Over a query
/// with MotionChecking::Clearance, it certifies the motion by clearance balls, jumping by the
/// clearance where it allows and bisecting down to the query's resolution elsewhere; with
/// MotionChecking::Sampled, it checks the pose at every resolution() along it. Every point
/// evaluated counts as one check.
class QueryMotionValidator final : public ob::MotionValidator {
 public:
  QueryMotionValidator(const ob::SpaceInformationPtr& si, const SpaceQuery& query, SpaceKind kind,
                       const QueryValidityChecker& checker, Counters& counters);
  bool checkMotion(const ob::State* s1, const ob::State* s2) const override;
  bool checkMotion(const ob::State* s1, const ob::State* s2,
                   std::pair<ob::State*, double>& last_valid) const override;

 private:
  /// MotionChecking::Sampled; `last_valid` null: OMPL's order (end first, then bisection).
  bool sampled(const ob::State* s1, const ob::State* s2,
               std::pair<ob::State*, double>* last_valid) const;
  /// MotionChecking::Clearance over R³ × SO(2): positions computed directly (a straight line;
  /// the clearance does not depend on the yaw), no OMPL state per point.
  bool straight_cover(const ob::State* s1, const ob::State* s2,
                      std::pair<ob::State*, double>& last_valid) const;
  /// A ground vehicle's floor at every resolution() along a motion of `length` (m) whose pose
  /// at t is pose_at(t); on failure `last_free` is the last supported t.
  template <class PoseAt>
  bool supported_along(const PoseAt& pose_at, double length, double& last_free) const;
  const SpaceQuery& query_;
  SpaceKind kind_;
  const QueryValidityChecker& checker_;
  Counters& counters_;
  Eigen::Vector3d lo_ = Eigen::Vector3d::Zero(), hi_ = Eigen::Vector3d::Zero();  ///< R³ bounds
};

/// length + weight · ∫ 1/max(clearance, floor) ds.
ob::OptimizationObjectivePtr make_objective(const ob::SpaceInformationPtr& si, Objective objective,
                                            double clearance_weight);

}  // namespace manobra::planning::detail
