// Every mission shipped under missions/ checks against the real registries.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <set>

#include "lang_test_util.h"

namespace manobra::mission::test {
namespace {

namespace fs = std::filesystem;

const fs::path kMissions = fs::path(MANOBRA_SOURCE_DIR) / "missions";

/// The registries a user's `manobra check` uses. The planning module adds its actions and
/// transitions here once it is linked.
const Registry& real_registry() {
  return builtins();
}

/// Registered by the planning module: unknown (<R>) until it is linked.
const std::set<std::string, std::less<>> kPlanningNames = {
    "straight", "recta", "curve", "curva", "tunnel", "túnel", "goto", "low_light"};

bool registry_has(std::string_view name) {
  return real_registry().find_action(name) || real_registry().find_transition(name);
}

bool is_unregistered_planning_name(const Diagnostic& d) {
  if (d.code != Code::R) return false;
  for (const std::string_view prefix : {"unknown action \"", "unknown transition \""}) {
    if (!d.message.starts_with(prefix)) continue;
    const auto rest = std::string_view(d.message).substr(prefix.size());
    const auto name = rest.substr(0, rest.find('"'));
    if (registry_has(name)) return false;
    return kPlanningNames.count(name) > 0;
  }
  return false;
}

std::vector<fs::path> top_missions() {
  std::vector<fs::path> out;
  for (const auto& e : fs::directory_iterator(kMissions))
    if (e.is_regular_file() && e.path().extension() == ".mis") out.push_back(e.path());
  std::sort(out.begin(), out.end());
  return out;
}

TEST(Missions, EveryShippedMissionChecks) {
  const auto files = top_missions();
  ASSERT_GE(files.size(), 4u);
  std::set<std::string> included;
  for (const auto& file : files) {
    SCOPED_TRACE(file.string());
    const auto r = load_mission_file(file, real_registry());
    bool needs_planning = false;
    for (const auto& d : r.diagnostics) {
      EXPECT_TRUE(is_unregistered_planning_name(d)) << format_diagnostic(d);
      needs_planning = true;
    }
    if (!needs_planning) {
      ASSERT_EQ(r.status, LoadStatus::Ok);
      const MissionModel& mm = *r.mission;
      for (const auto& v : mm.variables) included.insert(mm.files.at(v.where.file));
      for (const auto& m : mm.maneuvers) included.insert(mm.files.at(m.where.file));
      for (const auto& a : mm.actions) included.insert(mm.files.at(a.where.file));
      for (const auto& t : mm.transitions) included.insert(mm.files.at(t.where.file));
    }
  }
  // Included fragments are checked through the missions that include them.
  for (const auto& e : fs::recursive_directory_iterator(kMissions / "include")) {
    if (!e.is_regular_file()) continue;
    const auto rel = e.path().lexically_relative(kMissions).generic_string();
    EXPECT_TRUE(included.count(rel)) << rel << " is included by no clean mission";
  }
}

TEST(Missions, TheDesignNotesExamplesAreThere) {
  for (const char* name :
       {"vacuum_robot.mis", "industrial_robot.mis", "low_light.mis", "includes.mis"})
    EXPECT_TRUE(fs::exists(kMissions / name)) << name;
  const auto vacuum = load_mission_file(kMissions / "vacuum_robot.mis", real_registry());
  ASSERT_EQ(vacuum.status, LoadStatus::Ok);
  // Low-level parallelism: one maneuver with two actions.
  EXPECT_EQ(vacuum.mission->maneuvers[vacuum.mission->sequences[0].init].actions.size(), 2u);
  const auto robot = load_mission_file(kMissions / "industrial_robot.mis", real_registry());
  ASSERT_EQ(robot.status, LoadStatus::Ok);
  EXPECT_EQ(robot.mission->sequences.size(), 2u);  // high-level parallelism
}

}  // namespace
}  // namespace manobra::mission::test
