// The fast checker never closes what is open: square tubes only a fraction of a voxel, one voxel
// or two wider than the vehicle, at 5 mm, 2 cm, 10 cm and 20 cm voxels, are open to the default
// checker as they are to FCL alone, and the same seeds solve with both.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "manobra/planning/plan.h"
#include "manobra/planning/world_space.h"
#include "manobra/world/world.h"

namespace manobra::planning {
namespace {

using world::Aabb;
using world::Occupancy;
using world::Point;

struct Tube {
  double resolution;
  double extra_voxels;  ///< the tube's width less the vehicle's collision diameter, in voxels
};

class Corridor : public ::testing::TestWithParam<Tube> {};

TEST_P(Corridor, IsOpenToBothCheckersWithTheSameSeeds) {
  const double res = GetParam().resolution, extra = GetParam().extra_voxels;
  // A tube of n × n free cells along x in a solid block, its walls on voxel faces, about 0.5 m
  // (at most 50 voxels) wide and 20 cm and two voxels longer: the start and the goal 10 cm
  // apart or more.
  const int n = static_cast<int>(std::ceil(std::min(0.5, 50 * res) / res)) + 2;
  const double width = n * res;
  const double collision_radius = (width - extra * res) / 2.0;
  const int length = static_cast<int>(std::ceil((width + 0.2) / res)) + 2;
  auto map = std::make_shared<world::Map>(res);
  map->set_box(Aabb{Point(0, 0, 0), Point(length * res, (n + 4) * res, (n + 4) * res)},
               Occupancy::Occupied);
  map->set_box(Aabb{Point(0, 2 * res, 2 * res), Point(length * res, (n + 2) * res, (n + 2) * res)},
               Occupancy::Free);
  map->prune();
  world::Vehicle v = world::Vehicle::defaults(world::VehicleKind::Multirotor);
  v.safety_margin = 0.0;
  v.shape = world::Shape::sphere(collision_radius);
  auto w = world::World::create(map, v);
  ASSERT_TRUE(w) << w.error();
  const double mid = (2 + n / 2.0) * res;
  PlanRequest req;
  req.start = {{collision_radius + res, mid, mid}, 0};
  req.goal = {{length * res - collision_radius - res, mid, mid}, 0};
  const WorldSpace field(w->checker()), fcl(w->checker(), 0.0, Checking::FclOnly);
  // The vehicle fits where its centre lies within extra / 2 voxels of the tube's axis (± 1.25 mm
  // at 5 mm + 0.5): planned there, every sample is free and the motions between them decide.
  const double half = extra * res / 2.0;
  req.bounds = Aabb{Point(0, mid - half, mid - half), Point(length * res, mid + half, mid + half)};
  req.budget.max_iterations = 2000;
  // Three seeds; one at 5 mm, where the tube holds 250 000 cells.
  const std::vector<std::uint32_t> seeds =
      res < 0.01 ? std::vector<std::uint32_t>{1} : std::vector<std::uint32_t>{1, 2, 3};
  for (const std::uint32_t seed : seeds) {
    req.seed = seed;
    const PlanResult by_fcl = plan(req, fcl);
    const PlanResult by_field = plan(req, field);
    EXPECT_EQ(by_fcl.status, PlanStatus::Solved) << "FCL, seed " << seed << ": " << by_fcl.message;
    EXPECT_EQ(by_field.status, PlanStatus::Solved)
        << "field, seed " << seed << ": " << by_field.message;
    if (by_field.status == PlanStatus::Solved) {
      EXPECT_TRUE(path_free_exact(w->checker(), by_field.path, res / 4.0));
    }
  }
}

std::string tube_name(const ::testing::TestParamInfo<Tube>& info) {
  return std::to_string(static_cast<int>(std::round(info.param.resolution * 1000))) + "mm_plus_" +
         std::to_string(static_cast<int>(std::round(info.param.extra_voxels * 10))) + "tenths";
}

INSTANTIATE_TEST_SUITE_P(Tubes, Corridor,
                         ::testing::Values(Tube{0.005, 0.5}, Tube{0.005, 1}, Tube{0.005, 2},
                                           Tube{0.02, 0.5}, Tube{0.02, 1}, Tube{0.02, 2},
                                           Tube{0.1, 0.5}, Tube{0.1, 1}, Tube{0.1, 2},
                                           Tube{0.2, 0.5}, Tube{0.2, 1}, Tube{0.2, 2}),
                         tube_name);

}  // namespace
}  // namespace manobra::planning
