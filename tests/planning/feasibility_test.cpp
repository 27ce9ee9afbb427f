// The feasibility check over a room saved as a map file: every check on both sides of its limit.
#include "manobra/planning/feasibility.h"

#include <gtest/gtest.h>

#include <string>

#include "manobra/mission/loader.h"
#include "manobra/planning/register.h"
#include "room_fixture.h"
#include "temp_dir.h"

namespace manobra::planning {
namespace {

using mission::Code;
using world::Aabb;
using world::Occupancy;
using world::Point;

/// The room (10 × 6 × 3 m, a wall at x = 4.8…5.2 with a door at y ∈ [4, 5.2]); the default
/// multirotor needs 0.35 + 0.15 = 0.5 m of clearance. `sealed`: the door is walled up.
class Feasible : public ::testing::Test {
 protected:
  void save(bool sealed) {
    world::Map map = testing::room_map();
    if (sealed) map.set_box(Aabb{Point(4.8, 4, 0), Point(5.2, 5.2, 3)}, Occupancy::Occupied);
    map.prune();
    ASSERT_TRUE(map.save(dir_ / "room.bt"));
    ::manobra::test::write_file(dir_ / "room.points.json", R"({"points": {
      "home": [2, 2, 1.5], "far": [8, 2, 1.5], "in_wall": [5, 2, 1.5],
      "enough": [4.28, 2, 1.5], "short": [4.32, 2, 1.5], "outside": [10.6, 2, 1.5]}})");
  }
  void SetUp() override {
    ASSERT_EQ(mission::register_builtins(registry_), mission::RegisterStatus::Ok);
    ASSERT_EQ(register_planning(registry_), mission::RegisterStatus::Ok);
    save(false);
  }

  /// The mission `actions` (one maneuver, then END) checked over the room.
  Feasibility check(const std::string& actions, bool with_map = true, bool plan = false) {
    const std::string text =
        "<MMAN=\"a\">\n" + actions + "\n<TTRANS=\"done\" JPM=\"END\">\n</MMAN>\n";
    auto loaded = mission::load_mission_text(text, registry_);
    EXPECT_EQ(loaded.status, mission::LoadStatus::Ok)
        << (loaded.diagnostics.empty() ? "" : mission::format_diagnostic(loaded.diagnostics[0]));
    if (!loaded.mission) return {};
    model_ = std::move(*loaded.mission);
    FeasibilityOptions options;
    options.plan = plan;
    if (!with_map) return check_feasibility(model_, nullptr, options);
    BindingOptions b;
    b.map = dir_ / "room.bt";
    b.vehicle = vehicle_;
    b.start = start_;
    b.check_start = false;
    auto binding = Binding::create(b, model_);
    EXPECT_TRUE(binding) << (binding ? "" : binding.error());
    if (!binding) return {};
    return check_feasibility(model_, binding->get(), options);
  }

  static std::string all(const Feasibility& f) {
    std::string s;
    for (const auto& d : f.errors) s += mission::format_diagnostic(d) + "\n";
    for (const auto& w : f.warnings) s += mission::format_warning(w) + "\n";
    return s;
  }

  ::manobra::test::TempDir dir_{"feasible"};
  mission::Registry registry_;
  mission::MissionModel model_;
  std::string vehicle_ = "multirotor";
  std::string start_ = "2,2,1.5";
};

TEST_F(Feasible, EveryPlanningActionNeedsAMap) {
  const Feasibility f = check(
      "<MAC=\"goto\" TARGET=\"far\"></MAC>\n<MAC=\"hover\" DURATION=\"1\">"
      "</MAC>",
      false);
  ASSERT_EQ(f.errors.size(), 2U) << all(f);
  EXPECT_EQ(f.errors[0].code, Code::MAP);
  EXPECT_EQ(f.errors[0].message, "goto needs a map: give --map FILE");
  EXPECT_EQ(f.errors[0].where.line, 2U);
  EXPECT_EQ(f.errors[0].where.column, 1U);
  EXPECT_EQ(f.errors[1].message, "hover needs a map: give --map FILE");
  EXPECT_EQ(f.errors[1].where.line, 3U);
  EXPECT_TRUE(check("<MAC=\"wait\" DURATION=\"1\"></MAC>", false).ok());
  EXPECT_TRUE(check("<MAC=\"goto\" TARGET=\"far\"></MAC>").ok());
}

