// The curve space's Dubins distances and interpolation over the inputs that made OMPL 1.5.2's
// DubinsStateSpace abort (nearly aligned poses several turn radii apart), and a seeded sweep in
// the way the planners use the space: sampled states, extensions toward them, distances between
// all of them. Every shortest path must end on its goal pose and be no shorter than the chord.
#include <gtest/gtest.h>
#include <ompl/base/ScopedState.h>
#include <ompl/util/RandomNumbers.h>

#include <cmath>
#include <numbers>
#include <random>
#include <vector>

#include "detail/dubins_space.h"
#include "manobra/planning/ompl/ompl_space.h"

namespace manobra::planning {
namespace {

namespace ob = ompl::base;

struct PosePair {
  double rho;
  double x1, y1, yaw1, x2, y2, yaw2;
};

// Each of these aborted OMPL 1.5.2 (`dubinsLSL: Assertion fabs(p * sin(alpha + t) + ca - cb) < 2
// * DUBINS_EPS`): the heading lies within 5e-7 rad of the tangent and OMPL rounds a near-full
// turn to none.
const std::vector<PosePair> kAborted = {
    {3.0, -7.1296359224966182, -15.473036743474175, -2.3916740362788214, -26.04732887459199,
     -33.093803259247508, -2.3916741302072011},
    {3.0, 11.651578198799818, 16.709797875121779, 1.1083165930095538, 22.013295261737273,
     37.493857188406224, 1.1083159561082756},
    {3.0, 8.878847653307762, 14.017022193850032, -0.80273822186377608, 23.327371112190026,
     -0.94148117056447056, -0.80273946102935645},
    {3.0, -16.239717850035571, 2.6282122658129481, -1.8840607152905131, -21.474166888740967,
     -13.530928212772825, -1.8840614589635432},
    {3.0, 0.088246649115331088, -17.425305636411565, 1.0398460832879897, 13.584838460461402,
     5.5595565679095635, 1.0398451716479167},
    {3.0, 1.4166150298895319, -0.82699320642681595, -0.13088242922924065, 24.111714970546249,
     -3.8144676560664617, -0.1308830873411321},
    {3.0, -18.035849051123854, 13.443432172132454, 2.4608804866545557, -40.242527467036055,
     31.427302110208196, 2.4608725906701774},
    {3.0, -9.0805336501068616, -0.20633256894790009, -1.0763494124692732, -1.4787380426745749,
     -14.306885981348783, -1.076355192237588},
    {1.0, -10.833394381936072, -12.842764488300025, 2.6830585752115788, -25.649586560986137,
     -5.5291289113543565, 2.6830587720714529},
    {1.0, -5.903909951510153, 16.027427650410729, 2.7220766037431092, -24.057704624419081,
     24.123881938895181, 2.7220762546840516},
    {0.5, -0.29914622574619631, -17.725525117111967, 1.2173725675814182, 1.2810467335462654,
     -13.442157191519719, 1.2173729702990368},
    {0.5, -16.201644436740803, 12.850175515790255, -2.8103660445504564, -42.102913112744588,
     3.9428397167274838, -2.8103718655395857},
};

/// The planning space of a curve (Dubins x-y with altitude) as make_space builds it.
ob::StateSpacePtr curve_space(double rho) {
  PlanRequest r;
  r.space = SpaceKind::DubinsAltitude;
  r.turn_radius = rho;
  r.bounds = world::Aabb{{-60, -60, 0}, {60, 60, 10}};
  return detail::make_space(r);
}

const detail::DubinsSpace& planar(const ob::StateSpacePtr& space) {
  return *space->as<ob::CompoundStateSpace>()->getSubspace(0)->as<detail::DubinsSpace>();
}

void set(ob::State* s, double x, double y, double yaw, double z) {
  detail::to_state(SpaceKind::DubinsAltitude, YawPose{{x, y, z}, yaw}, s);
}

/// The shortest path from a to b ends on b, and its length is the space's distance, at least
/// the chord and, for nearly aligned poses, barely more.
void expect_reaches(const ob::StateSpacePtr& space, const ob::State* a, const ob::State* b,
                    double rho, bool aligned) {
  const auto& dubins = planar(space);
  const auto* pa = a->as<ob::CompoundState>()->components[0];
  const auto* pb = b->as<ob::CompoundState>()->components[0];
  const auto path = dubins.shortest(pa, pb);
  ob::State* end = dubins.allocState();
  dubins.follow(pa, path, 1.0, end);
  const auto* e = end->as<ob::SE2StateSpace::StateType>();
  const auto* g = pb->as<ob::SE2StateSpace::StateType>();
  const auto* s = pa->as<ob::SE2StateSpace::StateType>();
  const double chord = std::hypot(g->getX() - s->getX(), g->getY() - s->getY());
  const double turn = std::remainder(g->getYaw() - s->getYaw(), 2.0 * std::numbers::pi);
  // Poses within 1e-6 (radii, radians) of each other are one pose: joined by a straight of
  // their distance along the heading, which ends within twice that distance of the goal.
  const bool same = chord < 1e-6 * rho && std::abs(turn) < 1e-6;
  const double tol = same ? 2e-6 * rho : 1e-9 * (1.0 + path.length()) * rho;
  EXPECT_NEAR(e->getX(), g->getX(), tol);
  EXPECT_NEAR(e->getY(), g->getY(), tol);
  EXPECT_NEAR(std::remainder(e->getYaw() - g->getYaw(), 2.0 * std::numbers::pi), 0.0,
              same ? 1e-6 : 1e-9);
  dubins.freeState(end);
  const double d = dubins.distance(pa, pb);
  EXPECT_DOUBLE_EQ(d, rho * path.length());
  EXPECT_GE(d, chord - 1e-9);
  if (aligned) {
    EXPECT_LT(d, chord + 1e-3 * rho);
  }
}

TEST(DubinsSpace, PosesThatAbortedOmplGetExactShortPaths) {
  for (const PosePair& p : kAborted) {
    SCOPED_TRACE(testing::Message() << "rho " << p.rho << " from " << p.x1 << ", " << p.y1);
    const auto space = curve_space(p.rho);
    ob::ScopedState<> a(space), b(space), mid(space);
    set(a.get(), p.x1, p.y1, p.yaw1, 2.0);
    set(b.get(), p.x2, p.y2, p.yaw2, 3.0);
    // The calls the planners make: distances both ways, interpolation both ways.
    EXPECT_TRUE(std::isfinite(space->distance(a.get(), b.get())));
    EXPECT_TRUE(std::isfinite(space->distance(b.get(), a.get())));
    space->interpolate(a.get(), b.get(), 0.5, mid.get());
    EXPECT_TRUE(space->satisfiesBounds(mid.get()));
    space->interpolate(b.get(), a.get(), 0.3, mid.get());
    EXPECT_TRUE(space->satisfiesBounds(mid.get()));
    expect_reaches(space, a.get(), b.get(), p.rho, true);
    expect_reaches(space, b.get(), a.get(), p.rho, false);
  }
}

TEST(DubinsSpace, InterpolationMayWriteIntoItsStart) {
  const auto space = curve_space(2.0);
  ob::ScopedState<> a(space), b(space), expected(space);
  set(a.get(), 0, 0, 0, 1);
  set(b.get(), 10, 4, 1.0, 2);
  space->interpolate(a.get(), b.get(), 0.4, expected.get());
  space->interpolate(a.get(), b.get(), 0.4, a.get());
  EXPECT_TRUE(space->equalStates(a.get(), expected.get()));
}

// Seeded: sampled states, RRT-like extensions toward them (the extension ends on a Dubins
// straight, nearly aligned with the states already there), nearly aligned and nearly
// coincident pairs, distances and interpolation among all of them.
TEST(DubinsSpace, SeededSweepOfPlannerLikeQueries) {
  ompl::RNG::setSeed(7);
  std::mt19937_64 gen(11);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (const double rho : {0.5, 1.0, 3.0}) {
    SCOPED_TRACE(testing::Message() << "rho " << rho);
    const auto space = curve_space(rho);
    auto sampler = space->allocStateSampler();
    std::vector<ob::State*> tree;
    ob::State* target = space->allocState();
    ob::State* probe = space->allocState();
    ob::State* near = space->allocState();
    tree.push_back(space->allocState());
    set(tree.back(), 0, 0, 0, 5);
    for (int i = 0; i < 20000; ++i) {
      const int kind = i % 4;
      if (kind == 0) {
        sampler->sampleUniform(target);
      } else {
        // Along a line from a tree state, headings within a few µrad of it.
        const YawPose from =
            detail::from_state(SpaceKind::DubinsAltitude, tree[gen() % tree.size()]);
        const double len = kind == 3 ? 1e-7 * u(gen) : 40.0 * std::abs(u(gen));
        const double th = from.yaw + 2e-6 * u(gen);
        set(target, std::clamp(from.position.x() + len * std::cos(th), -60.0, 60.0),
            std::clamp(from.position.y() + len * std::sin(th), -60.0, 60.0),
            std::remainder(from.yaw + 2e-6 * u(gen), 2.0 * std::numbers::pi), from.position.z());
      }
      // Nearest by the space's distance, as the planners' nearest-neighbour structures do.
      double best = INFINITY;
      std::size_t at = 0;
      for (std::size_t k = 0; k < tree.size(); k += 1 + tree.size() / 64) {
        const double d = space->distance(tree[k], target);
        ASSERT_TRUE(std::isfinite(d) && d >= 0.0);
        if (d < best) best = d, at = k;
      }
      space->copyState(near, tree[at]);
      space->interpolate(near, target, std::min(1.0, 5.0 / std::max(best, 1e-9)), probe);
      ASSERT_TRUE(space->satisfiesBounds(probe) || !space->satisfiesBounds(target));
      expect_reaches(space, near, target, rho, false);
      expect_reaches(space, target, near, rho, false);
      if (tree.size() < 400) tree.push_back(space->cloneState(probe));
      if (testing::Test::HasFailure()) break;
    }
    for (ob::State* s : tree) space->freeState(s);
    space->freeState(target);
    space->freeState(probe);
    space->freeState(near);
  }
}

}  // namespace
}  // namespace manobra::planning
