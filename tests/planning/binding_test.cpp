// Binding a mission to a world: parsing of --start / --event, and every error path.
#include "manobra/planning/binding.h"

#include <gtest/gtest.h>
#include <sys/stat.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "manobra/mission/loader.h"
#include "manobra/planning/register.h"
#include "temp_dir.h"

namespace manobra::planning {
namespace {

namespace fs = std::filesystem;
using world::Aabb;
using world::Occupancy;
using world::Point;

TEST(Binding, ParsesPosesAndEvents) {
  auto p = parse_pose("1,2,3,90");
  ASSERT_TRUE(p);
  EXPECT_TRUE(p->position.isApprox(Eigen::Vector3d(1, 2, 3)));
  EXPECT_NEAR(p->yaw, M_PI / 2, 1e-12);
  EXPECT_TRUE(parse_pose("1,2,3"));
  // Any finite number of degrees is a heading; a huge one once gave an infinite yaw (fuzzing).
  EXPECT_NEAR(parse_pose("1,2,3,450")->yaw, M_PI / 2, 1e-12);
  EXPECT_NEAR(parse_pose("1,2,3,-270")->yaw, M_PI / 2, 1e-12);
  const auto huge = parse_pose("1,2,3,1e308");
  ASSERT_TRUE(huge);
  EXPECT_TRUE(std::isfinite(huge->yaw));
  EXPECT_LE(std::abs(huge->yaw), M_PI);
  EXPECT_FALSE(parse_pose("1,2"));
  EXPECT_FALSE(parse_pose("1,x,3"));
  EXPECT_FALSE(parse_pose("1,2,3,4,5"));
  auto e = parse_event("t=12.5 box=1,2,3,0.5,0.5,2");
  ASSERT_TRUE(e);
  EXPECT_EQ(e->t, 12'500'000);
  EXPECT_FALSE(e->remove);
  EXPECT_TRUE(parse_event("t=20 remove box=1,2,3,0.5,0.5,2")->remove);
  EXPECT_FALSE(parse_event("box=1,2,3,1,1,1"));
  EXPECT_FALSE(parse_event("t=1"));
  EXPECT_FALSE(parse_event("t=-1 box=1,2,3,1,1,1"));
  // Seconds beyond what microseconds hold once wrapped to a negative time.
  EXPECT_FALSE(parse_event("t=1e300 box=1,2,3,1,1,1"));
  EXPECT_EQ(parse_event("t=1e9 box=1,2,3,1,1,1")->t, 1'000'000'000'000'000);
  EXPECT_FALSE(parse_event("t=1 box=1,2,3,1,0,1"));
  const auto bad = parse_event("t=1 sphere=1,2,3");
  ASSERT_FALSE(bad);
  EXPECT_NE(bad.error().find("sphere"), std::string::npos);
}

class BindingFiles : public ::testing::Test {
 protected:
  void SetUp() override {
    world::Map map(0.1);
    map.set_box(Aabb{Point(-0.5, -0.5, -0.5), Point(6.5, 4.5, 3.5)}, Occupancy::Occupied);
    map.set_box(Aabb{Point(0, 0, 0), Point(6, 4, 3)}, Occupancy::Free);
    map.prune();
    ASSERT_TRUE(map.save(dir_ / "room.bt"));
    mission::Registry registry;
    ASSERT_EQ(mission::register_builtins(registry), mission::RegisterStatus::Ok);
    ASSERT_EQ(register_planning(registry), mission::RegisterStatus::Ok);
    auto loaded = mission::load_mission_text(
        "<VAR>\n{N=\"start_x\" TYPE=\"double\" VAL=\"1\"}\n{N=\"start_y\" TYPE=\"double\" "
        "VAL=\"2\"}\n{N=\"start_z\" TYPE=\"double\" VAL=\"1.5\"}\n</VAR>\n"
        "<MMAN=\"go\">\n<MAC=\"hover\" DURATION=\"1\"></MAC>\n</MMAN>\n",
        registry);
    ASSERT_EQ(loaded.status, mission::LoadStatus::Ok)
        << mission::format_diagnostic(loaded.diagnostics.at(0));
    with_start_ = *loaded.mission;
    auto plain = mission::load_mission_text(
        "<MMAN=\"go\">\n<MAC=\"hover\" DURATION=\"1\"></MAC>\n</MMAN>\n", registry);
    ASSERT_EQ(plain.status, mission::LoadStatus::Ok);
    plain_ = *plain.mission;
  }
  BindingOptions options() const {
    BindingOptions o;
    o.map = dir_ / "room.bt";
    return o;
  }
  test::TempDir dir_{"binding"};
  mission::MissionModel with_start_;
  mission::MissionModel plain_;
};

TEST(Binding, ReadsTheNamedPointsSidecar) {
  auto p = parse_points(R"({"points": {"home": [1, 2, 3], "far": [-1e3, 0.5, 0]}, "note": "x"})",
                        "m.points.json");
  ASSERT_TRUE(p) << p.error();
  ASSERT_EQ(p->size(), 2U);
  EXPECT_TRUE(p->at("home").isApprox(Eigen::Vector3d(1, 2, 3)));
  EXPECT_TRUE(parse_points(R"({"points": {}})", "m.points.json")->empty());
}

TEST(Binding, PointsSidecarErrorsNameTheFileAndThePoint) {
  const auto error = [](const std::string& text) {
    auto p = parse_points(text, "m.points.json");
    EXPECT_FALSE(p) << text;
    return p ? std::string() : p.error();
  };
  EXPECT_EQ(error("{ not json").rfind("m.points.json: ", 0), 0U);
  EXPECT_EQ(error("[1, 2, 3]"), R"(m.points.json: expected {"points": {"name": [x, y, z], ...}})");
  EXPECT_EQ(error(R"({"points": [1, 2, 3]})"),
            R"(m.points.json: expected {"points": {"name": [x, y, z], ...}})");
  const std::string need = " must be [x, y, z] with three finite numbers";
  EXPECT_EQ(error(R"({"points": {"a": [1, 2]}})"), "m.points.json: point \"a\"" + need);
  EXPECT_EQ(error(R"({"points": {"b": [1, 2, 3, 4]}})"), "m.points.json: point \"b\"" + need);
  EXPECT_EQ(error(R"({"points": {"c": [1, "2", 3]}})"), "m.points.json: point \"c\"" + need);
  EXPECT_EQ(error(R"({"points": {"d": {"x": 1}}})"), "m.points.json: point \"d\"" + need);
  const std::string overflow = error(R"({"points": {"e": [1e999, 0, 0]}})");
  EXPECT_EQ(overflow.rfind("m.points.json: ", 0), 0U);
  EXPECT_NE(overflow.find("overflow"), std::string::npos) << overflow;
}

TEST_F(BindingFiles, StartFromTheMissionVariables) {
  auto b = Binding::create(options(), with_start_);
  ASSERT_TRUE(b) << b.error();
  EXPECT_TRUE((*b)->flight().pose().position.isApprox(Eigen::Vector3d(1, 2, 1.5)));
}

TEST_F(BindingFiles, StartFromTheSidecarsHomeThenFromTheCommandLine) {
  dir_.write("room.points.json", R"({"points": {"home": [3, 2, 1], "dock": [5, 1, 1]}})");
  auto b = Binding::create(options(), plain_);
  ASSERT_TRUE(b) << b.error();
  EXPECT_TRUE((*b)->flight().pose().position.isApprox(Eigen::Vector3d(3, 2, 1)));
  EXPECT_TRUE((*b)->flight().point("dock"));
  BindingOptions o = options();
  o.start = "2,2,2,45";
  auto c = Binding::create(o, with_start_);
  ASSERT_TRUE(c) << c.error();
  EXPECT_TRUE((*c)->flight().pose().position.isApprox(Eigen::Vector3d(2, 2, 2)));
}

TEST_F(BindingFiles, Errors) {
  BindingOptions missing = options();
  missing.map = dir_ / "nope.bt";
  auto a = Binding::create(missing, with_start_);
  ASSERT_FALSE(a);
  EXPECT_NE(a.error().find("nope.bt"), std::string::npos);
  auto b = Binding::create(options(), plain_);
  ASSERT_FALSE(b);
  EXPECT_NE(b.error().find("no start pose"), std::string::npos);
  BindingOptions wall = options();
  wall.start = "-0.2,2,1";
  auto c = Binding::create(wall, with_start_);
  ASSERT_FALSE(c);
  // Which it is and where the vehicle could be instead.
  EXPECT_EQ(c.error().rfind("the start pose (-0.20, 2.00, 1.00) is occupied for this vehicle; "
                            "nearest free place for the vehicle: (",
                            0),
            0U)
      << c.error();
  BindingOptions near = options();
  near.start = "0.3,2,1";  // 0.3 m from the wall; the multirotor needs 0.5 m
  auto n = Binding::create(near, with_start_);
  ASSERT_FALSE(n);
  EXPECT_NE(n.error().find("is too close to an obstacle: clearance 0.30 m, needs 0.50 m"),
            std::string::npos)
      << n.error();
  BindingOptions vehicle = options();
  vehicle.vehicle = (dir_ / "no_such_vehicle.yaml").string();
  EXPECT_FALSE(Binding::create(vehicle, with_start_));
  BindingOptions event = options();
  event.events = {"t=1 box=1,1"};
  EXPECT_FALSE(Binding::create(event, with_start_));
  dir_.write("room.points.json", "{ not json");
  auto d = Binding::create(options(), with_start_);
  ASSERT_FALSE(d);
  EXPECT_NE(d.error().find("points.json"), std::string::npos);
}

TEST_F(BindingFiles, PointsAreReadOnlyFromRegularFiles) {
  // A FIFO named by --points is refused at once, never waited on; a directory in the sidecar's
  // place is refused too; a missing --points names the file.
  const auto fifo = dir_ / "fifo.points.json";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  BindingOptions o = options();
  o.points = fifo;
  auto a = Binding::create(o, with_start_);
  ASSERT_FALSE(a);
  EXPECT_NE(a.error().find("fifo.points.json: is not a regular file"), std::string::npos)
      << a.error();
  o.points = dir_ / "missing.points.json";
  auto b = Binding::create(o, with_start_);
  ASSERT_FALSE(b);
  EXPECT_NE(b.error().find("missing.points.json: cannot open"), std::string::npos) << b.error();
  fs::create_directories(dir_ / "room.points.json");
  auto c = Binding::create(options(), with_start_);
  ASSERT_FALSE(c);
  EXPECT_NE(c.error().find("room.points.json: is a directory"), std::string::npos) << c.error();
}

TEST_F(BindingFiles, WritesTheFlownPath) {
  auto b = Binding::create(options(), with_start_);
  ASSERT_TRUE(b) << b.error();
  (*b)->flight().move_to({{2, 2, 1.5}, 0}, 1'000'000, "go");
  ASSERT_TRUE((*b)->write_flown(dir_ / "flown.csv", dir_ / "flown.ply"));
  std::ifstream csv(dir_ / "flown.csv");
  std::string header, first, second;
  std::getline(csv, header);
  std::getline(csv, first);
  std::getline(csv, second);
  EXPECT_EQ(header, "t,x,y,z,yaw,maneuver");
  EXPECT_EQ(first, "0,1.0000,2.0000,1.5000,0.0000,");
  EXPECT_EQ(second, "1,2.0000,2.0000,1.5000,0.0000,go");
  EXPECT_FALSE((*b)->write_flown(dir_ / "no" / "such" / "dir.csv", dir_ / "x.ply"));
}

}  // namespace
}  // namespace manobra::planning
