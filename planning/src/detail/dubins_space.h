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
// This space computes the words itself, with OMPL's formulas and path types (the long middle
// arc of the three-arc words included), but keeps every arc exact: a first or last arc just
// below a full turn becomes no turn only when the word still ends on the goal without it (the
// full turn was rounding error, as where a straight is flown along its own heading), so the
// chosen word always ends on the goal pose, to 1e-7 turn radii. A real near-full turn that
// OMPL rounds to none stays a full turn; the shortest word is then another one, a short arc the
// other way. The lengths are OMPL's: the same doubles where OMPL rounds nothing away, and within
// 1e-6 turn radii where it does (tests/planning/dubins_lengths_test.cpp compares them, and with
// a search of its own for the shortest path). Interpolation follows the path as OMPL's
// DubinsPath following does.
#pragma once

#include <ompl/base/spaces/DubinsStateSpace.h>

#include <array>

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
  /// The six words from → to (OMPL's order: LSL, RSR, RSL, LSR, RLR, LRL), lengths in turn
  /// radii; a word that does not exist has the largest double as its length.
  std::array<DubinsPath, 6> words(const ompl::base::State* from, const ompl::base::State* to) const;
  /// The shortest path from → to, lengths in turn radii (as OMPL's dubins(), which aborts).
  DubinsPath shortest(const ompl::base::State* from, const ompl::base::State* to) const;
  /// The pose a fraction `t` along `path` from `from` (t = 1: where the path ends).
  void follow(const ompl::base::State* from, const DubinsPath& path, double t,
              ompl::base::State* out) const {
    ompl::base::DubinsStateSpace::interpolate(from, path, t, out);
  }
};

/// The six words for a distance `d` (turn radii) and headings `alpha`, `beta` in [0, 2π)
/// measured from the line joining the two poses.
std::array<ompl::base::DubinsStateSpace::DubinsPath, 6> dubins_words(double d, double alpha,
                                                                     double beta);

}  // namespace manobra::planning::detail
