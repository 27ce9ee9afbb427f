// Every shipped mission checks clean with the registries a user's `manobra check` has (mission's
// built-ins and the planning module). Fragments under missions/include/ are checked through the
// missions that include them.
#include <algorithm>
#include <vector>

#include "cli_test_util.h"

namespace manobra::cli::test {
namespace {

using ShippedMissions = CliTest;

std::vector<fs::path> shipped_missions() {
  const fs::path root = fs::path(MANOBRA_SOURCE_DIR) / "missions";
  std::vector<fs::path> files;
  for (const auto& e : fs::recursive_directory_iterator(root)) {
    if (!e.is_regular_file() || e.path().extension() != ".mis") continue;
    if (fs::relative(e.path(), root).begin()->string() == "include") continue;
    files.push_back(e.path());
  }
  std::sort(files.begin(), files.end());
  return files;
}

TEST_F(ShippedMissions, EveryOneChecksClean) {
  const auto files = shipped_missions();
  ASSERT_GE(files.size(), 8u) << "the seed examples and the planning missions";
  for (const auto& file : files) {
    const auto r = run("check '" + file.string() + "' --log '" + (dir_ / "m.log").string() + "'");
    EXPECT_EQ(r.exit, 0) << file << "\n" << r.err;
    EXPECT_EQ(slurp(dir_ / "m.log"), "") << file;
    EXPECT_NE(r.out.find(": ok ("), std::string::npos) << file << "\n" << r.out;
  }
}

/// Every shipped planning mission with the map its header names passes the feasibility check
/// with every leg planned: no error (the warnings it has are listed in docs/language.md).
TEST_F(ShippedMissions, EveryPlanningMissionChecksCleanAgainstItsMapWithPlan) {
  const fs::path source = MANOBRA_SOURCE_DIR;
  const std::vector<std::pair<std::string, std::string>> missions = {
      {"forest_transit.mis", "--map '" + (source / "maps/forest.bt").string() + "'"},
      {"tunnel_inspection.mis", "--map '" + (source / "maps/tunnel.bt").string() + "'"},
      {"urban_survey.mis", "--map '" + (source / "maps/urban.bt").string() + "'"},
      {"warehouse_patrol.mis", "--map '" + (source / "maps/warehouse.bt").string() + "'"},
      {"geb079_corridor.mis",
       "--map '" + (source.parent_path() / "shared/maps/geb079.bt").string() + "' --vehicle '" +
           (source / "missions/planning/geb079_drone.yaml").string() + "' --points '" +
           (source / "maps/geb079.points.json").string() + "'"}};
  std::size_t checked = 0;
  for (const auto& [mission, world] : missions) {
    if (mission == "geb079_corridor.mis" &&
        !fs::exists(source.parent_path() / "shared/maps/geb079.bt"))
      continue;  // the real corridor map is not shipped
    const fs::path file = source / "missions/planning" / mission;
    const auto r = run("check '" + file.string() + "' --plan " + world + " --log '" +
                       (dir_ / "m.log").string() + "'");
    EXPECT_EQ(r.exit, 0) << mission << "\n" << r.err;
    EXPECT_EQ(slurp(dir_ / "m.log").find('<'), std::string::npos) << mission << "\n" << r.err;
    EXPECT_NE(r.out.find(" planned)"), std::string::npos) << mission << "\n" << r.out;
    ++checked;
  }
  EXPECT_GE(checked, 4U);
}

}  // namespace
}  // namespace manobra::cli::test
