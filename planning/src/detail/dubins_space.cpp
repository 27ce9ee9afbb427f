// The six Dubins words (Shkel and Lumelsky's closed forms, as OMPL 1.5.2 writes them) with every
// arc kept exact but for rounding error, so that the shortest word always ends on the goal pose.
#include "detail/dubins_space.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>

namespace manobra::planning::detail {
namespace {

namespace ob = ompl::base;
using Path = ob::DubinsStateSpace::DubinsPath;

constexpr double kTwoPi = 2.0 * std::numbers::pi;
/// Poses closer than this (turn radii, and radians) are the same pose: a straight of length d.
constexpr double kSamePose = 1e-6;
/// An arc this close below a full turn may be no turn at all, off by rounding error: the
/// closed forms round to ~1e-15, but where two circles touch (a tangent of length ~0, or two
/// circles that coincide) the error grows to ~1e-8. OMPL 1.5.2 rounds every arc within 5e-7
/// below a full turn to none, which leaves its word off the goal when the turn was real.
constexpr double kNearFull = 1e-6;
/// A word that ends this close to the goal (turn radii, plus radians of heading) ends on it.
constexpr double kOnGoal = 1e-7;
/// The crossing words' squared tangent length, below zero by rounding only: a tangent of none.
constexpr double kTangentNoise = 1e-10;

/// x in [0, 2π).
double wrap(double x) {
  const double m = x - kTwoPi * std::floor(x / kTwoPi);
  return m >= kTwoPi || m < 0.0 ? 0.0 : m;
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
  return Path(word(0), wrap(theta - alpha), std::sqrt(std::max(tmp, 0.0)), wrap(beta - theta));
}

Path rsr(double d, double alpha, double beta, const Trig& g) {
  const double tmp = 2.0 + d * d - 2.0 * (g.ca * g.cb + g.sa * g.sb - d * (g.sb - g.sa));
  const double theta = std::atan2(g.ca - g.cb, d - g.sa + g.sb);
  return Path(word(1), wrap(alpha - theta), std::sqrt(std::max(tmp, 0.0)), wrap(theta - beta));
}

// The crossing words exist only when the circles do not overlap (tmp ≥ 0).
Path rsl(double d, double alpha, double beta, const Trig& g) {
  const double tmp = d * d - 2.0 + 2.0 * (g.ca * g.cb + g.sa * g.sb - d * (g.sa + g.sb));
  if (!(tmp >= -kTangentNoise)) return Path();
  const double p = std::sqrt(std::max(tmp, 0.0));
  const double theta = std::atan2(g.ca + g.cb, d - g.sa - g.sb) - std::atan2(2.0, p);
  return Path(word(2), wrap(alpha - theta), p, wrap(beta - theta));
}

Path lsr(double d, double alpha, double beta, const Trig& g) {
  const double tmp = -2.0 + d * d + 2.0 * (g.ca * g.cb + g.sa * g.sb + d * (g.sa + g.sb));
  if (!(tmp >= -kTangentNoise)) return Path();
  const double p = std::sqrt(std::max(tmp, 0.0));
  const double theta = std::atan2(-g.ca - g.cb, d + g.sa + g.sb) - std::atan2(-2.0, p);
  return Path(word(3), wrap(theta - alpha), p, wrap(theta - beta));
}

// The three-arc words exist when the middle circle can touch both (|tmp| ≤ 1). Their middle
// arc is the long way round the middle circle, 2π − acos(tmp) (the short way, acos(tmp), does
// not join the two poses; OMPL has taken the long way since 2012).
Path rlr(double d, double alpha, double beta, const Trig& g) {
  const double tmp = 0.125 * (6.0 - d * d + 2.0 * (g.ca * g.cb + g.sa * g.sb + d * (g.sa - g.sb)));
  if (!(std::abs(tmp) <= 1.0)) return Path();
  const double p = kTwoPi - std::acos(tmp);
  const double theta = std::atan2(g.ca - g.cb, d - g.sa + g.sb);
  const double t = wrap(alpha - theta + 0.5 * p);
  return Path(word(4), t, p, wrap(alpha - beta - t + p));
}

Path lrl(double d, double alpha, double beta, const Trig& g) {
  const double tmp = 0.125 * (6.0 - d * d + 2.0 * (g.ca * g.cb + g.sa * g.sb - d * (g.sa - g.sb)));
  if (!(std::abs(tmp) <= 1.0)) return Path();
  const double p = kTwoPi - std::acos(tmp);
  const double theta = std::atan2(g.cb - g.ca, d + g.sa - g.sb);
  const double t = wrap(theta - alpha + 0.5 * p);
  return Path(word(5), t, p, wrap(beta - alpha - t + p));
}

/// How far `w`, flown from (0, 0, alpha) in turn radii, ends from the goal (d, 0, beta):
/// distance plus heading error.
double miss(const Path& w, double d, double alpha, double beta) {
  double x = 0.0, y = 0.0, phi = alpha;
  for (int i = 0; i < 3; ++i) {
    const double v = w.length_[i];
    switch (w.type_[i]) {
      case ob::DubinsStateSpace::DUBINS_LEFT:
        x += std::sin(phi + v) - std::sin(phi);
        y += std::cos(phi) - std::cos(phi + v);
        phi += v;
        break;
      case ob::DubinsStateSpace::DUBINS_RIGHT:
        x += std::sin(phi) - std::sin(phi - v);
        y += std::cos(phi - v) - std::cos(phi);
        phi -= v;
        break;
      case ob::DubinsStateSpace::DUBINS_STRAIGHT:
        x += v * std::cos(phi);
        y += v * std::sin(phi);
        break;
    }
  }
  return std::hypot(x - d, y) + std::abs(std::remainder(phi - beta, kTwoPi));
}

/// A first or last arc just below a full turn is no turn when the word still ends on the goal
/// without it (or nearer): the full turn was rounding error. A real near-full turn stays (its
/// word ends on the goal only with it; another word is then the shortest).
Path settle(Path w, double d, double alpha, double beta) {
  if (w.length() == Path().length()) return w;
  for (const int i : {0, 2}) {
    if (kTwoPi - w.length_[i] >= kNearFull) continue;
    Path none = w;
    none.length_[i] = 0.0;
    if (miss(none, d, alpha, beta) <= std::max(kOnGoal, miss(w, d, alpha, beta))) w = none;
  }
  return w;
}

}  // namespace

std::array<Path, 6> dubins_words(double d, double alpha, double beta) {
  const Trig g{std::cos(alpha), std::sin(alpha), std::cos(beta), std::sin(beta)};
  std::array<Path, 6> all{lsl(d, alpha, beta, g), rsr(d, alpha, beta, g), rsl(d, alpha, beta, g),
                          lsr(d, alpha, beta, g), rlr(d, alpha, beta, g), lrl(d, alpha, beta, g)};
  for (Path& w : all) w = settle(w, d, alpha, beta);
  return all;
}

std::array<Path, 6> DubinsSpace::words(const ob::State* from, const ob::State* to) const {
  const auto* a = from->as<StateType>();
  const auto* b = to->as<StateType>();
  const double dx = b->getX() - a->getX(), dy = b->getY() - a->getY();
  const double th = std::atan2(dy, dx);
  return dubins_words(std::sqrt(dx * dx + dy * dy) / rho_, wrap(a->getYaw() - th),
                      wrap(b->getYaw() - th));
}

Path DubinsSpace::shortest(const ob::State* from, const ob::State* to) const {
  const auto* a = from->as<StateType>();
  const auto* b = to->as<StateType>();
  const double dx = b->getX() - a->getX(), dy = b->getY() - a->getY();
  const double d = std::sqrt(dx * dx + dy * dy) / rho_;
  const double turn = std::abs(wrap(a->getYaw() - b->getYaw()));
  if (d < kSamePose && std::min(turn, kTwoPi - turn) < kSamePose) return Path(word(0), 0.0, d, 0.0);
  const std::array<Path, 6> all = words(from, to);
  // The first of the shortest, in OMPL's order.
  return *std::min_element(all.begin(), all.end(),
                           [](const Path& x, const Path& y) { return x.length() < y.length(); });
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
