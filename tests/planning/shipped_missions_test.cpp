// The shipped missions of missions/planning/ loaded with the real registries and run over the
// shipped maps of maps/, in simulated time, to their expected ends. Flown paths are re-checked
// with FCL alone.
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <map>
#include <optional>
#include <sstream>
#include <variant>

#include "manobra/mission/engine.h"
#include "manobra/mission/loader.h"
#include "manobra/mission/services.h"
#include "manobra/mission/trace.h"
#include "manobra/planning/binding.h"
#include "manobra/planning/register.h"
#include "manobra/planning/world_space.h"
#include "room_fixture.h"

namespace manobra::planning {
namespace {

namespace fs = std::filesystem;

const fs::path kSource = MANOBRA_SOURCE_DIR;

/// The trace identities of the shipped missions (see trace_id).
const std::map<std::string, std::string> kPinned = {
    {"warehouse", "58cce881e4b43c2b"},       {"forest_events", "5ec66931ed8832a7"},
    {"forest_scenario", "fe1d862b7472eddd"}, {"forest", "540ed6fd1194f0ef"},
    {"urban", "cbcc0b0947453523"},           {"geb079", "d8af515349e82f17"},
    {"tunnel", "d131fd51df48740b"},
};

struct ShippedRun {
  mission::RunResult result;
  std::vector<mission::Event> events;
  std::string jsonl;
};

ShippedRun run_bound(const std::string& mission, const BindingOptions& options) {
  mission::Registry registry;
  EXPECT_EQ(mission::register_builtins(registry), mission::RegisterStatus::Ok);
  EXPECT_EQ(register_planning(registry), mission::RegisterStatus::Ok);
  const auto loaded = mission::load_mission_file(kSource / "missions/planning" / mission, registry);
  EXPECT_EQ(loaded.status, mission::LoadStatus::Ok)
      << (loaded.diagnostics.empty() ? "" : mission::format_diagnostic(loaded.diagnostics[0]));
  ShippedRun out;
  if (!loaded.mission) return out;
  auto binding = Binding::create(options, *loaded.mission);
  EXPECT_TRUE(binding) << (binding ? "" : binding.error());
  if (!binding) return out;
  mission::Services services;
  (*binding)->provide(services);
  mission::RunOptions run_options;  // as `manobra run` by default: 10 ms steps, seed 0
  run_options.until = 600'000'000;
  run_options.services = &services;
  testing::Recorded rec = testing::record_run(*loaded.mission, run_options);
  out.result = rec.result;
  out.events = std::move(rec.events);
  out.jsonl = std::move(rec.jsonl);
  Path flown;
  for (const FlownSample& s : (*binding)->flight().flown()) flown.push_back(s.pose);
  EXPECT_GT(flown.size(), 1U);
  EXPECT_TRUE(path_free_exact((*binding)->world().checker(), flown, 0.05));
  // Every plan's path is free by FCL: its reported clearance is never negative, and the
  // simplified path never longer than the planner's.
  for (const auto& e : out.events) {
    if (e.event != "plan") continue;
    std::optional<double> raw, length;
    for (const auto& f : e.fields) {
      const double* v = std::get_if<double>(&f.value);
      if (v == nullptr) continue;
      if (f.key == "min_clearance") {
        EXPECT_GE(*v, 0.0) << mission << " " << e.maneuver;
      }
      if (f.key == "raw_length") raw = *v;
      if (f.key == "length") length = *v;
    }
    EXPECT_TRUE(raw && length) << mission << " " << e.maneuver;
    if (raw && length) {
      EXPECT_LE(*length, *raw + 1e-6) << mission << " " << e.maneuver;
    }
  }
  return out;
}

ShippedRun run_shipped(const std::string& mission, const std::string& map,
                       std::vector<std::string> events = {},
                       std::optional<fs::path> scenario = std::nullopt) {
  BindingOptions options;
  options.map = kSource / "maps" / map;
  options.events = std::move(events);
  options.scenario = std::move(scenario);
  return run_bound(mission, options);
}

/// The trace's identity (FNV-1a 64 as hex). The shipped missions' traces are pinned: a change of
/// layout must leave them byte-identical; a change of behaviour updates the pin on purpose.
/// The source directory reads as "<source>" (mission_start names the mission file by its path),
/// so that the identity does not depend on where the repository was cloned.
std::string trace_id(const ShippedRun& r) {
  std::string text = r.jsonl;
  const std::string source = kSource.string();
  for (auto at = text.find(source); at != std::string::npos; at = text.find(source, at))
    text.replace(at, source.size(), "<source>");
  std::uint64_t h = 0xcbf29ce484222325ull;
  for (const unsigned char c : text) {
    h ^= c;
    h *= 0x100000001b3ull;
  }
  char out[17];
  std::snprintf(out, sizeof out, "%016llx", static_cast<unsigned long long>(h));
  return out;
}

int count(const ShippedRun& r, std::string_view event, std::string_view maneuver = {}) {
  int n = 0;
  for (const auto& e : r.events) {
    n += e.event == event && (maneuver.empty() || e.maneuver == maneuver) ? 1 : 0;
  }
  return n;
}

bool visited(const ShippedRun& r, std::string_view maneuver) {
  for (const auto& m : r.result.visited) {
    if (m == maneuver) return true;
  }
  return false;
}

/// When `var` was first set to `value` (s), or -1.
double first_set(const ShippedRun& r, std::string_view var, std::string_view value) {
  for (const auto& e : r.events) {
    if (e.event == "var_set" && e.var == var && e.value == value) {
      return static_cast<double>(e.t) / 1e6;
    }
  }
  return -1;
}

double arrival(const ShippedRun& r, std::string_view maneuver, int nth = 0) {
  for (const auto& e : r.events) {
    if (e.event == "arrived" && e.maneuver == maneuver && nth-- == 0) {
      return static_cast<double>(e.t) / 1e6;
    }
  }
  return -1;
}

TEST(ShippedMissions, WarehousePatrolSweepsTwoAislesWithSuctionAndComesHome) {
  const ShippedRun r = run_shipped("warehouse_patrol.mis", "warehouse.bt");
  EXPECT_EQ(trace_id(r), kPinned.at("warehouse"));
  EXPECT_EQ(r.result.outcome, mission::RunOutcome::Completed) << r.result.message;
  for (const char* m : {"to_aisle", "aisle_1", "aisle_1/suction_on", "turn", "aisle_2",
                        "aisle_2/suction_on", "out", "home"}) {
    EXPECT_TRUE(visited(r, m)) << m;
  }
  EXPECT_EQ(count(r, "arrived", "to_aisle"), 3);
  EXPECT_EQ(count(r, "arrived", "aisle_1"), 1);
  EXPECT_EQ(count(r, "arrived", "turn"), 1);
  EXPECT_EQ(count(r, "arrived", "home"), 3);
  EXPECT_EQ(count(r, "plan_failed"), 0);
  EXPECT_EQ(count(r, "collision"), 0);
  // Suction runs while sweeping aisle 1: on at 4 s into it.
  const double on = first_set(r, "suction", "1");
  EXPECT_GT(on, arrival(r, "to_aisle", 2));
  EXPECT_LT(on, arrival(r, "aisle_1"));
}

TEST(ShippedMissions, ForestTransitReplansAndDetoursAroundObstacles) {
  const std::vector<std::string> events = {"t=8 box=19.5,19.5,3.4,2,2,2",
                                           "t=31 box=25.1,45.7,15.6,2,2,2"};
  const ShippedRun r = run_shipped("forest_transit.mis", "forest.bt", events);
  EXPECT_EQ(trace_id(r), kPinned.at("forest_events"));
  EXPECT_EQ(r.result.outcome, mission::RunOutcome::Completed) << r.result.message;
  EXPECT_EQ(count(r, "replan", "to_clearing"), 1);
  EXPECT_TRUE(visited(r, "detour"));
  EXPECT_EQ(count(r, "arrived", "detour"), 1);
  EXPECT_EQ(count(r, "collision"), 0);
  // The same run again gives the same trace, byte for byte.
  EXPECT_EQ(run_shipped("forest_transit.mis", "forest.bt", events).jsonl, r.jsonl);
}

TEST(ShippedMissions, ForestTransitScenarioFileReplansAndDetours) {
  // The shipped scenario: the two boxes of the test above, and a sphere off the route that
  // appears and vanishes again. The run replans and detours as with the --event boxes.
  const ShippedRun r = run_shipped("forest_transit.mis", "forest.bt", {},
                                   kSource / "missions/planning/forest_transit.scenario.yaml");
  EXPECT_EQ(trace_id(r), kPinned.at("forest_scenario"));
  EXPECT_EQ(r.result.outcome, mission::RunOutcome::Completed) << r.result.message;
  EXPECT_EQ(count(r, "obstacle"), 4);  // the sphere added and removed, both boxes added
  EXPECT_EQ(count(r, "replan", "to_clearing"), 1);
  EXPECT_TRUE(visited(r, "detour"));
  EXPECT_EQ(count(r, "arrived", "detour"), 1);
  EXPECT_EQ(count(r, "collision"), 0);
}

TEST(ShippedMissions, ForestTransitWithoutObstaclesFliesStraightOn) {
  const ShippedRun r = run_shipped("forest_transit.mis", "forest.bt");
  EXPECT_EQ(trace_id(r), kPinned.at("forest"));
  EXPECT_EQ(r.result.outcome, mission::RunOutcome::Completed) << r.result.message;
  EXPECT_EQ(count(r, "replan"), 0);
  EXPECT_FALSE(visited(r, "detour"));
  EXPECT_EQ(count(r, "arrived", "to_goal"), 1);
}

TEST(ShippedMissions, UrbanSurveyRunsRouteAndPayloadInParallel) {
  const ShippedRun r = run_shipped("urban_survey.mis", "urban.bt");
  EXPECT_EQ(trace_id(r), kPinned.at("urban"));
  EXPECT_EQ(r.result.outcome, mission::RunOutcome::Completed) << r.result.message;
  for (const char* m : {"out", "back", "standby", "record", "wait_corner", "drop", "rearm"}) {
    EXPECT_TRUE(visited(r, m)) << m;
  }
  EXPECT_EQ(count(r, "collision"), 0);
  // The camera records on the way into the crossroads, the payload drops on the way to the
  // north-east crossing, both while the route sequence is still flying its waypoints.
  const double camera_on = first_set(r, "camera", "1");
  const double dropped = first_set(r, "payload", "1");
  EXPECT_GT(camera_on, 0);
  EXPECT_LT(camera_on, arrival(r, "out", 0));
  EXPECT_GT(dropped, arrival(r, "out", 1));
  EXPECT_LT(dropped, arrival(r, "out", 2));
}

TEST(ShippedMissions, Geb079CorridorOverTheRealMap) {
  // The real corridor map lives outside the repository (../shared/maps/); its points and the
  // vehicle are shipped.
  const fs::path map = kSource.parent_path() / "shared/maps/geb079.bt";
  if (!fs::exists(map)) GTEST_SKIP() << map << " is absent: the real corridor map is not shipped";
  BindingOptions options;
  options.map = map;
  options.vehicle = (kSource / "missions/planning/geb079_drone.yaml").string();
  options.points = kSource / "maps/geb079.points.json";
  const ShippedRun r = run_bound("geb079_corridor.mis", options);
  EXPECT_EQ(trace_id(r), kPinned.at("geb079"));
  EXPECT_EQ(r.result.outcome, mission::RunOutcome::Completed) << r.result.message;
  for (const char* m : {"approach", "traverse", "return"}) EXPECT_TRUE(visited(r, m)) << m;
  EXPECT_EQ(count(r, "arrived"), 3);
  EXPECT_EQ(count(r, "plan_failed"), 0);
  EXPECT_EQ(count(r, "collision"), 0);
}

TEST(ShippedMissions, TunnelInspectionCompletes) {
  const ShippedRun r = run_shipped("tunnel_inspection.mis", "tunnel.bt");
  EXPECT_EQ(trace_id(r), kPinned.at("tunnel"));
  EXPECT_EQ(r.result.outcome, mission::RunOutcome::Completed) << r.result.message;
  EXPECT_EQ(count(r, "collision"), 0);
}

}  // namespace
}  // namespace manobra::planning