TEST_F(Feasible, AGotoWithoutAGoalIsAMissingBinding) {
  const Feasibility f = check("<MAC=\"goto\" SPEED=\"1\"></MAC>");
  ASSERT_EQ(f.errors.size(), 1U) << all(f);
  EXPECT_EQ(f.errors[0].code, Code::R);
  EXPECT_EQ(f.errors[0].message, "goto needs a goal: give X, Y, Z or TARGET");
  EXPECT_EQ(check("<MAC=\"tunnel\"></MAC>").errors.at(0).message,
            "tunnel needs a goal: give LENGTH, X, Y, Z or TARGET");
  EXPECT_TRUE(check("<MAC=\"goto\" X=\"3\"></MAC>").ok());
}

TEST_F(Feasible, ATargetThatNamesNoPointIsAValueError) {
  const Feasibility f = check("<MAC=\"goto\" TARGET=\"fsr\"></MAC>");
  ASSERT_EQ(f.errors.size(), 1U) << all(f);
  EXPECT_EQ(f.errors[0].code, Code::AV);
  EXPECT_EQ(f.errors[0].message,
            "goto: TARGET \"fsr\" names no point of the map (did you mean "
            "\"far\"?)");
  const Feasibility w = check("<MAC=\"waypoints\" POINTS=\"far; nowhere\"></MAC>");
  ASSERT_EQ(w.errors.size(), 1U) << all(w);
  EXPECT_EQ(w.errors[0].code, Code::AV);
  EXPECT_NE(w.errors[0].message.find("POINTS item 2 \"nowhere\": unknown named point"),
            std::string::npos);
}

TEST_F(Feasible, ClearanceJustEnoughAndJustShort) {
  EXPECT_TRUE(check("<MAC=\"goto\" TARGET=\"enough\"></MAC>").ok());
  const Feasibility f = check("<MAC=\"goto\" TARGET=\"short\"></MAC>");
  ASSERT_EQ(f.errors.size(), 1U) << all(f);
  EXPECT_EQ(f.errors[0].code, Code::MAP);
  const std::string& m = f.errors[0].message;
  EXPECT_EQ(m.rfind("goto: the point \"short\" (4.32, 2.00, 1.50) is too close to an obstacle: "
                    "clearance 0.4",
                    0),
            0U)
      << m;
  EXPECT_NE(m.find("needs 0.50 m; nearest free place for the vehicle: ("), std::string::npos) << m;
  // The same with explicit coordinates, and as a waypoint.
  EXPECT_TRUE(check("<MAC=\"goto\" X=\"4.28\" Y=\"2\" Z=\"1.5\"></MAC>").ok());
  EXPECT_FALSE(check("<MAC=\"goto\" X=\"4.32\" Y=\"2\" Z=\"1.5\"></MAC>").ok());
  EXPECT_TRUE(check("<MAC=\"waypoints\" POINTS=\"3,2,1.5; 4.28,2,1.5\"></MAC>").ok());
  const Feasibility w = check("<MAC=\"waypoints\" POINTS=\"3,2,1.5; 4.32,2,1.5\"></MAC>");
  ASSERT_EQ(w.errors.size(), 1U) << all(w);
  EXPECT_NE(w.errors[0].message.find("POINTS item 2 (4.32, 2.00, 1.50) is too close"),
            std::string::npos)
      << w.errors[0].message;
}

TEST_F(Feasible, OccupiedAndOutsideTheBoundsSayWhich) {
  const Feasibility occupied = check("<MAC=\"goto\" TARGET=\"in_wall\"></MAC>");
  ASSERT_EQ(occupied.errors.size(), 1U) << all(occupied);
  EXPECT_NE(occupied.errors[0].message.find("(5.00, 2.00, 1.50) is occupied; nearest free place"),
            std::string::npos)
      << occupied.errors[0].message;
  // The room's bounds end at x = 10.5 (its outer wall): just inside is the wall, just outside
  // is outside by 0.10 m.
  const Feasibility inside = check("<MAC=\"goto\" X=\"10.45\" Y=\"2\" Z=\"1.5\"></MAC>");
  ASSERT_EQ(inside.errors.size(), 1U) << all(inside);
  EXPECT_NE(inside.errors[0].message.find("is occupied"), std::string::npos);
  const Feasibility outside = check("<MAC=\"goto\" TARGET=\"outside\"></MAC>");
  ASSERT_EQ(outside.errors.size(), 1U) << all(outside);
  EXPECT_NE(outside.errors[0].message.find(
                "is outside the map's bounds by 0.10 m (x +0.10 m); nearest free place for the "
                "vehicle: ("),
            std::string::npos)
      << outside.errors[0].message;
}

