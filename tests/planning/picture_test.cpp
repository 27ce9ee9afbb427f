// The run picture: projections of a real map, PNG and SVG files from one drawing, errors, and
// the picture data a bound run leaves (planned and flown paths, events, points).
#include "manobra/planning/picture.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <memory>
#include <optional>

#include "manobra/planning/binding.h"
#include "manobra/planning/register.h"
#include "room_fixture.h"
#include "temp_dir.h"

namespace manobra::planning {
namespace {

namespace fs = std::filesystem;

using test::slurp;

class PictureTest : public ::testing::Test {
 protected:
  /// The room (walls, roof, a wall at x = 5 with a door) and a path through the door.
  PictureInput room_picture() {
    PictureInput in;
    in.title = "room";
    in.map = world_.checker();
    in.start = {{2, 2, 1.5}, 0};
    in.planned.push_back({"go", {{2, 2, 1.5}, {5, 4.6, 1.5}, {8, 2, 1.5}}});
    in.flown.push_back({"go", {{2, 2, 1.5}, {3.5, 3.3, 1.5}, {5, 4.6, 1.5}}});
    in.flown.push_back({"back", {{5, 4.6, 1.5}, {8, 2, 1.5}}});
    in.obstacles.push_back({world::Obstacle::box({7, 4, 1.5}, {1, 1, 1}), 3'000'000, 9'000'000});
    in.obstacles.push_back({world::Obstacle::sphere({8, 5, 1.5}, 0.4), 4'000'000, std::nullopt});
    in.points.push_back({{9, 1, 1}, "far_corner"});
    in.events.push_back({{5, 4.6, 1.5}, "t=3 s added"});
    return in;
  }

  /// Flies `mission_text` from (2, 2, 1.5) over the room saved as a map file, `events` dropped
  /// in on the way; returns the run's outcome and leaves the binding in `bound_`.
  mission::RunOutcome fly_in_room(const std::string& mission_text,
                                  std::vector<std::string> events = {}) {
    EXPECT_TRUE(testing::room_map().save(dir_ / "room.bt"));
    mission::Registry registry;
    EXPECT_EQ(mission::register_builtins(registry), mission::RegisterStatus::Ok);
    EXPECT_EQ(register_planning(registry), mission::RegisterStatus::Ok);
    auto loaded = mission::load_mission_text(mission_text, registry);
    EXPECT_TRUE(loaded.mission);
    if (!loaded.mission) return mission::RunOutcome::Failed;
    model_ = std::move(*loaded.mission);
    BindingOptions o;
    o.map = dir_ / "room.bt";
    o.start = "2,2,1.5";
    o.events = std::move(events);
    auto b = Binding::create(o, *model_);
    EXPECT_TRUE(b) << b.error();
    if (!b) return mission::RunOutcome::Failed;
    bound_ = std::move(*b);
    mission::Services services;
    bound_->provide(services);
    mission::RunOptions run;
    run.services = &services;
    run.until = 60'000'000;
    return testing::record_run(*model_, run).result.outcome;
  }

