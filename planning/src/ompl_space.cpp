// State spaces, conversions, validity and motion checkers, objective.
#include "manobra/planning/ompl/ompl_space.h"

#include <ompl/base/objectives/PathLengthOptimizationObjective.h>
#include <ompl/base/objectives/StateCostIntegralObjective.h>
#include <ompl/base/samplers/informed/RejectionInfSampler.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/base/spaces/SO2StateSpace.h>

#include <algorithm>
#include <cmath>
#include <queue>

#include "detail/cover.h"
#include "detail/dubins_space.h"

namespace manobra::planning::detail {
namespace {

/// Projects a state on its position, for KPIECE, SBL, STRIDE, ProjEST … (grid cells of 1/20 of
/// the bounds on each axis).
class PositionProjection final : public ob::ProjectionEvaluator {
 public:
  PositionProjection(const ob::StateSpace* space, SpaceKind kind, const world::Aabb& bounds)
      : ob::ProjectionEvaluator(space), kind_(kind), bounds_(bounds) {}
  unsigned int getDimension() const override { return 3; }
  void defaultCellSizes() override {
    cellSizes_.resize(3);
    // A flat axis (a ground vehicle's height) is one cell.
    for (int i = 0; i < 3; ++i) {
      const double extent = bounds_.max[i] - bounds_.min[i];
      cellSizes_[i] = extent > 0.0 ? extent / 20.0 : 1.0;
    }
  }
  void project(const ob::State* state, Eigen::Ref<Eigen::VectorXd> out) const override {
    const YawPose p = from_state(kind_, state);
    out = p.position;
  }

