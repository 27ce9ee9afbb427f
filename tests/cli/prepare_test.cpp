// `manobra map prepare` and the cache options of run: the prepared file is written once, found
// again, shared by processes that prepare at once; --no-cache writes nothing; a cache directory
// that cannot be used is a warning and the run goes on.
#include <gtest/gtest.h>

#include "child.h"
#include "cli_test_util.h"
#include "command.h"

namespace manobra::cli::test {
namespace {

const std::string kMap = std::string(MANOBRA_SOURCE_DIR) + "/maps/warehouse.bt";
constexpr const char* kGoto =
    "<MMAN=\"a\">\n<MAC=\"goto\" TARGET=\"aisle_1_start\"></MAC>\n"
    "<TTRANS=\"done\" JPM=\"END\">\n</MMAN>\n";

std::vector<fs::path> files_in(const fs::path& dir, const std::string& extension) {
  std::vector<fs::path> out;
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) return out;
  for (const auto& e : fs::directory_iterator(dir))
    if (e.path().extension() == extension) out.push_back(e.path());
  return out;
}

class Prepare : public CliTest {};

TEST_F(Prepare, WritesOnceThenFindsItUpToDate) {
  const auto first = run("map prepare '" + kMap + "' --cache c");
  ASSERT_EQ(first.exit, 0) << first.err;
  EXPECT_EQ(first.out.rfind("prepared ", 0), 0u) << first.out;
  ASSERT_EQ(files_in(dir_ / "c", ".world").size(), 1u);
  const auto again = run("map prepare '" + kMap + "' --cache c");
  ASSERT_EQ(again.exit, 0) << again.err;
  EXPECT_EQ(again.out.rfind("up to date ", 0), 0u) << again.out;
  // Another vehicle: another prepared file.
  const auto ground = run("map prepare '" + kMap + "' --vehicle ground --cache c");
  ASSERT_EQ(ground.exit, 0) << ground.err;
  EXPECT_EQ(files_in(dir_ / "c", ".world").size(), 2u);
  const auto none = run("map prepare '" + kMap + "' --no-cache");
  EXPECT_EQ(none.exit, 2);
}

TEST_F(Prepare, TwoProcessesAtOnceLeaveOneValidFile) {
  for (int round = 0; round < 3; ++round) {
    const fs::path cache = dir_ / ("c" + std::to_string(round));
    std::vector<std::unique_ptr<manobra::test::Child>> children;
    for (int i = 0; i < 2; ++i) {
      manobra::test::ChildOptions o;
      o.output = dir_ / ("out" + std::to_string(i));
      children.push_back(std::make_unique<manobra::test::Child>(
          std::vector<std::string>{MANOBRA_BIN, "map", "prepare", kMap, "--cache", cache.string()},
          o));
    }
    int written = 0;
    for (int i = 0; i < 2; ++i) {
      const auto e = children[static_cast<std::size_t>(i)]->finish(0, 120.0);
      EXPECT_EQ(e.code, 0);
      const std::string out = slurp(dir_ / ("out" + std::to_string(i)));
      written += out.rfind("prepared ", 0) == 0;
      EXPECT_TRUE(out.rfind("prepared ", 0) == 0 || out.rfind("up to date ", 0) == 0) << out;
    }
    EXPECT_EQ(written, 1);  // the second waited for the first and used its file
    EXPECT_EQ(files_in(cache, ".world").size(), 1u);
    for (const auto& e : fs::directory_iterator(cache))
      EXPECT_TRUE(e.path().extension() == ".world" || e.path().extension() == ".lock")
          << e.path();  // no temporary left behind
    const auto check = run("map prepare '" + kMap + "' --cache '" + cache.string() + "'");
    EXPECT_EQ(check.out.rfind("up to date ", 0), 0u) << check.out;
  }
}

TEST_F(Prepare, RunUsesTheDefaultCacheAndNoCacheWritesNothing) {
  write("m.mis", kGoto);
  const std::string run_in_env = "XDG_CACHE_HOME='" + (dir_ / "xdg").string() + "' HOME='" +
                                 (dir_ / "home").string() + "' '" MANOBRA_BIN "' run m.mis -q ";
  const auto off =
      manobra::test::run_command(run_in_env + "--no-cache --map '" + kMap + "'", dir_, dir_);
  EXPECT_EQ(off.exit, 0) << off.err;
  EXPECT_FALSE(fs::exists(dir_ / "xdg"));
  EXPECT_FALSE(fs::exists(dir_ / "home"));
  const auto cold = manobra::test::run_command(run_in_env + "--map '" + kMap + "'", dir_, dir_);
  EXPECT_EQ(cold.exit, 0) << cold.err;
  EXPECT_EQ(files_in(dir_ / "xdg" / "manobra", ".world").size(), 1u);
  const auto warm = run("run m.mis -q --cache xdg/manobra --map '" + kMap + "'");
  EXPECT_EQ(warm.exit, 0) << warm.err;
  EXPECT_EQ(warm.err, "");
  EXPECT_EQ(files_in(dir_ / "xdg" / "manobra", ".world").size(), 1u);
  EXPECT_EQ(slurp(dir_ / "m.log"), "");
}

TEST_F(Prepare, UnusableCacheDirectoryWarnsAndRunsOn) {
  write("m.mis", kGoto);
  write("plain", "a file\n");
  const auto r = run("run m.mis -q --cache plain/c --map '" + kMap + "'");
  EXPECT_EQ(r.exit, 0) << r.err;
  EXPECT_NE(r.err.find("manobra: warning: cannot use the cache directory plain/c"),
            std::string::npos)
      << r.err;
  EXPECT_NE(r.err.find("going on without a cache"), std::string::npos) << r.err;
}

}  // namespace
}  // namespace manobra::cli::test
