// The feasibility check's state (feasibility.h): the findings so far and the places checked.
// checks.cpp holds what is checked of each action wherever it is, walk.cpp the first path.
#pragma once

#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <utility>

#include "actions/legs.h"
#include "feasibility/params.h"
#include "manobra/planning/feasibility.h"

namespace manobra::planning::feasibility {

enum class Kind { Goto, Tunnel, Straight, Curve, Home, Waypoints, Hover };
std::optional<Kind> kind_of(std::string_view action);

class Pass {
 public:
  Pass(const mission::MissionModel& model, const Binding* binding,
       const FeasibilityOptions& options)
      : model_(model), binding_(binding), options_(options) {}

  /// The checks of one action that need no knowledge of where the vehicle is (checks.cpp).
  void check_action(mission::Index action);
  /// The start pose (checks.cpp).
  void check_start();
  /// The first path of every sequence, from the start (walk.cpp).
  void walk();

  Feasibility take() { return std::move(out_); }

 private:
  void error(mission::Code code, const mission::ActionNode& a, std::string message);
  void warn(const mission::ActionNode& a, std::string message);
  /// Whether the vehicle fits at `p` (reported once per action and leg, else a <MAP> error
  /// naming `what`); the answer is kept for the walk.
  bool place(mission::Index action, int leg, const std::string& what, const Eigen::Vector3d& p,
             double yaw);
  double goal_yaw(const Params& p) const;
  void check_goal(mission::Index action, const Params& p, Kind kind);
  void check_limits(const mission::ActionNode& a, const Params& p, Kind kind);

  /// The legs of the action from `from` (nullopt: not known before the run) (walk.cpp).
  std::optional<std::vector<actions::LegSpec>> legs_of(const mission::ActionNode& a, Kind kind,
                                                       const YawPose& from) const;
  /// Flies the action from `pose` (moved to its last goal); false ends the path here.
  bool fly(mission::Index action, YawPose& pose);
  void plan_leg(const mission::ActionNode& a, Kind kind, const Params& p, actions::LegSpec& leg,
                LegCheck& check);
  mission::Index next(const mission::Maneuver& m) const;

  const mission::MissionModel& model_;
  const Binding* binding_;
  const FeasibilityOptions& options_;
  Feasibility out_;
  std::map<std::pair<mission::Index, int>, bool> placed_;  ///< (action, leg) → fits
  std::uint64_t plans_ = 0;
};

}  // namespace manobra::planning::feasibility
