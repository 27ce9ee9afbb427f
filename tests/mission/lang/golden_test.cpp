// Golden .log files: each golden/<name>.mis loads to exactly the lines of golden/<name>.log.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "lang_test_util.h"

namespace manobra::mission::test {
namespace {

namespace fs = std::filesystem;

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

TEST(Golden, LogsMatchByteForByte) {
  const fs::path dir = MANOBRA_GOLDEN_DIR;
  int compared = 0;
  for (const auto& e : fs::directory_iterator(dir)) {
    if (e.path().extension() != ".log") continue;
    const fs::path mission = fs::path(e.path()).replace_extension(".mis");
    SCOPED_TRACE(mission.string());
    ASSERT_TRUE(fs::exists(mission));
    LoadOptions o;
    o.display_name = mission.filename().string();
    const auto r = load_mission_file(mission, builtins(), dir, o);
    EXPECT_EQ(all_lines(r), slurp(e.path()));
    ++compared;
  }
  EXPECT_GE(compared, 3);
}

}  // namespace
}  // namespace manobra::mission::test