TEST_F(Feasible, TheStartPoseIsChecked) {
  start_ = "0.48,2,1.5";  // 0.48 m from the wall at x = 0: just short
  const Feasibility f = check("<MAC=\"goto\" TARGET=\"far\"></MAC>");
  ASSERT_EQ(f.errors.size(), 1U) << all(f);
  EXPECT_EQ(f.errors[0].message.rfind("the start pose (0.48, 2.00, 1.50) (where goto leaves from) "
                                      "is too close to an obstacle",
                                      0),
            0U)
      << f.errors[0].message;
  start_ = "0.52,2,1.5";
  EXPECT_TRUE(check("<MAC=\"goto\" TARGET=\"far\"></MAC>").ok());
}

TEST_F(Feasible, LegsLeaveFromThePreviousGoalAlongTheFirstPath) {
  const Feasibility f = check(
      "<MAC=\"waypoints\" POINTS=\"3,2,1.5; 3,4.5,1.5\"></MAC>\n<MAC=\"straight\" "
      "LENGTH=\"1\"></MAC>\n<MAC=\"home\"></MAC>");
  ASSERT_TRUE(f.ok()) << all(f);
  ASSERT_EQ(f.legs.size(), 4U);
  EXPECT_TRUE(f.legs[0].from.position.isApprox(Eigen::Vector3d(2, 2, 1.5)));
  EXPECT_TRUE(f.legs[1].from.position.isApprox(f.legs[0].goal.position));
  EXPECT_TRUE(f.legs[2].goal.position.isApprox(Eigen::Vector3d(4, 4.5, 1.5)));
  EXPECT_TRUE(f.legs[3].goal.position.isApprox(Eigen::Vector3d(2, 2, 1.5)));
  EXPECT_FALSE(f.legs[0].planned);
  // A straight that ends in the wall is found only along the path: from (3, 4.5) 2 m ahead.
  const Feasibility g =
      check("<MAC=\"waypoints\" POINTS=\"3,2,1.5\"></MAC>\n<MAC=\"straight\" LENGTH=\"2\"></MAC>");
  ASSERT_EQ(g.errors.size(), 1U) << all(g);
  EXPECT_NE(g.errors[0].message.find("straight: the goal (5.00, 2.00, 1.50) is occupied"),
            std::string::npos)
      << g.errors[0].message;
}

TEST_F(Feasible, PlanningEachLegReportsWhatFails) {
  // A small vehicle (0.25 m of clearance) through the 1.2 m door.
  vehicle_ = ::manobra::test::write_file(dir_ / "small.yaml",
                                         "kind: multirotor\nshape: {type: sphere, radius: 0.2}\n"
                                         "safety_margin: 0.05\n")
                 .string();
  const Feasibility f = check("<MAC=\"goto\" TARGET=\"far\" TIME_LIMIT=\"1\"></MAC>", true, true);
  ASSERT_TRUE(f.ok()) << all(f);
  ASSERT_EQ(f.legs.size(), 1U);
  EXPECT_TRUE(f.legs[0].planned);
  EXPECT_EQ(f.legs[0].status, PlanStatus::Solved);
  EXPECT_GT(f.legs[0].length, 6.0);
  save(true);  // the door walled up: the far side cannot be reached
  const Feasibility g =
      check("<MAC=\"goto\" TARGET=\"far\" TIME_LIMIT=\"0.05\"></MAC>", true, true);
  ASSERT_EQ(g.errors.size(), 1U) << all(g);
  EXPECT_EQ(g.errors[0].code, Code::MAP);
  EXPECT_NE(g.errors[0].message.find("goto: the leg from (2.00, 2.00, 1.50) to (8.00, 2.00, 1.50) "
                                     "cannot be planned: budget exhausted (TIME_LIMIT 0.1 s: "
                                     "10000 checks, 500 iterations, after 2 attempts from 0.05 "
                                     "s) without reaching the goal"),
            std::string::npos)
      << g.errors[0].message;
  // Without --plan the same mission passes: both places are free.
  EXPECT_TRUE(check("<MAC=\"goto\" TARGET=\"far\" TIME_LIMIT=\"0.05\"></MAC>").ok());
}

