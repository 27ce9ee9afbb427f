// The place query on maps built in code, each limit from both sides.
#include <gtest/gtest.h>
#include <manobra/world/query.h>
#include <manobra/world/world.h>

#include "test_maps.h"

namespace manobra::world {
namespace {

using test::sphere;

struct Probed {
  std::shared_ptr<Map> map;
  World world;
  Probe at(const Point& p, const ProbeOptions& o = {}) const {
    return probe(*map, world.checker(), p, o);
  }
};

Probed make(Map map, const Vehicle& v) {
  auto shared = std::make_shared<Map>(std::move(map));
  auto w = World::create(shared, v);
  EXPECT_TRUE(w) << w.error();
  return Probed{shared, std::move(*w)};
}

/// A 4 m cube known free, nothing occupied: the bounds are the only limit.
Map free_cube() {
  Map map(0.1);
  map.set_box(Aabb{Point(0, 0, 0), Point(4, 4, 4)}, Occupancy::Free);
  map.prune();
  return map;
}

TEST(Query, FreePlaceFitsAndNeedsNoSearch) {
  const Probed w = make(test::room_map(), sphere(0.3));
  const Probe p = w.at(Point(1, 1, 1));
  EXPECT_EQ(p.state, PlaceState::Fits);
  EXPECT_EQ(p.occupancy, Occupancy::Free);
  EXPECT_DOUBLE_EQ(p.needed, 0.3);
  EXPECT_GT(p.clearance, 0.3);
  EXPECT_FALSE(p.nearest);
  EXPECT_EQ(p.cells_searched, 0U);
  EXPECT_EQ(describe_state(p), "free");
  EXPECT_EQ(describe_fix(p), "");
}

TEST(Query, ClearanceJustEnoughAndJustShort) {
  // The pillar's face is at x = 2.8; the sphere needs 0.3 m.
  const Probed w = make(test::room_map(), sphere(0.3));
  const Probe enough = w.at(Point(2.8 - 0.32, 2, 1));
  EXPECT_EQ(enough.state, PlaceState::Fits);
  const Probe shorter = w.at(Point(2.8 - 0.28, 2, 1));
  EXPECT_EQ(shorter.state, PlaceState::TooClose);
  EXPECT_EQ(shorter.occupancy, Occupancy::Free);
  EXPECT_LT(shorter.clearance, 0.3);
  EXPECT_GT(shorter.clearance, 0.25);
  EXPECT_NE(describe_state(shorter).find("too close to an obstacle: clearance 0.2"),
            std::string::npos)
      << describe_state(shorter);
  EXPECT_NE(describe_state(shorter).find("needs 0.30 m"), std::string::npos);
  ASSERT_TRUE(shorter.nearest);
  EXPECT_LE(shorter.nearest_distance,
            0.1 + 1e-9);  // one step away (the step is the resolution here)
  EXPECT_EQ(w.world.checker().check(Pose::from_yaw(*shorter.nearest, 0)), Validity::Free);
}

TEST(Query, OccupiedPointNamesTheNearestFreePlace) {
  const Probed w = make(test::room_map(), sphere(0.3));
  const Probe p = w.at(Point(3, 2, 1));  // inside the pillar
  EXPECT_EQ(p.state, PlaceState::Occupied);
  EXPECT_EQ(p.occupancy, Occupancy::Occupied);
  EXPECT_DOUBLE_EQ(p.clearance, 0.0);
  ASSERT_TRUE(p.nearest);
  // From the pillar's centre line, 0.2 m to its face and 0.3 m beyond it.
  EXPECT_GE(p.nearest_distance, 0.5 - 1e-9);
  EXPECT_LE(p.nearest_distance, 0.65);
  EXPECT_NE(describe_fix(p).find("nearest free place for the vehicle: ("), std::string::npos);
}

TEST(Query, JustInsideAndJustOutsideTheBounds) {
  const Probed w = make(free_cube(), sphere(0.3, UnknownSpace::Free));
  const Probe inside = w.at(Point(3.99, 2, 2));
  EXPECT_EQ(inside.state, PlaceState::Fits);
  EXPECT_EQ(inside.outside_distance, 0.0);
  const Probe outside = w.at(Point(4.01, 2, 2));
  EXPECT_EQ(outside.state, PlaceState::Outside);
  EXPECT_NEAR(outside.outside_by.x(), 0.01, 1e-9);
  EXPECT_EQ(outside.outside_by.y(), 0.0);
  EXPECT_NEAR(outside.outside_distance, 0.01, 1e-9);
  EXPECT_EQ(describe_state(outside), "outside the map's bounds by 0.01 m (x +0.01 m)");
  ASSERT_TRUE(outside.nearest);
  EXPECT_LE(outside.nearest_distance, 0.1);
  const Probe below = w.at(Point(2, -1.5, 5));
  EXPECT_EQ(below.state, PlaceState::Outside);
  EXPECT_EQ(describe_state(below), "outside the map's bounds by 1.80 m (y -1.50 m, z +1.00 m)");
}

TEST(Query, UnknownSpaceFollowsTheVehiclesPolicy) {
  Map map(0.1);
  map.set_box(Aabb{Point(0, 0, 0), Point(2, 4, 3)}, Occupancy::Free);
  map.set_box(Aabb{Point(3.9, 0, 0), Point(4, 4, 3)}, Occupancy::Occupied);
  map.prune();
  const Point gap(2.95, 2, 1.5);  // in the unknown slab between x = 2 and x = 3.9
  const Probed strict =
      make(Map::from_bytes(map.to_bytes(MapFormat::Binary), "m").value(), sphere(0.3));
  const Probe p = strict.at(gap);
  EXPECT_EQ(p.state, PlaceState::Unknown);
  EXPECT_EQ(p.occupancy, Occupancy::Unknown);
  ASSERT_TRUE(p.nearest);
  EXPECT_LE(p.nearest->x(), 2.0 - 0.3 + 1e-9);
  EXPECT_FALSE(p.unknown_free_would_help);
  const Probed lenient = make(std::move(map), sphere(0.3, UnknownSpace::Free));
  EXPECT_EQ(lenient.at(gap).state, PlaceState::Fits);
}

TEST(Query, NoFreeVoxelsAroundSuggestsUnknownFree) {
  Map map(0.1);
  map.set_voxel(Point(0.05, 0.05, 0.05), Occupancy::Occupied);
  map.set_voxel(Point(4.95, 4.95, 4.95), Occupancy::Occupied);
  map.prune();
  const Probed w = make(std::move(map), sphere(0.3));
  ProbeOptions o;
  o.max_radius = 3.0;
  const Probe p = w.at(Point(2.5, 2.5, 2.5), o);
  EXPECT_EQ(p.state, PlaceState::Unknown);
  EXPECT_FALSE(p.nearest);
  EXPECT_TRUE(p.unknown_free_would_help);
  EXPECT_NE(describe_fix(p).find("`unknown: free`"), std::string::npos) << describe_fix(p);
  // The search is bounded up front: at most (2 x kMaxShells + 1)^3 cells.
  const std::uint64_t side = 2 * ProbeOptions::kMaxShells + 1;
  EXPECT_LE(p.cells_searched, 2 * side * side * side);
  EXPECT_GT(p.cells_searched, 0U);
  EXPECT_NEAR(p.searched_radius, 3.0, 0.1);
}

TEST(Query, NotFiniteIsOutside) {
  const Probed w = make(test::room_map(), sphere(0.3));
  const Probe p = w.at(Point(std::nan(""), 1, 1));
  EXPECT_EQ(p.state, PlaceState::Outside);
  EXPECT_FALSE(p.nearest);
}

TEST(Query, SampledPlacesFitAreApartAndRepeatForASeed) {
  const Probed w = make(test::room_map(), sphere(0.3));
  const auto places = sample_free(w.world.checker(), 20, 7, 0.8);
  ASSERT_EQ(places.size(), 20U);
  for (std::size_t i = 0; i < places.size(); ++i) {
    EXPECT_EQ(w.at(places[i]).state, PlaceState::Fits) << places[i].transpose();
    EXPECT_EQ(places[i], (places[i] * 1000).array().round().matrix() / 1000);  // millimetres
    for (std::size_t k = 0; k < i; ++k) EXPECT_GE((places[i] - places[k]).norm(), 0.8);
  }
  EXPECT_EQ(sample_free(w.world.checker(), 20, 7, 0.8), places);
  EXPECT_NE(sample_free(w.world.checker(), 20, 8, 0.8), places);
  // The room holds no 1000 places 3 m apart: the tries run out, bounded.
  EXPECT_LT(sample_free(w.world.checker(), 1000, 7, 3.0).size(), 10U);
  EXPECT_EQ(sample_free(w.world.checker(), kMaxSamples + 1, 7, 1e9).size(), 1U);
}

}  // namespace
}  // namespace manobra::world