  world::World world_ = testing::room();
  test::TempDir dir_{"picture"};
  std::optional<mission::MissionModel> model_;
  std::unique_ptr<Binding> bound_;
};

TEST_F(PictureTest, TopViewShowsWallsDarkAndTheFloorLightBelowTheRoof) {
  const PictureInput in = room_picture();
  const Projection p = project_top(in, 1000);
  ASSERT_GT(p.width, 0);
  EXPECT_DOUBLE_EQ(p.cell_x, 0.1);  // the map's resolution: 1000 cells would be finer
  // The band flown in (every path at z = 1.5), widened by the vehicle's size, 0.5 m at least.
  const double margin = std::max(0.5, 2 * in.map->shape().bounding_radius());
  EXPECT_NEAR(p.cut, 1.5 + margin, 1e-9);
  EXPECT_NEAR(p.band_low, 1.5 - margin, 1e-9);
  const auto cell = [&p](double x, double y) {
    return p.at(static_cast<int>((x - p.x0) / p.cell_x), static_cast<int>((y - p.y0) / p.cell_y));
  };
  EXPECT_GT(cell(5.0, 2.0), 0.9f);  // the dividing wall reaches the cut
  EXPECT_LT(cell(2.0, 2.0), 0.2f);  // the floor, seen through the cut below the roof
  EXPECT_GE(cell(2.0, 2.0), 0.0f);
  EXPECT_LT(cell(5.0, 4.6), 0.2f);   // the door: floor again
  EXPECT_GT(cell(10.2, 3.0), 0.9f);  // the outer wall
}

TEST_F(PictureTest, TopViewShowsTheBandFlownInNotALintelAboveIt) {
  // A lintel over the door from z = 2.3 m up to the roof: above the band of a path at 1.5 m.
  world::Map map = testing::room_map();
  map.set_box(world::Aabb{world::Point(4.8, 4, 2.3), world::Point(5.2, 5.2, 3)},
              world::Occupancy::Occupied);
  map.prune();
  auto w = world::World::create(std::make_shared<world::Map>(std::move(map)),
                                world_.checker().vehicle());
  ASSERT_TRUE(w) << w.error();
  PictureInput in = room_picture();
  in.map = w->checker();
  const Projection p = project_top(in, 1000);
  const auto cell = [&p](double x, double y) {
    return p.at(static_cast<int>((x - p.x0) / p.cell_x), static_cast<int>((y - p.y0) / p.cell_y));
  };
  EXPECT_LT(p.cut, 2.3);
  EXPECT_GE(cell(5.0, 4.6), 0.0f);  // the floor under the door, not the lintel over it
  EXPECT_LT(cell(5.0, 4.6), 0.1f);
  EXPECT_GT(cell(5.0, 2.0), 0.9f);  // the wall beside it still reaches the band's top
  // A path flown just under the lintel takes it into the band.
  in.flown.push_back({"high", {{5, 4.6, 2.0}}});
  const Projection high = project_top(in, 1000);
  EXPECT_GT(high.at(static_cast<int>((5.0 - high.x0) / high.cell_x),
                    static_cast<int>((4.6 - high.y0) / high.cell_y)),
            0.5f);
}

TEST_F(PictureTest, SideViewShowsFloorAndRoofAlongThePath) {
  const PictureInput in = room_picture();
  const auto spine = side_spine(in);
  ASSERT_EQ(spine.size(), 4U);  // flown paths joined, the shared point once
  const Projection p = project_side(in, spine, 1000);
  ASSERT_GT(p.width, 0);
  const int mid = p.width / 2;
  const auto row = [&p](double z) { return static_cast<int>((z - p.y0) / p.cell_y); };
  EXPECT_GT(p.at(mid, row(-0.25)), 0.9f);  // the floor, right under the path
  EXPECT_GT(p.at(mid, row(3.25)), 0.9f);   // the roof
  EXPECT_LT(p.at(mid, row(1.5)), 0.0f);    // free at the path's height in the door
}

TEST_F(PictureTest, PngAndSvgAreWrittenDeterministically) {
  const PictureInput in = room_picture();
  ASSERT_TRUE(write_picture(in, dir_ / "a.png"));
  ASSERT_TRUE(write_picture(in, dir_ / "b.png"));
  const std::string png = slurp(dir_ / "a.png");
  ASSERT_GT(png.size(), 1000U);
  EXPECT_EQ(png.substr(0, 8), "\x89PNG\r\n\x1a\n");
  EXPECT_EQ(png, slurp(dir_ / "b.png"));
  ASSERT_TRUE(write_picture(in, dir_ / "a.svg"));
  const std::string svg = slurp(dir_ / "a.svg");
  EXPECT_NE(svg.find("<svg"), std::string::npos);
  EXPECT_NE(svg.find("width=\"1400"), std::string::npos);
}

TEST_F(PictureTest, ATitleThatIsNotUtf8IsDrawnEscapedAndTheRestStillDrawn) {
  // cairo stops drawing at text that is not UTF-8: the byte is drawn as \xE9 instead, so the
  // picture is the one of the escaped title.
  PictureInput in = room_picture();
  in.title = "caf\xe9 run";
  ASSERT_TRUE(write_picture(in, dir_ / "latin.png"));
  in.title = "caf\\xE9 run";
  ASSERT_TRUE(write_picture(in, dir_ / "escaped.png"));
  EXPECT_EQ(slurp(dir_ / "latin.png"), slurp(dir_ / "escaped.png"));
}

TEST_F(PictureTest, AMapLessPictureStillDrawsThePaths) {
  PictureInput in = room_picture();
  in.map.reset();
  EXPECT_TRUE(write_picture(in, dir_ / "no_map.png"));
  EXPECT_EQ(project_top(in, 100).width, 0);
}

TEST_F(PictureTest, NothingFlownNorPlannedStillDraws) {
  PictureInput in = room_picture();
  in.planned.clear();
  in.flown = {{"go", {{2, 2, 1.5}}}};
  EXPECT_TRUE(side_spine(in).empty());
  EXPECT_TRUE(write_picture(in, dir_ / "empty.png"));
  EXPECT_TRUE(write_picture(in, dir_ / "empty.svg"));
}

TEST_F(PictureTest, BadExtensionAndUnwritablePathAreErrors) {
  const PictureInput in = room_picture();
  auto jpg = write_picture(in, dir_ / "a.jpg");
  ASSERT_FALSE(jpg);
  EXPECT_EQ(jpg.error(), (dir_ / "a.jpg").string() + ": a picture is .png or .svg");
  for (const char* name : {"missing/a.png", "missing/a.svg"}) {
    auto w = write_picture(in, dir_ / name);
    ASSERT_FALSE(w) << name;
    EXPECT_NE(w.error().find((dir_ / name).string() + ": cannot write"), std::string::npos)
        << w.error();
  }
}

TEST_F(PictureTest, BoundRunLeavesPlannedFlownEventsAndPoints) {
  dir_.write("room.points.json", R"({"points": {"far_corner": [9, 1, 1]}})");
  ASSERT_EQ(fly_in_room(R"(<MMAN="go">
  <MAC="goto" X="3.5" Y="4.5" Z="1.5" SPEED="2"></MAC>
  <TTRANS="failed" JPM="ABORT">
  <TTRANS="done" JPM="END">
</MMAN>)",
                        {"t=0.5 box=2,5,1.5,0.5,0.5,0.5", "t=1 remove box=2,5,1.5,0.5,0.5,0.5",
                         "t=500 box=2,5,1.5,0.5,0.5,0.5"}),
            mission::RunOutcome::Completed);
  const PictureInput in = bound_->picture("room run");
  EXPECT_EQ(in.title, "room run");
  ASSERT_TRUE(in.map);
  EXPECT_EQ(in.map->obstacle_count(), 0U);
  ASSERT_EQ(in.planned.size(), 1U);
  EXPECT_EQ(in.planned[0].maneuver, "go");
  EXPECT_TRUE(in.planned[0].points.back().isApprox(Eigen::Vector3d(3.5, 4.5, 1.5)));
  ASSERT_EQ(in.flown.size(), 1U);
  EXPECT_EQ(in.flown[0].maneuver, "go");
  EXPECT_TRUE(in.flown[0].points.front().isApprox(Eigen::Vector3d(2, 2, 1.5)));
  EXPECT_TRUE(in.flown[0].points.back().isApprox(Eigen::Vector3d(3.5, 4.5, 1.5)));
  for (std::size_t i = 1; i < in.flown[0].points.size(); ++i) {
    EXPECT_GT((in.flown[0].points[i] - in.flown[0].points[i - 1]).norm(), 1e-9);
  }
  // The box added at 0.5 s and removed at 1 s; the one due at 500 s never happened.
  ASSERT_EQ(in.obstacles.size(), 1U);
  EXPECT_EQ(in.obstacles[0].added, 500'000);
  EXPECT_EQ(in.obstacles[0].removed, 1'000'000);
  ASSERT_EQ(in.events.size(), 2U);
  EXPECT_EQ(in.events[0].label, "t=0.5 s added");
  EXPECT_EQ(in.events[1].label, "t=1 s removed");
  ASSERT_EQ(in.points.size(), 1U);
  EXPECT_EQ(in.points[0].label, "far_corner");
  EXPECT_TRUE(write_picture(in, dir_ / "run.png"));
}

TEST_F(PictureTest, AGoalThatCouldNotBeReachedIsMarkedWithWhy) {
  // The first goal lies inside the dividing wall; the second, on this side of it, is reached.
  ASSERT_EQ(fly_in_room(R"(<MMAN="wall">
  <MAC="goto" X="5" Y="2" Z="1.5" SPEED="2"></MAC>
  <TTRANS="failed" JPM="door">
  <TTRANS="done" JPM="END">
</MMAN>
<MMAN="door">
  <MAC="goto" X="3.5" Y="4.5" Z="1.5" SPEED="2"></MAC>
  <TTRANS="failed" JPM="ABORT">
  <TTRANS="done" JPM="END">
</MMAN>)"),
            mission::RunOutcome::CompletedWithFailures);
  const PictureInput in = bound_->picture("room run");
  ASSERT_EQ(in.failed.size(), 1U);
  EXPECT_TRUE(in.failed[0].at.isApprox(Eigen::Vector3d(5, 2, 1.5)));
  EXPECT_EQ(in.failed[0].label, "t=0.01 s: the goal pose is in collision or outside the pla…");
  ASSERT_EQ(in.planned.size(), 1U);  // only the leg that was flown
  // The mark is drawn: the same picture without it differs.
  EXPECT_TRUE(write_picture(in, dir_ / "failed.png"));
  PictureInput unmarked = in;
  unmarked.failed.clear();
  EXPECT_TRUE(write_picture(unmarked, dir_ / "unmarked.png"));
  EXPECT_NE(slurp(dir_ / "failed.png"), slurp(dir_ / "unmarked.png"));
}

}  // namespace
}  // namespace manobra::planning