TEST_F(Feasible, SpeedAtAndAboveTheVehiclesMaximum) {
  EXPECT_TRUE(check("<MAC=\"goto\" TARGET=\"far\" SPEED=\"3\"></MAC>").warnings.empty());
  const Feasibility f = check("<MAC=\"goto\" TARGET=\"far\" SPEED=\"3.5\"></MAC>");
  EXPECT_TRUE(f.ok());
  ASSERT_EQ(f.warnings.size(), 1U);
  EXPECT_EQ(f.warnings[0].kind, mission::WarningKind::VehicleLimit);
  EXPECT_EQ(f.warnings[0].message,
            "goto: SPEED 3.5 m/s is above the vehicle's maximum 3 m/s (it flies at 3 m/s)");
}

TEST_F(Feasible, RadiusAtAndBelowTheMinimumTurnRadius) {
  vehicle_ = "auv";  // turns on 3 m at least
  start_ = "2,1,1.5";
  EXPECT_TRUE(check("<MAC=\"curve\" ANGLE=\"90\" RADIUS=\"3\"></MAC>").warnings.empty());
  const Feasibility f = check("<MAC=\"curve\" ANGLE=\"90\" RADIUS=\"2.9\"></MAC>");
  ASSERT_EQ(f.warnings.size(), 1U) << all(f);
  EXPECT_EQ(f.warnings[0].message,
            "curve: RADIUS 2.9 m is below the vehicle's minimum turn radius 3 m (it turns on 3 m)");
}

TEST_F(Feasible, ClimbAtAndBeyondTheClimbRate) {
  // 3 m/s along LENGTH 3: CLIMB c rises at 3 c / hypot(3, c) m/s, 2 m/s (the rate) at c = 2.68.
  EXPECT_TRUE(
      check("<MAC=\"straight\" LENGTH=\"3\" CLIMB=\"2.6\" SPEED=\"3\"></MAC>").warnings.empty());
  const Feasibility f = check("<MAC=\"straight\" LENGTH=\"3\" CLIMB=\"2.8\" SPEED=\"3\"></MAC>");
  ASSERT_EQ(f.warnings.size(), 1U) << all(f);
  EXPECT_NE(f.warnings[0].message.find("above the vehicle's climb rate 2 m/s"), std::string::npos)
      << f.warnings[0].message;
}

TEST_F(Feasible, AGroundVehicleCannotClimb) {
  vehicle_ = "ground";
  start_ = "2,2,0.43";  // on the room's floor (its top at z = 0), at the ride height
  EXPECT_TRUE(check("<MAC=\"straight\" LENGTH=\"1\"></MAC>").ok());
  const Feasibility f = check("<MAC=\"straight\" LENGTH=\"1\" CLIMB=\"0.1\"></MAC>");
  ASSERT_EQ(f.errors.size(), 1U) << all(f);
  EXPECT_EQ(f.errors[0].message,
            "straight: a ground vehicle cannot climb: the goal (3.00, 2.00, 0.53) is 0.10 m above "
            "where it leaves from");
}

TEST_F(Feasible, AGroundVehicleAboveTheFloorIsToldWhereItRides) {
  vehicle_ = "ground";
  const Feasibility f = check("<MAC=\"straight\" LENGTH=\"1\"></MAC>");
  ASSERT_FALSE(f.errors.empty());
  EXPECT_EQ(f.errors[0].message,
            "the start pose (2.00, 2.00, 1.50) (where straight leaves from) is not on the floor: "
            "nothing holds the ground vehicle up within 0.20 m below its footprint (a hole, an "
            "edge, or too high above the floor); the floor below is at z 0.00 m, where it rides "
            "at z 0.42 m; nearest free place for the vehicle: (2.00, 2.00, 0.50), 1.00 m away")
      << all(f);
}

}  // namespace
}  // namespace manobra::planning
