// Vehicle defaults and the vehicle file, including every error it reports.
#include <gtest/gtest.h>
#include <manobra/world/vehicle.h>
#include <sys/stat.h>

#include "temp_dir.h"
#include "test_maps.h"

namespace manobra::world {
namespace {

TEST(Vehicle, DefaultsPerKind) {
  for (VehicleKind k :
       {VehicleKind::Multirotor, VehicleKind::Auv, VehicleKind::FixedWing, VehicleKind::Ground}) {
    const Vehicle v = Vehicle::defaults(k);
    EXPECT_EQ(v.kind, k);
    EXPECT_GT(v.max_speed, 0.0);
    EXPECT_GT(v.collision_shape().bounding_radius(), v.shape.bounding_radius());
    EXPECT_EQ(v.unknown, UnknownSpace::Occupied);
    EXPECT_EQ(parse_vehicle_kind(to_string(k)), k);
  }
  EXPECT_EQ(Vehicle::defaults(VehicleKind::Auv).shape.type, ShapeType::Capsule);
  EXPECT_GT(Vehicle::defaults(VehicleKind::FixedWing).min_turn_radius, 0.0);
}

TEST(Vehicle, BoundingRadiusAndInflation) {
  Shape box = Shape::box(Eigen::Vector3d(2, 2, 1));
  EXPECT_DOUBLE_EQ(box.bounding_radius(), 1.5);
  EXPECT_DOUBLE_EQ(box.inflated(0.5).bounding_radius(), std::sqrt(9 + 9 + 4) / 2);
  Shape capsule = Shape::capsule(0.5, 2.0, false);
  EXPECT_DOUBLE_EQ(capsule.bounding_radius(), 1.5);
  EXPECT_DOUBLE_EQ(capsule.inflated(0.1).bounding_radius(), 1.6);
  Shape cylinder = Shape::cylinder(0.3, 0.8, true);
  EXPECT_DOUBLE_EQ(cylinder.bounding_radius(), 0.5);
}

TEST(Vehicle, ParsesAFile) {
  auto v = parse_vehicle(R"(name: inspector
kind: auv
shape: {type: cylinder, radius: 0.3, length: 1.5}
max_speed: 2.5
climb_rate: 0.4
dive_rate: 0.6
min_turn_radius: 4
safety_margin: 0.25
unknown: free
)",
                         "inspector.yaml");
  ASSERT_TRUE(v) << support::format_errors(v.error());
  EXPECT_EQ(v->name, "inspector");
  EXPECT_EQ(v->kind, VehicleKind::Auv);
  EXPECT_EQ(v->shape.type, ShapeType::Cylinder);
  EXPECT_DOUBLE_EQ(v->shape.radius, 0.3);
  EXPECT_DOUBLE_EQ(v->shape.length, 1.5);
  EXPECT_DOUBLE_EQ(v->max_speed, 2.5);
  EXPECT_DOUBLE_EQ(v->min_turn_radius, 4);
  EXPECT_DOUBLE_EQ(v->safety_margin, 0.25);
  EXPECT_EQ(v->unknown, UnknownSpace::Free);
}

TEST(Vehicle, KeysNotGivenKeepTheKindsDefaults) {
  auto v = parse_vehicle("kind: ground\nmax_speed: 0.8\n", "g.yaml");
  ASSERT_TRUE(v);
  const Vehicle d = Vehicle::defaults(VehicleKind::Ground);
  EXPECT_EQ(v->shape.type, d.shape.type);
  EXPECT_DOUBLE_EQ(v->max_speed, 0.8);
  EXPECT_DOUBLE_EQ(v->safety_margin, d.safety_margin);
}

TEST(Vehicle, BoxNeedsThreeSizes) {
  auto v = parse_vehicle("shape:\n  type: box\n  size: [1, 2, 0.5]\n", "b.yaml");
  ASSERT_TRUE(v) << support::format_errors(v.error());
  EXPECT_EQ(v->shape.size, Eigen::Vector3d(1, 2, 0.5));
}

struct BadCase {
  const char* text;
  const char* error;
};

TEST(Vehicle, ErrorsNameFileLineAndColumn) {
  const BadCase cases[] = {
      {"kind: submarine\n",
       "v.yaml:1:7: unknown kind \"submarine\" (multirotor, auv, fixed-wing, ground)"},
      {"kind: auv\nmax_sped: 3\n", "v.yaml:2:1: unknown key \"max_sped\""},
      {"max_speed: fast\n", "v.yaml:1:12: \"max_speed\" must be a number, not \"fast\""},
      {"max_speed: -1\n", "v.yaml:1:12: \"max_speed\" must be > 0, not -1"},
      {"safety_margin: [1]\n", "v.yaml:1:16: \"safety_margin\" must be a number"},
      {"shape:\n  type: cone\n", "v.yaml:2:9: unknown shape \"cone\""},
      {"shape:\n  radius: 1\n", "v.yaml:2:3: \"shape\" needs a \"type\""},
      {"shape: {type: sphere}\n", "v.yaml:1:8: a sphere needs a \"radius\""},
      {"shape: {type: box, size: [1, 2]}\n", "v.yaml:1:26: \"size\" must be [x, y, z]"},
      {"shape: {type: sphere, radius: 1, size: [1, 1, 1]}\n",
       "v.yaml:1:40: a sphere has no \"size\""},
      {"shape: {type: capsule, radius: 0.2}\n", "a capsule needs a \"length\""},
      {"shape: sphere\n", "v.yaml:1:8: \"shape\" must be a mapping"},
      {"unknown: maybe\n", "v.yaml:1:10: \"unknown\" must be occupied or free, not \"maybe\""},
      {"kind: [auv\n", "v.yaml:2:1: "},
      {"- 1\n- 2\n", "v.yaml:1:1: a vehicle file is a mapping"},
      {"", "v.yaml:1:1: empty vehicle file"},
  };
  for (const auto& c : cases) {
    auto v = parse_vehicle(c.text, "v.yaml");
    ASSERT_FALSE(v) << c.text;
    EXPECT_NE(support::format_errors(v.error()).find(c.error), std::string::npos)
        << c.text << " -> " << support::format_errors(v.error());
  }
}

TEST(Vehicle, LoadsShippedVehicles) {
  int n = 0;
  for (const auto& e :
       std::filesystem::directory_iterator(test::source_dir() / "maps" / "vehicles")) {
    auto v = load_vehicle(e.path());
    EXPECT_TRUE(v) << (v ? "" : support::format_errors(v.error()));
    ++n;
  }
  EXPECT_GE(n, 4);
}

TEST(Vehicle, MissingFile) {
  auto v = load_vehicle("/nonexistent/v.yaml");
  ASSERT_FALSE(v);
  EXPECT_EQ(support::format_errors(v.error()),
            "/nonexistent/v.yaml: cannot open the vehicle file: cannot open: No such file or "
            "directory\n");
  // A FIFO is refused at once, never waited on.
  const manobra::test::TempDir dir("vehicle");
  const auto fifo = dir / "fifo.yaml";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  auto f = load_vehicle(fifo);
  ASSERT_FALSE(f);
  EXPECT_NE(f.error().front().message.find("is not a regular file"), std::string::npos);
}

TEST(Vehicle, EveryErrorOfAFileInOnePass) {
  auto v = parse_vehicle(
      "max_speed: -1\nclimb_rate: x\nshape: {type: box, size: [1, 0, 2]}\nbogus: 1\n"
      "max_speed: 2\n",
      "v.yaml");
  ASSERT_FALSE(v);
  // The duplicate key is refused by the tree before anything is read.
  EXPECT_EQ(support::format_errors(v.error()),
            "v.yaml:5:1: duplicate key \"max_speed\" (first at line 1)\n");
  v = parse_vehicle("max_speed: -1\nclimb_rate: x\nshape: {type: box, size: [1, 0, 2]}\nbogus: 1\n",
                    "v.yaml");
  ASSERT_FALSE(v);
  EXPECT_EQ(support::format_errors(v.error()),
            "v.yaml:4:1: unknown key \"bogus\" (expected one of: climb_rate, dive_rate, kind, "
            "max_speed, min_turn_radius, name, safety_margin, shape, unknown)\n"
            "v.yaml:3:30: \"size\" must be > 0, not 0\n"
            "v.yaml:1:12: \"max_speed\" must be > 0, not -1\n"
            "v.yaml:2:13: \"climb_rate\" must be a number, not \"x\"\n");
}

TEST(Vehicle, ClimbAndDiveRatesOfZeroAreRefused) {
  // To the path follower a rate of 0 is no limit at all: a vehicle file writing 0 got unlimited
  // vertical speed without a word.
  const auto v = parse_vehicle("climb_rate: 0\ndive_rate: 0\nmin_turn_radius: 0\n", "v.yaml");
  ASSERT_FALSE(v);
  EXPECT_EQ(support::format_errors(v.error()),
            "v.yaml:1:13: \"climb_rate\" must be > 0, not 0\n"
            "v.yaml:2:12: \"dive_rate\" must be > 0, not 0\n");
  EXPECT_TRUE(parse_vehicle("climb_rate: 0.01\ndive_rate: 0.01\n", "v.yaml"));
}

}  // namespace
}  // namespace manobra::world
