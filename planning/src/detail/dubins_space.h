// OMPL's Dubins space without OMPL 1.5.2's aborting asserts. Internal to planning/.
//
// OMPL 1.5.2 (Debian builds it with assertions on) computes each of the six Dubins words and
// asserts that the word really joins the two poses to within 2e-6. Its mod2pi rounds an arc
// within 5e-7 rad below a full turn to zero, so the word then ends slightly off: by
// p · δ, where δ (< 5e-7) is what was rounded away and p the straight part in turn radii. For
// nearly aligned poses (the heading within 5e-7 rad of the tangent) more than four radii apart,
// p · δ exceeds 2e-6 and the assert aborts the process (`dubinsLSL: Assertion fabs(p *
// sin(alpha + t) + ca - cb) < 2 * DUBINS_EPS`; the mirrored RSR has the same flaw). Planners
// compute Dubins distances by the hundred thousand, so such a pair ends a curve plan now and
// then, and the whole process with it.
//
// This space computes the words itself, with the same formulas and path types, but keeps every
// arc exact (no rounding of near-full turns: the shortest word is then another one, a short
// arc the other way), so the chosen word always ends on the goal pose. Distances and
// interpolation are otherwise OMPL's (same lengths, same DubinsPath following).
#pragma once

#include <ompl/base/spaces/DubinsStateSpace.h>

namespace manobra::planning::detail {

class DubinsSpace final : public ompl::base::DubinsStateSpace {
 public:
  explicit DubinsSpace(double turn_radius) : ompl::base::DubinsStateSpace(turn_radius, false) {}

  /// Length of the shortest Dubins path from `a` to `b` (m).
  double distance(const ompl::base::State* a, const ompl::base::State* b) const override;
  void interpolate(const ompl::base::State* from, const ompl::base::State* to, double t,
                   ompl::base::State* out) const override;
  void interpolate(const ompl::base::State* from, const ompl::base::State* to, double t,
                   bool& first, DubinsPath& path, ompl::base::State* out) const override;

  double turn_radius() const { return rho_; }
  /// The shortest path from → to, lengths in turn radii (as OMPL's dubins(), which aborts).
  DubinsPath shortest(const ompl::base::State* from, const ompl::base::State* to) const;
  /// The pose a fraction `t` along `path` from `from` (t = 1: where the path ends).
  void follow(const ompl::base::State* from, const DubinsPath& path, double t,
              ompl::base::State* out) const {
    ompl::base::DubinsStateSpace::interpolate(from, path, t, out);
  }
};

}  // namespace manobra::planning::detail
