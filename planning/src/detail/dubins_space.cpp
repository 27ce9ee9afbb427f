// The six Dubins words (Shkel and Lumelsky's closed forms, as OMPL writes them) with every arc
// kept exact, so that the shortest word always ends on the goal pose.
#include "detail/dubins_space.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace manobra::planning::detail {
namespace {

namespace ob = ompl::base;
using Path = ob::DubinsStateSpace::DubinsPath;

constexpr double kTwoPi = 2.0 * std::numbers::pi;
/// Poses closer than this (turn radii, and radians) are the same pose: a straight of length d.
constexpr double kSamePose = 1e-6;

/// x in [0, 2π). Unlike OMPL 1.5.2, nothing near a full turn is rounded to zero: such an arc
/// stays a full turn (its word is then long and another word is shorter).
double mod2pi(double x) {
  const double m = x - kTwoPi * std::floor(x / kTwoPi);
  return m >= kTwoPi || m < 0.0 ? 0.0 : m;  // only when x is a rounding error away from 0
}

const ob::DubinsStateSpace::DubinsPathSegmentType* word(int i) {
  return ob::DubinsStateSpace::dubinsPathType[i];
}

struct Trig {
  double ca, sa, cb, sb;
};

// Left-straight-left: the circles' centres are always apart by sqrt(tmp) ≥ 0 (rounding aside).
Path lsl(double d, double alpha, double beta, const Trig& g) {
  const double tmp = 2.0 + d * d - 2.0 * (g.ca * g.cb + g.sa * g.sb - d * (g.sa - g.sb));
  const double theta = std::atan2(g.cb - g.ca, d + g.sa - g.sb);
  return Path(word(0), mod2pi(theta - alpha), std::sqrt(std::max(tmp, 0.0)), mod2pi(beta - theta));
}

Path rsr(double d, double alpha, double beta, const Trig& g) {
  const double tmp = 2.0 + d * d - 2.0 * (g.ca * g.cb + g.sa * g.sb - d * (g.sb - g.sa));
  const double theta = std::atan2(g.ca - g.cb, d - g.sa + g.sb);
  return Path(word(1), mod2pi(alpha - theta), std::sqrt(std::max(tmp, 0.0)), mod2pi(theta - beta));
}

// The crossing words exist only when the circles do not overlap (tmp ≥ 0).
Path rsl(double d, double alpha, double beta, const Trig& g) {
  const double tmp = d * d - 2.0 + 2.0 * (g.ca * g.cb + g.sa * g.sb - d * (g.sa + g.sb));
  if (!(tmp >= 0.0)) return Path();
  const double p = std::sqrt(tmp);
  const double theta = std::atan2(g.ca + g.cb, d - g.sa - g.sb) - std::atan2(2.0, p);
  return Path(word(2), mod2pi(alpha - theta), p, mod2pi(beta - theta));
}

Path lsr(double d, double alpha, double beta, const Trig& g) {
  const double tmp = -2.0 + d * d + 2.0 * (g.ca * g.cb + g.sa * g.sb + d * (g.sa + g.sb));
  if (!(tmp >= 0.0)) return Path();
  const double p = std::sqrt(tmp);
  const double theta = std::atan2(-g.ca - g.cb, d + g.sa + g.sb) - std::atan2(-2.0, p);
  return Path(word(3), mod2pi(theta - alpha), p, mod2pi(theta - beta));
}

// The three-arc words exist when the middle circle can touch both (|tmp| ≤ 1).
Path rlr(double d, double alpha, double beta, const Trig& g) {
  const double tmp = 0.125 * (6.0 - d * d + 2.0 * (g.ca * g.cb + g.sa * g.sb + d * (g.sa - g.sb)));
  if (!(std::abs(tmp) <= 1.0)) return Path();
  const double p = std::acos(tmp);
  const double theta = std::atan2(g.ca - g.cb, d - g.sa + g.sb);
  const double t = mod2pi(alpha - theta + 0.5 * p);
  return Path(word(4), t, p, mod2pi(alpha - beta - t + p));
}

Path lrl(double d, double alpha, double beta, const Trig& g) {
  const double tmp = 0.125 * (6.0 - d * d + 2.0 * (g.ca * g.cb + g.sa * g.sb - d * (g.sa - g.sb)));
  if (!(std::abs(tmp) <= 1.0)) return Path();
  const double p = std::acos(tmp);
  const double theta = std::atan2(g.cb - g.ca, d + g.sa - g.sb);
  const double t = mod2pi(theta - alpha + 0.5 * p);
  return Path(word(5), t, p, mod2pi(beta - alpha - t + p));
}

Path shortest_word(double d, double alpha, double beta) {
  const double turn = std::abs(alpha - beta);
  if (d < kSamePose && std::min(turn, kTwoPi - turn) < kSamePose) return Path(word(0), 0.0, d, 0.0);
  const Trig g{std::cos(alpha), std::sin(alpha), std::cos(beta), std::sin(beta)};
  Path best = lsl(d, alpha, beta, g);
  for (const Path& p : {rsr(d, alpha, beta, g), rsl(d, alpha, beta, g), lsr(d, alpha, beta, g),
                        rlr(d, alpha, beta, g), lrl(d, alpha, beta, g)}) {
    if (p.length() < best.length()) best = p;
  }
  return best;
}

}  // namespace

Path DubinsSpace::shortest(const ob::State* from, const ob::State* to) const {
  const auto* a = from->as<StateType>();
  const auto* b = to->as<StateType>();
  const double dx = b->getX() - a->getX(), dy = b->getY() - a->getY();
  const double d = std::sqrt(dx * dx + dy * dy) / rho_;
  const double th = std::atan2(dy, dx);
  return shortest_word(d, mod2pi(a->getYaw() - th), mod2pi(b->getYaw() - th));
}

double DubinsSpace::distance(const ob::State* a, const ob::State* b) const {
  return rho_ * shortest(a, b).length();
}

void DubinsSpace::interpolate(const ob::State* from, const ob::State* to, double t,
                              ob::State* out) const {
  bool first = true;
  DubinsPath path;
  interpolate(from, to, t, first, path, out);
}

void DubinsSpace::interpolate(const ob::State* from, const ob::State* to, double t, bool& first,
                              DubinsPath& path, ob::State* out) const {
  if (first) {
    if (t >= 1.0) {
      if (to != out) copyState(out, to);
      return;
    }
    if (t <= 0.0) {
      if (from != out) copyState(out, from);
      return;
    }
    path = shortest(from, to);
    first = false;
  }
  if (from != out) {
    follow(from, path, t, out);
    return;
  }
  // OMPL's path following writes the result before it has read all of `from`.
  ob::State* copy = allocState();
  copyState(copy, from);
  follow(copy, path, t, out);
  freeState(copy);
}

}  // namespace manobra::planning::detail