 private:
  SpaceKind kind_;
  world::Aabb bounds_;
};

class ClearanceIntegralObjective final : public ob::StateCostIntegralObjective {
 public:
  explicit ClearanceIntegralObjective(const ob::SpaceInformationPtr& si)
      : ob::StateCostIntegralObjective(si, false) {}
  ob::Cost stateCost(const ob::State* s) const override {
    constexpr double kFloor = 0.05;  // m: a touching state costs 20 per metre, not infinity
    return ob::Cost(1.0 / std::max(kFloor, si_->getStateValidityChecker()->clearance(s)));
  }
};

/// Dubins curves are asymmetric and break the triangle inequality: say so, so that OMPL picks
/// nearest-neighbour structures that do not assume a metric (GNAT would not terminate).
class NonMetricCompound final : public ob::CompoundStateSpace {
 public:
  bool isMetricSpace() const override { return false; }
};

/// Path length, with informed sampling by rejection: OMPL's direct informed sampler handles only
/// plain R^n, SE(2) and SE(3), not R³ × SO(2) or Dubins × R.
class LengthObjective final : public ob::PathLengthOptimizationObjective {
 public:
  using ob::PathLengthOptimizationObjective::PathLengthOptimizationObjective;
  ob::InformedSamplerPtr allocInformedStateSampler(const ob::ProblemDefinitionPtr& problem,
                                                   unsigned int max_calls) const override {
    return std::make_shared<ob::RejectionInfSampler>(problem, max_calls);
  }
};

}  // namespace

ob::StateSpacePtr make_space(const PlanRequest& request) {
  const world::Aabb& b = request.bounds;
  std::shared_ptr<ob::CompoundStateSpace> compound;
  if (request.space == SpaceKind::PositionYaw) {
    compound = std::make_shared<ob::CompoundStateSpace>();
  } else {
    compound = std::make_shared<NonMetricCompound>();
  }
  if (request.space == SpaceKind::PositionYaw) {
    auto r3 = std::make_shared<ob::RealVectorStateSpace>(3);
    ob::RealVectorBounds rb(3);
    for (int i = 0; i < 3; ++i) {
      rb.setLow(i, b.min[i]);
      rb.setHigh(i, b.max[i]);
    }
    r3->setBounds(rb);
    compound->addSubspace(r3, 1.0);
    compound->addSubspace(std::make_shared<ob::SO2StateSpace>(), 0.5);
  } else {
    auto dubins = std::make_shared<DubinsSpace>(request.turn_radius);
    ob::RealVectorBounds xy(2);
    for (int i = 0; i < 2; ++i) {
      xy.setLow(i, b.min[i]);
      xy.setHigh(i, b.max[i]);
    }
    dubins->setBounds(xy);
    auto z = std::make_shared<ob::RealVectorStateSpace>(1);
    z->setBounds(b.min.z(), b.max.z());
    compound->addSubspace(dubins, 1.0);
    compound->addSubspace(z, 1.0);
  }
  compound->lock();
  compound->registerDefaultProjection(
      std::make_shared<PositionProjection>(compound.get(), request.space, b));
  return compound;
}

namespace {
/// OMPL's SO(2) holds angles in [-pi, pi): std::remainder alone maps pi to pi, which OMPL's
/// bounds check refuses, so a vehicle facing exactly -x could not plan.
double to_ompl_angle(double yaw) {
  const double a = std::remainder(yaw, 2.0 * M_PI);
  return a >= M_PI ? a - 2.0 * M_PI : a;
}
}  // namespace

void to_state(SpaceKind kind, const YawPose& pose, ob::State* state) {
  auto* c = state->as<ob::CompoundState>();
  if (kind == SpaceKind::PositionYaw) {
    auto* r = c->as<ob::RealVectorStateSpace::StateType>(0);
    for (int i = 0; i < 3; ++i) r->values[i] = pose.position[i];
    c->as<ob::SO2StateSpace::StateType>(1)->value = to_ompl_angle(pose.yaw);
  } else {
    auto* se2 = c->as<ob::SE2StateSpace::StateType>(0);
    se2->setXY(pose.position.x(), pose.position.y());
    se2->setYaw(to_ompl_angle(pose.yaw));
    c->as<ob::RealVectorStateSpace::StateType>(1)->values[0] = pose.position.z();
  }
}

YawPose from_state(SpaceKind kind, const ob::State* state) {
  const auto* c = state->as<ob::CompoundState>();
  YawPose p;
  if (kind == SpaceKind::PositionYaw) {
    const auto* r = c->as<ob::RealVectorStateSpace::StateType>(0);
    p.position = {r->values[0], r->values[1], r->values[2]};
    p.yaw = c->as<ob::SO2StateSpace::StateType>(1)->value;
  } else {
    const auto* se2 = c->as<ob::SE2StateSpace::StateType>(0);
    p.position = {se2->getX(), se2->getY(),
                  c->as<ob::RealVectorStateSpace::StateType>(1)->values[0]};
    p.yaw = se2->getYaw();
  }
  return p;
}

bool Corridor::contains(const Eigen::Vector3d& p) const {
  const Eigen::Vector3d ab = b - a;
  const double len2 = ab.squaredNorm();
  const double t = len2 > 0.0 ? std::clamp((p - a).dot(ab) / len2, 0.0, 1.0) : 0.0;
  return (p - (a + t * ab)).norm() <= radius;
}

QueryValidityChecker::QueryValidityChecker(const ob::SpaceInformationPtr& si,
                                           const SpaceQuery& query, SpaceKind kind,
                                           std::optional<Corridor> corridor, Counters& counters)
    : ob::StateValidityChecker(si),
      query_(query),
      kind_(kind),
      corridor_(std::move(corridor)),
      counters_(counters) {
  specs_.clearanceComputationType = ob::StateValidityCheckerSpecs::BOUNDED_APPROXIMATE;
}

bool QueryValidityChecker::in_region(const YawPose& pose) const {
  return !corridor_ || corridor_->contains(pose.position);
}

bool QueryValidityChecker::valid_pose(const YawPose& pose) const {
  return in_region(pose) && query_.pose_free(pose);
}

bool QueryValidityChecker::isValid(const ob::State* state) const {
  counters_.checks.fetch_add(1, std::memory_order_relaxed);
  if (!si_->satisfiesBounds(state)) return false;
  return valid_pose(from_state(kind_, state));
}

double QueryValidityChecker::clearance(const ob::State* state) const {
  counters_.checks.fetch_add(1, std::memory_order_relaxed);
  return query_.clearance(from_state(kind_, state));
}

QueryMotionValidator::QueryMotionValidator(const ob::SpaceInformationPtr& si,
                                           const SpaceQuery& query, SpaceKind kind,
                                           const QueryValidityChecker& checker, Counters& counters)
    : ob::MotionValidator(si), query_(query), kind_(kind), checker_(checker), counters_(counters) {
  if (kind_ != SpaceKind::PositionYaw) return;
  const auto& b = si->getStateSpace()
                      ->as<ob::CompoundStateSpace>()
                      ->getSubspace(0)
                      ->as<ob::RealVectorStateSpace>()
                      ->getBounds();
  for (int i = 0; i < 3; ++i) {
    lo_[i] = b.low[static_cast<std::size_t>(i)];
    hi_[i] = b.high[static_cast<std::size_t>(i)];
  }
}

template <class PoseAt>
bool QueryMotionValidator::supported_along(const PoseAt& pose_at, double length,
                                           double& last_free) const {
  // The floor under a ground vehicle all along, every resolution(): a step count known first.
  const double steps = std::ceil(length / query_.resolution());
  const auto n = static_cast<std::uint64_t>(std::clamp(steps, 1.0, 1e9));
  for (std::uint64_t k = 0; k <= n; ++k) {
    const double t = static_cast<double>(k) / static_cast<double>(n);
    counters_.checks.fetch_add(1, std::memory_order_relaxed);
    if (!query_.supported(pose_at(t))) {
      last_free = k == 0 ? 0.0 : static_cast<double>(k - 1) / static_cast<double>(n);
      return false;
    }
  }
  return true;
}

bool QueryMotionValidator::straight_cover(const ob::State* s1, const ob::State* s2,
                                          std::pair<ob::State*, double>& last_valid) const {
  const YawPose a = from_state(kind_, s1), b = from_state(kind_, s2);
  const Eigen::Vector3d d = b.position - a.position;
  // Outside the bounds or the corridor counts as blocked.
  const auto clearance_at = [&](const YawPose& p) {
    if (!((p.position.array() >= lo_.array()).all() && (p.position.array() <= hi_.array()).all()) ||
        !checker_.in_region(p))
      return detail::kBlocked;
    return query_.clearance(p);
  };
  const auto pose_at = [&](double t) { return YawPose{a.position + t * d, a.yaw}; };
  const auto at = [&](double t) { return clearance_at(pose_at(t)); };
  // A piece the balls cannot cover: the shape itself at its end (its start is the end of the
  // piece before it, or s1). Spheres too: the field's one-look-up bound is up to a voxel short
  // of the distance, and would close passages less than about two voxels wider than the vehicle.
  std::uint64_t pieces = 0;
  const auto piece_free = [&](double, double tb) {
    ++pieces;
    return checker_.valid_pose(pose_at(tb));
  };
  const detail::CoverResult r =
      detail::cover(at, d.norm(), clearance_at(a), query_.resolution(), true, piece_free);
  counters_.checks.fetch_add(r.evaluations + pieces + 1, std::memory_order_relaxed);
  double last_free = r.last_free_t;
  bool free = r.free;
  if (free && query_.on_ground()) free = supported_along(pose_at, d.norm(), last_free);
  if (free) {
    ++valid_;
    return true;
  }
  if (last_valid.first != nullptr)
    si_->getStateSpace()->interpolate(s1, s2, last_free, last_valid.first);
  last_valid.second = last_free;
  ++invalid_;
  return false;
}

namespace {
/// The points of one motion along the space's own interpolation. A Dubins path is computed once
/// per motion (as OMPL's DubinsMotionValidator does), not once per point.
class MotionPoints {
 public:
  MotionPoints(const ob::SpaceInformation& si, SpaceKind kind, const ob::State* s1,
               const ob::State* s2)
      : space_(*si.getStateSpace()), s1_(s1), s2_(s2) {
    if (kind == SpaceKind::PositionYaw) {
      const auto* a = s1->as<ob::CompoundState>()->as<ob::RealVectorStateSpace::StateType>(0);
      const auto* b = s2->as<ob::CompoundState>()->as<ob::RealVectorStateSpace::StateType>(0);
      const double dx = b->values[0] - a->values[0], dy = b->values[1] - a->values[1],
                   dz = b->values[2] - a->values[2];
      length_ = std::sqrt(dx * dx + dy * dy + dz * dz);
      return;
    }
    dubins_ = space_.as<ob::CompoundStateSpace>()->getSubspace(0)->as<DubinsSpace>();
    path_ = dubins_->shortest(planar(s1), planar(s2));
    const double flat = dubins_->turn_radius() * path_.length();
    const double dz = altitude(s2) - altitude(s1);
    length_ = std::sqrt(flat * flat + dz * dz);
  }
  /// Euclidean length bound of the motion's curve (m).
  double length() const { return length_; }
  void at(double t, ob::State* out) const {
    if (dubins_ == nullptr || t <= 0.0 || t >= 1.0) {
      space_.interpolate(s1_, s2_, t, out);
      return;
    }
    dubins_->follow(planar(s1_), path_, t, out->as<ob::CompoundState>()->components[0]);
    out->as<ob::CompoundState>()->as<ob::RealVectorStateSpace::StateType>(1)->values[0] =
        altitude(s1_) + t * (altitude(s2_) - altitude(s1_));
  }

