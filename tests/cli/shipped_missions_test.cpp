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

}  // namespace
}  // namespace manobra::cli::test
