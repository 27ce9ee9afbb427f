// The simulated vehicle of one mission run over a world: its pose, lights, battery, the path it
// is flying, scheduled world events and named points. A run-scoped service: the binding creates
// one per run and hands it to the engine (mission::Services); planning's actions and transitions
// find it through Context::service<Flight>().
//
// Thread-safety: engine thread only. Planning jobs never touch it: they get a WorldSpace
// snapshot (space()) and a copy of their request.
#pragma once

#include <cstdint>
#include <map>
#include <optional>
#include <stop_token>
#include <string>
#include <string_view>
#include <vector>

#include "manobra/mission/behaviour.h"
#include "manobra/planning/follower.h"
#include "manobra/planning/world_space.h"
#include "manobra/world/world.h"

namespace manobra::planning {

/// A box appearing (or vanishing) at a mission time: `--event "t=12 box=x,y,z,sx,sy,sz"`.
struct WorldEvent {
  mission::Micros t = 0;
  world::Obstacle obstacle;
  bool remove = false;  ///< vanish: removes the obstacle an earlier event with the same box added
};

/// Energy model: percent of battery per metre flown and per second elapsed.
struct EnergyModel {
  double percent_per_metre = 0.05;
  double percent_per_second = 0.02;
};

/// One sample of the flown path, written to the run's CSV/PLY.
struct FlownSample {
  mission::Micros t = 0;
  YawPose pose;
  std::string maneuver;
};

/// The seed of a run's `plan`-th plan (from 1): SplitMix64 of (run seed, plan number), never 0.
std::uint32_t plan_seed(std::uint64_t run_seed, std::uint64_t plan);

class Flight {
 public:
  static constexpr std::string_view kServiceName = "manobra.planning.flight";

  /// `world` is not owned and must outlive the flight; events are applied to it in time order.
  Flight(world::World& world, YawPose start, std::map<std::string, Eigen::Vector3d> points = {},
         std::vector<WorldEvent> events = {}, EnergyModel energy = {});

  /// Applies the events due at or before `now` (idempotent). None once `stop` (set_stop) is
  /// requested. Returns what the world refused (an obstacle outside the map's bounds, …), one
  /// message per event, for the caller to report.
  [[nodiscard]] std::vector<std::string> sync(mission::Micros now);
  /// sync(ctx.now()), each refusal an `error` event of the run (in the trace and on the
  /// terminal), each obstacle added or removed an `obstacle` event with its shape and place.
  /// Called by every planning action and transition before it looks at the world.
  void sync(mission::Context& ctx);
  /// A stop request (a signal) that ends sync() between two events.
  void set_stop(std::stop_token stop) { stop_ = std::move(stop); }
  /// In a real-time run, each plan's TIME_LIMIT is also a wall-clock bound on its search.
  void set_wall_bounded(bool on) { wall_bounded_ = on; }
  bool wall_bounded() const { return wall_bounded_; }
  /// The events applied so far, with their error text when the world refused one.
  const std::vector<std::string>& event_log() const { return event_log_; }

  /// The world as it is now (a consistent snapshot for the vehicle).
  WorldSpace space() const;
  const world::Vehicle& vehicle() const { return vehicle_; }
  MotionLimits limits() const;

  const YawPose& pose() const { return pose_; }
  const YawPose& start() const { return start_; }
  /// Moves the vehicle; accounts the energy for the distance and the time since the last move.
  void move_to(const YawPose& pose, mission::Micros now, std::string_view maneuver);

  std::optional<Eigen::Vector3d> point(std::string_view name) const;
  const std::map<std::string, Eigen::Vector3d>& points() const { return points_; }

  bool lights() const { return lights_; }
  void set_lights(bool on) { lights_ = on; }
  /// Dark where a roof (anything occupied) is straight above the vehicle within 30 m.
  bool dark() const;

  double battery_percent() const { return battery_; }

  /// The leg being flown: what transitions watch. Cleared when a flying action ends.
  struct Leg {
    Path remaining;         ///< current pose first
    double progress = 0.0;  ///< fraction of the path travelled
    bool active = false;
  };
  Leg& leg() { return leg_; }
  const Leg& leg() const { return leg_; }
  /// Set when the latest plan of this run failed; cleared by the next successful one.
  bool plan_failed() const { return plan_failed_; }
  void set_plan_failed(bool failed) { plan_failed_ = failed; }

  /// A fresh seed for the next plan of the run: deterministic in the order plans are made.
  std::uint32_t next_plan_seed(std::uint64_t run_seed);

  const std::vector<FlownSample>& flown() const { return flown_; }

  /// A path an action chose to fly (planned, or its free direct path), for the run's picture.
  struct PlannedLeg {
    mission::Micros t = 0;
    std::string maneuver;
    Path path;
  };
  void add_planned(PlannedLeg leg) { planned_.push_back(std::move(leg)); }
  const std::vector<PlannedLeg>& planned() const { return planned_; }

  /// A goal an action could not plan or fly to, and why, for the run's picture. The first
  /// kMaxFailedGoals are kept (a mission that retries forever does not grow the list).
  struct FailedGoal {
    mission::Micros t = 0;
    std::string maneuver;
    Eigen::Vector3d goal = Eigen::Vector3d::Zero();
    std::string why;
  };
  static constexpr std::size_t kMaxFailedGoals = 1000;
  void add_failed_goal(FailedGoal g) {
    if (failed_goals_.size() < kMaxFailedGoals) failed_goals_.push_back(std::move(g));
  }
  const std::vector<FailedGoal>& failed_goals() const { return failed_goals_; }

 private:
  world::World& world_;
  world::Vehicle vehicle_;
  YawPose start_;
  YawPose pose_;
  std::map<std::string, Eigen::Vector3d> points_;
  std::vector<WorldEvent> events_;
  std::size_t next_event_ = 0;
  std::stop_token stop_;
  std::map<std::size_t, world::ObstacleId> added_;  ///< event index → obstacle
  std::vector<std::string> event_log_;
  /// Obstacles added or removed by sync(now) and not yet in the trace: sync(ctx) writes each
  /// as an `obstacle` event.
  struct ObstacleChange {
    mission::Micros due = 0;
    bool added = true;
    world::Obstacle obstacle;
  };
  std::vector<ObstacleChange> changes_;
  EnergyModel energy_;
  double battery_ = 100.0;
  mission::Micros last_move_ = 0;
  bool lights_ = false;
  Leg leg_;
  bool plan_failed_ = false;
  bool wall_bounded_ = false;
  std::uint64_t plans_ = 0;
  std::vector<FlownSample> flown_;
  std::vector<PlannedLeg> planned_;
  std::vector<FailedGoal> failed_goals_;
};

}  // namespace manobra::planning