 private:
  static const ob::State* planar(const ob::State* s) {
    return s->as<ob::CompoundState>()->components[0];
  }
  static double altitude(const ob::State* s) {
    return s->as<ob::CompoundState>()->as<ob::RealVectorStateSpace::StateType>(1)->values[0];
  }
  const ob::StateSpace& space_;
  const ob::State* s1_;
  const ob::State* s2_;
  const DubinsSpace* dubins_ = nullptr;
  ob::DubinsStateSpace::DubinsPath path_;
  double length_ = 0.0;
};
}  // namespace

bool QueryMotionValidator::checkMotion(const ob::State* s1, const ob::State* s2) const {
  if (query_.motion_checking() == MotionChecking::Sampled) return sampled(s1, s2, nullptr);
  std::pair<ob::State*, double> ignored{nullptr, 0.0};
  return checkMotion(s1, s2, ignored);
}

bool QueryMotionValidator::checkMotion(const ob::State* s1, const ob::State* s2,
                                       std::pair<ob::State*, double>& last_valid) const {
  if (query_.motion_checking() == MotionChecking::Sampled) return sampled(s1, s2, &last_valid);
  if (kind_ == SpaceKind::PositionYaw) return straight_cover(s1, s2, last_valid);
  const MotionPoints motion(*si_, kind_, s1, s2);
  ob::State* probe = si_->allocState();
  // Outside the bounds or the corridor counts as blocked.
  const auto clearance_of = [&](const ob::State* s) {
    const YawPose p = from_state(kind_, s);
    if (!si_->satisfiesBounds(s) || !checker_.in_region(p)) return detail::kBlocked;
    return query_.clearance(p);
  };
  const auto at = [&](double t) {
    motion.at(t, probe);
    return clearance_of(probe);
  };
  const auto pose_at = [&](double t) {
    motion.at(t, probe);
    return from_state(kind_, probe);
  };
  std::uint64_t pieces = 0;
  const auto piece_free = [&](double, double tb) {
    ++pieces;
    motion.at(tb, probe);
    return si_->satisfiesBounds(probe) && checker_.valid_pose(from_state(kind_, probe));
  };
  const detail::CoverResult r =
      detail::cover(at, motion.length(), clearance_of(s1), query_.resolution(), true, piece_free);
  counters_.checks.fetch_add(r.evaluations + pieces + 1, std::memory_order_relaxed);
  double last_free = r.last_free_t;
  bool free = r.free;
  if (free && query_.on_ground()) free = supported_along(pose_at, motion.length(), last_free);
  si_->freeState(probe);
  if (free) {
    ++valid_;
    return true;
  }
  if (last_valid.first != nullptr) motion.at(last_free, last_valid.first);
  last_valid.second = last_free;
  ++invalid_;
  return false;
}

bool QueryMotionValidator::sampled(const ob::State* s1, const ob::State* s2,
                                   std::pair<ob::State*, double>* last_valid) const {
  const MotionPoints motion(*si_, kind_, s1, s2);
  const double steps = std::ceil(motion.length() / query_.resolution());
  const auto n = static_cast<std::uint64_t>(std::clamp(steps, 1.0, 1e9));
  const double dn = static_cast<double>(n);
  ob::State* probe = si_->allocState();
  bool ok = true;
  if (last_valid == nullptr) {
    // OMPL's DiscreteMotionValidator order: the end, then the middles, breadth first.
    ok = checker_.isValid(s2);
    std::queue<std::pair<std::uint64_t, std::uint64_t>> pending;
    if (ok && n >= 2) pending.emplace(1, n - 1);
    while (ok && !pending.empty()) {
      const auto [lo, hi] = pending.front();
      pending.pop();
      const std::uint64_t mid = (lo + hi) / 2;
      motion.at(static_cast<double>(mid) / dn, probe);
      ok = checker_.isValid(probe);
      if (lo < mid) pending.emplace(lo, mid - 1);
      if (hi > mid) pending.emplace(mid + 1, hi);
    }
  } else {
    // In order from s1, to know how far the motion is free.
    for (std::uint64_t k = 1; k <= n && ok; ++k) {
      if (k == n) {
        ok = checker_.isValid(s2);
      } else {
        motion.at(static_cast<double>(k) / dn, probe);
        ok = checker_.isValid(probe);
      }
      if (!ok) {
        last_valid->second = static_cast<double>(k - 1) / dn;
        if (last_valid->first != nullptr) motion.at(last_valid->second, last_valid->first);
      }
    }
  }
  si_->freeState(probe);
  if (ok) {
    ++valid_;
  } else {
    ++invalid_;
  }
  return ok;
}

ob::OptimizationObjectivePtr make_objective(const ob::SpaceInformationPtr& si, Objective objective,
                                            double clearance_weight) {
  auto length = std::make_shared<LengthObjective>(si);
  if (objective == Objective::Length) return length;
  auto multi = std::make_shared<ob::MultiOptimizationObjective>(si);
  multi->addObjective(length, 1.0);
  multi->addObjective(std::make_shared<ClearanceIntegralObjective>(si), clearance_weight);
  multi->lock();
  return multi;
}

Path to_poses(const ompl::geometric::PathGeometric& path, SpaceKind kind, double max_step) {
  Path out;
  const auto& si = path.getSpaceInformation();
  if (path.getStateCount() == 0) return out;
  out.push_back(from_state(kind, path.getState(0)));
  ob::State* tmp = si->allocState();
  for (std::size_t i = 1; i < path.getStateCount(); ++i) {
    const ob::State* a = path.getState(i - 1);
    const ob::State* b = path.getState(i);
    std::size_t n = 1;
    if (kind == SpaceKind::DubinsAltitude) {
      n = std::max<std::size_t>(1,
                                static_cast<std::size_t>(std::ceil(si->distance(a, b) / max_step)));
    }
    for (std::size_t k = 1; k < n; ++k) {
      si->getStateSpace()->interpolate(a, b, static_cast<double>(k) / static_cast<double>(n), tmp);
      out.push_back(from_state(kind, tmp));
    }
    out.push_back(from_state(kind, b));
  }
  si->freeState(tmp);
  return out;
}

}  // namespace manobra::planning::detail
