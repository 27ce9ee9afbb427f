// A small real world (an in-memory OctoMap room) and a runner that flies an inline mission over
// it with the real engine and registries in simulated time, re-checking the flown path with FCL.
#pragma once

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <sstream>
#include <string>
#include <string_view>
#include <vector>

#include "manobra/mission/engine.h"
#include "manobra/mission/loader.h"
#include "manobra/mission/services.h"
#include "manobra/mission/trace.h"
#include "manobra/planning/flight.h"
#include "manobra/planning/register.h"

namespace manobra::planning::testing {

/// A 10 × 6 × 3 m room with a roof, split at x = 5 by a wall with a door at y ∈ [4, 5.2].
inline world::Map room_map() {
  using world::Aabb;
  using world::Occupancy;
  using world::Point;
  world::Map map(0.1);
  map.set_box(Aabb{Point(-0.5, -0.5, -0.5), Point(10.5, 6.5, 3.5)}, Occupancy::Occupied);
  map.set_box(Aabb{Point(0, 0, 0), Point(10, 6, 3)}, Occupancy::Free);
  map.set_box(Aabb{Point(4.8, 0, 0), Point(5.2, 4, 3)}, Occupancy::Occupied);
  map.set_box(Aabb{Point(4.8, 5.2, 0), Point(5.2, 6, 3)}, Occupancy::Occupied);
  map.prune();
  return map;
}

/// room_map() for a multirotor of the given sphere radius (safety margin 0.05 m).
inline world::World room(double vehicle_radius = 0.2, double max_speed = 3.0) {
  world::Vehicle v = world::Vehicle::defaults(world::VehicleKind::Multirotor);
  v.shape = world::Shape::sphere(vehicle_radius);
  v.safety_margin = 0.05;
  v.max_speed = max_speed;
  auto w = world::World::create(std::make_shared<world::Map>(room_map()), v);
  EXPECT_TRUE(w) << w.error();
  return std::move(*w);
}

/// The smallest circumradius (x-y) of flown samples about 0.3 m apart: the tightest turn flown.
inline double tightest_turn(const std::vector<Eigen::Vector3d>& pts) {
  std::vector<Eigen::Vector2d> s;
  for (const auto& p : pts) {
    if (s.empty() || (p.head<2>() - s.back()).norm() >= 0.3) s.push_back(p.head<2>());
  }
  double r = 1e9;
  for (std::size_t i = 2; i < s.size(); ++i) {
    const double a = (s[i - 1] - s[i - 2]).norm(), b = (s[i] - s[i - 1]).norm(),
                 c = (s[i] - s[i - 2]).norm();
    const Eigen::Vector2d u = s[i - 1] - s[i - 2], v = s[i] - s[i - 2];
    const double cross = std::abs(u.x() * v.y() - u.y() * v.x());
    if (cross > 1e-9) r = std::min(r, a * b * c / (2 * cross));
  }
  return r;
}

/// What a run left: its result, every event, and the JSONL trace bytes.
struct Recorded {
  mission::RunResult result;
  std::vector<mission::Event> events;
  std::string jsonl;
};

inline Recorded record_run(const mission::MissionModel& model, const mission::RunOptions& options) {
  mission::MissionRun run(model, options);
  mission::RecordingSink rec;
  std::ostringstream jsonl;
  mission::JsonlSink sink(jsonl);
  run.add_sink(rec);
  run.add_sink(sink);
  Recorded out;
  out.result = run.run();
  out.events = rec.events();
  out.jsonl = jsonl.str();
  return out;
}

struct Outcome {
  mission::RunResult result;
  std::vector<mission::Event> events;
  std::string jsonl;
  Path flown;
  bool lights = false;
};

struct FlyOptions {
  std::vector<WorldEvent> events;
  YawPose start{{2, 2, 1.5}, 0};
  std::map<std::string, Eigen::Vector3d> points{{"far_corner", {9, 1, 1}}};
  std::uint64_t seed = 42;
  double vehicle_radius = 0.2;  ///< room()'s sphere
};

/// Loads `text` with the built-ins and planning registered, and runs it over room().
inline Outcome fly_in_room(const std::string& text, FlyOptions o = {}) {
  world::World w = room(o.vehicle_radius);
  Flight flight(w, o.start, std::move(o.points), std::move(o.events));
  mission::Registry registry;
  EXPECT_EQ(mission::register_builtins(registry), mission::RegisterStatus::Ok);
  EXPECT_EQ(register_planning(registry), mission::RegisterStatus::Ok);
  auto loaded = mission::load_mission_text(text, registry);
  EXPECT_EQ(loaded.status, mission::LoadStatus::Ok)
      << (loaded.diagnostics.empty() ? "" : mission::format_diagnostic(loaded.diagnostics[0]));
  Outcome out;
  if (!loaded.mission) return out;
  mission::Services services;
  services.provide(flight);
  mission::RunOptions options;
  options.seed = o.seed;
  options.until = 120'000'000;
  options.services = &services;
  Recorded rec = record_run(*loaded.mission, options);
  out.result = rec.result;
  out.events = std::move(rec.events);
  out.jsonl = std::move(rec.jsonl);
  for (const FlownSample& s : flight.flown()) out.flown.push_back(s.pose);
  out.lights = flight.lights();
  EXPECT_TRUE(path_free_exact(w.checker(), out.flown, 0.02));
  return out;
}

}  // namespace manobra::planning::testing
