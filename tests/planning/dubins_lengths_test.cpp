// The curve space's Dubins lengths against two references: OMPL's own
// DubinsStateSpace::distance on seeded pose pairs (general ones, pairs along a path the space
// itself interpolates, nearly aligned ones), and a search of its own for the shortest path,
// over the first arc of every three-segment path of bounded curvature, on a few hundred pairs.
// Every word the space offers must also end on the goal pose.
#include <gtest/gtest.h>
#include <ompl/base/ScopedState.h>

#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <numbers>
#include <random>
#include <vector>

#include "detail/dubins_space.h"

namespace manobra::planning {
namespace {

namespace ob = ompl::base;
using Path = ob::DubinsStateSpace::DubinsPath;

constexpr double kTwoPi = 2.0 * std::numbers::pi;

struct Pose2 {
  double x, y, th;
};

struct PosePair {
  double rho;
  Pose2 a, b;
};

double wrap(double x) {
  const double m = x - kTwoPi * std::floor(x / kTwoPi);
  return m >= kTwoPi ? 0.0 : m;
}

void set(ob::State* s, const Pose2& p) {
  auto* se2 = s->as<ob::SE2StateSpace::StateType>();
  se2->setXY(p.x, p.y);
  se2->setYaw(std::remainder(p.th, kTwoPi));
}

Pose2 get(const ob::State* s) {
  const auto* se2 = s->as<ob::SE2StateSpace::StateType>();
  return {se2->getX(), se2->getY(), se2->getYaw()};
}

/// The two spaces side by side: manobra's and OMPL 1.5.2's, the same turn radius.
struct Spaces {
  explicit Spaces(double rho)
      : own(rho), ompl(rho, false), a(own.allocState()), b(own.allocState()) {}
  ~Spaces() {
    own.freeState(a);
    own.freeState(b);
  }
  Spaces(const Spaces&) = delete;
  Spaces& operator=(const Spaces&) = delete;
  void load(const PosePair& p) {
    set(a, p.a);
    set(b, p.b);
  }
  detail::DubinsSpace own;
  ob::DubinsStateSpace ompl;
  ob::State* a;
  ob::State* b;
};

/// Whether OMPL 1.5.2 could round an arc of these poses' words to none and then assert that
/// the word misses the goal: some word keeps a first or last arc within 1e-6 rad below a full
/// turn (OMPL rounds from 5e-7). Arcs this space rounds to none end within 1e-7 radii of the
/// goal without the turn, so OMPL's rounding of them passes its asserts.
bool ompl_may_abort(const detail::DubinsSpace& space, const ob::State* a, const ob::State* b) {
  for (const Path& w : space.words(a, b)) {
    if (w.length() == std::numeric_limits<double>::max()) continue;
    for (const double x : {w.length_[0], w.length_[2]}) {
      if (x > kTwoPi - 1e-6) return true;
    }
  }
  return false;
}

/// How near a word ends to its goal (m) for a word `len` radii long: 1e-7 turn radii, the
/// space's own tolerance (where circles touch, the closed forms round to ~1e-8), and rounding.
double near(double rho, double len) {
  return rho * (1e-7 + 1e-9 * (1.0 + len));
}

/// Every word that exists ends on the goal pose when followed.
void expect_every_word_reaches(const Spaces& s, double rho) {
  const Pose2 goal = get(s.b);
  ob::State* end = s.own.allocState();
  for (const Path& w : s.own.words(s.a, s.b)) {
    if (w.length() == std::numeric_limits<double>::max()) continue;
    s.own.follow(s.a, w, 1.0, end);
    const Pose2 e = get(end);
    const double tol = near(rho, w.length());
    EXPECT_NEAR(e.x, goal.x, tol) << "word " << w.type_[0] << w.type_[1] << w.type_[2];
    EXPECT_NEAR(e.y, goal.y, tol);
    EXPECT_NEAR(std::remainder(e.th - goal.th, kTwoPi), 0.0, near(1.0, 0.0));
  }
  s.own.freeState(end);
}

/// The index (OMPL's order) of the word `path` is.
int word_index(const Path& path) {
  for (int i = 0; i < 6; ++i) {
    if (path.type_ == ob::DubinsStateSpace::dubinsPathType[i]) return i;
  }
  return -1;
}

Pose2 random_pose(std::mt19937_64& gen, double half) {
  std::uniform_real_distribution<double> u(-half, half), yaw(-std::numbers::pi, std::numbers::pi);
  return {u(gen), u(gen), yaw(gen)};
}

TEST(DubinsLengths, SameAsOmplOnSeededPairs) {
  std::mt19937_64 gen(2026);
  std::array<int, 6> wins{};
  int compared = 0, skipped = 0;
  for (const double rho : {0.5, 1.0, 3.0}) {
    Spaces s(rho);
    for (int i = 0; i < 4000; ++i) {
      // Most within 4 turn radii, where the three-arc words win; some far apart.
      const double half = (i % 4 == 0 ? 20.0 : 3.0) * rho;
      s.load({rho, random_pose(gen, half), random_pose(gen, half)});
      if (ompl_may_abort(s.own, s.a, s.b)) {
        ++skipped;
        continue;
      }
      const double own = s.own.distance(s.a, s.b), ompl = s.ompl.distance(s.a, s.b);
      ASSERT_NEAR(own, ompl, 1e-9 * (1.0 + ompl))
          << "rho " << rho << " from " << get(s.a).x << ", " << get(s.a).y << ", " << get(s.a).th
          << " to " << get(s.b).x << ", " << get(s.b).y << ", " << get(s.b).th;
      ++wins.at(word_index(s.own.shortest(s.a, s.b)));
      ++compared;
      expect_every_word_reaches(s, rho);
      if (testing::Test::HasFailure()) return;
    }
  }
  EXPECT_GE(compared, 11'900);
  EXPECT_LE(skipped, 100);
  // Every word is the shortest for some of the pairs.
  for (int i = 0; i < 6; ++i) EXPECT_GE(wins[i], 200) << "word " << i;
}

// As the planners ask: from a state to one interpolated along the path to another, and from
// there on. The rest of a shortest path is the shortest from where it starts (a straight flown
// along its own heading is a straight, not a loop), and OMPL agrees.
TEST(DubinsLengths, RestOfAPathIsItsShortest) {
  std::mt19937_64 gen(17);
  std::uniform_real_distribution<double> frac(0.0, 1.0);
  int compared = 0;
  for (const double rho : {0.5, 1.0, 3.0}) {
    Spaces s(rho);
    ob::State* mid = s.own.allocState();
    for (int i = 0; i < 1500; ++i) {
      const double half = (i % 2 == 0 ? 10.0 : 3.0) * rho;
      s.load({rho, random_pose(gen, half), random_pose(gen, half)});
      const double whole = s.own.distance(s.a, s.b);
      const double f = frac(gen);
      s.own.interpolate(s.a, s.b, f, mid);
      const Pose2 m = get(mid), a = get(s.a), b = get(s.b);
      const std::array<PosePair, 2> parts{PosePair{rho, a, m}, PosePair{rho, m, b}};
      const std::array<double, 2> shares{f, 1.0 - f};
      for (int k = 0; k < 2; ++k) {
        s.load(parts[k]);
        const double part = s.own.distance(s.a, s.b);
        ASSERT_LE(part, shares[k] * whole + near(rho, whole))
            << "rho " << rho << " pair " << i << " part " << k << " fraction " << f;
        if (!ompl_may_abort(s.own, s.a, s.b)) {
          ASSERT_NEAR(part, s.ompl.distance(s.a, s.b), near(rho, whole));
          ++compared;
        }
      }
    }
    s.own.freeState(mid);
  }
  EXPECT_GE(compared, 8'000);
}

// Poses nearly on one line along their headings, at most three turn radii apart: OMPL rounds
// arcs up to 5e-7 rad away, which moves its word's end by less than its 2e-6 assert allows.
// Its length is then the chord, and this space's within 1e-6 radii of it.
TEST(DubinsLengths, NearlyAlignedPosesAreAStraight) {
  std::mt19937_64 gen(5);
  std::uniform_real_distribution<double> len(0.0, 3.0), tiny(-1e-7, 1e-7),
      yaw(-std::numbers::pi, std::numbers::pi), pos(-20.0, 20.0);
  for (const double rho : {0.5, 1.0, 3.0}) {
    Spaces s(rho);
    for (int i = 0; i < 2000; ++i) {
      const Pose2 a{pos(gen), pos(gen), yaw(gen)};
      const double l = len(gen) * rho;
      // Half exactly along the heading (rounding error only), half a little off it.
      const double off = i % 2 == 0 ? 0.0 : tiny(gen), turn = i % 2 == 0 ? 0.0 : tiny(gen);
      const Pose2 b{a.x + l * std::cos(a.th + off), a.y + l * std::sin(a.th + off), a.th + turn};
      s.load({rho, a, b});
      const double own = s.own.distance(s.a, s.b), ompl = s.ompl.distance(s.a, s.b);
      ASSERT_NEAR(own, ompl, 1e-6 * rho) << "rho " << rho << " pair " << i << " length " << l;
      ASSERT_NEAR(own, l, 1e-6 * rho);
      expect_every_word_reaches(s, rho);
      if (testing::Test::HasFailure()) return;
    }
  }
}

// The shortest path by search, not by the closed forms. A shortest path of bounded curvature is
// an arc, a straight and an arc, or three arcs (Dubins, 1957). For each such sequence, the
// first arc a is sampled round its circle and the end condition is solved for a by bisection:
// after arc a, the straight must be tangent to the goal's circle (ahead, not behind), or the
// middle circle must touch the goal's circle. Every path found is flown to check it ends on
// the goal pose.
struct Vec {
  double x, y;
};

/// Centre of the turning circle on side `s` (+1 left, −1 right) of pose `p`.
Vec centre(const Pose2& p, int s, double r) {
  return {p.x - s * r * std::sin(p.th), p.y + s * r * std::cos(p.th)};
}

/// Pose after turning by `a` ≥ 0 on side `s`.
Pose2 turn(const Pose2& p, int s, double a, double r) {
  const Vec c = centre(p, s, r);
  const double th = p.th + s * a;
  return {c.x + s * r * std::sin(th), c.y - s * r * std::cos(th), th};
}

class ShortestSearch {
 public:
  ShortestSearch(const Pose2& a, const Pose2& b, double r) : a_(a), b_(b), r_(r) {}

  double shortest() {
    for (const int s1 : {1, -1}) {
      for (const int s3 : {1, -1}) search(s1, s3, false);
      search(s1, s1, true);
    }
    return best_;
  }

 private:
  /// The end condition after a first arc `a`, zero where a path exists; its length through `len`.
  double condition(int s1, int s3, bool three_arcs, double a, double* len) const {
    const Pose2 p1 = turn(a_, s1, a, r_);
    const Vec c3 = centre(b_, s3, r_);
    if (three_arcs) {
      const Vec m = centre(p1, -s1, r_);
      const double dx = c3.x - m.x, dy = c3.y - m.y;
      if (len != nullptr) {
        // Where the circles touch, heading along the middle circle (turning to side −s1).
        const Pose2 p2{0.5 * (m.x + c3.x), 0.5 * (m.y + c3.y), std::atan2(-s1 * dx, s1 * dy)};
        const double b = wrap(-s1 * (p2.th - p1.th)), c = wrap(s1 * (b_.th - p2.th));
        *len = fly_three(p1, s1, b, c) ? r_ * (a + b + c) : INFINITY;
      }
      return dx * dx + dy * dy - 4.0 * r_ * r_;
    }
    const double ux = std::cos(p1.th), uy = std::sin(p1.th);
    // Where the straight meets the goal's circle: the pose there heads along the straight.
    const Vec t{c3.x + s3 * r_ * uy, c3.y - s3 * r_ * ux};
    const double ex = t.x - p1.x, ey = t.y - p1.y;
    if (len != nullptr) {
      const double b = ux * ex + uy * ey, c = wrap(s3 * (b_.th - p1.th));
      const Pose2 end = turn({t.x, t.y, p1.th}, s3, c, r_);
      *len = b >= -1e-9 * r_ && reaches(end) ? r_ * a + std::max(b, 0.0) + r_ * c : INFINITY;
    }
    return ux * ey - uy * ex;
  }

  bool fly_three(const Pose2& p1, int s1, double b, double c) const {
    return reaches(turn(turn(p1, -s1, b, r_), s1, c, r_));
  }

  bool reaches(const Pose2& e) const {
    return std::hypot(e.x - b_.x, e.y - b_.y) < 1e-6 * r_ &&
           std::abs(std::remainder(e.th - b_.th, kTwoPi)) < 1e-6;
  }

  void search(int s1, int s3, bool three_arcs) {
    constexpr int kSamples = 4096;
    double a0 = 0.0, f0 = condition(s1, s3, three_arcs, 0.0, nullptr);
    for (int i = 1; i <= kSamples; ++i) {
      const double a1 = kTwoPi * i / kSamples;
      const double f1 = condition(s1, s3, three_arcs, a1, nullptr);
      if ((f0 <= 0.0) != (f1 <= 0.0) || f0 == 0.0) {
        double lo = a0, hi = a1, flo = f0;
        for (int k = 0; k < 80; ++k) {
          const double mid = 0.5 * (lo + hi), fm = condition(s1, s3, three_arcs, mid, nullptr);
          if ((fm <= 0.0) == (flo <= 0.0)) {
            lo = mid, flo = fm;
          } else {
            hi = mid;
          }
        }
        double len = INFINITY;
        condition(s1, s3, three_arcs, 0.5 * (lo + hi), &len);
        best_ = std::min(best_, len);
      }
      a0 = a1, f0 = f1;
    }
  }

  Pose2 a_, b_;
  double r_;
  double best_ = INFINITY;
};

TEST(DubinsLengths, SameAsASearchForTheShortestPath) {
  std::mt19937_64 gen(99);
  int found = 0;
  for (const double rho : {0.5, 1.0, 3.0}) {
    Spaces s(rho);
    for (int i = 0; i < 100; ++i) {
      const double half = (i % 4 == 0 ? 10.0 : 2.5) * rho;
      const PosePair p{rho, random_pose(gen, half), random_pose(gen, half)};
      s.load(p);
      const double own = s.own.distance(s.a, s.b);
      const double searched = ShortestSearch(get(s.a), get(s.b), rho).shortest();
      // The search's paths are real paths: none is shorter than the shortest.
      EXPECT_LE(own, searched + 1e-7 * rho) << "rho " << rho << " pair " << i;
      if (std::abs(own - searched) < 1e-7 * rho) ++found;
    }
  }
  // And the search finds the shortest (it can miss a root where its condition only touches 0).
  EXPECT_GE(found, 297);
}

}  // namespace
}  // namespace manobra::planning
