// `manobra list-actions` / `list-transitions`: the registries and their parameters.
#include <nlohmann/json.hpp>

#include "cli_test_util.h"

namespace manobra::cli::test {
namespace {

using ListCli = CliTest;

TEST_F(ListCli, ActionsAsText) {
  const auto r = run("list-actions");
  EXPECT_EQ(r.exit, 0);
  EXPECT_NE(r.out.find("wait: succeeds DURATION seconds after it started\n"
                       "  DURATION     number [s], required, min 0: how long to wait\n"),
            std::string::npos)
      << r.out;
  EXPECT_NE(r.out.find("sub: "), std::string::npos);
  EXPECT_NE(r.out.find("set: "), std::string::npos);
}

TEST_F(ListCli, TransitionsAsText) {
  const auto r = run("list-transitions");
  EXPECT_EQ(r.exit, 0);
  EXPECT_NE(r.out.find("  OP           choice, required, one of == != < <= > >=: comparison\n"),
            std::string::npos)
      << r.out;
  EXPECT_NE(r.out.find("EXEC default 0; execute function: none"), std::string::npos);
}

TEST_F(ListCli, Json) {
  const auto a = nlohmann::json::parse(run("list-actions --json").out);
  ASSERT_EQ(a.size(), 3u);
  EXPECT_EQ(a[0]["name"], "sub");
  EXPECT_EQ(a[0]["holds_sub_maneuvers"], true);
  EXPECT_EQ(a[1]["params"][0]["name"], "DURATION");
  EXPECT_EQ(a[1]["params"][0]["unit"], "s");
  EXPECT_EQ(a[1]["params"][0]["min"], 0.0);
  const auto t = nlohmann::json::parse(run("list-transitions --json").out);
  ASSERT_EQ(t.size(), 5u);
  EXPECT_EQ(t[4]["name"], "var");
  EXPECT_EQ(t[4]["params"][1]["choices"].size(), 6u);
  EXPECT_EQ(t[4]["has_execute"], false);
}

TEST_F(ListCli, Usage) {
  EXPECT_EQ(run("list-actions --bogus").exit, 2);
}

}  // namespace
}  // namespace manobra::cli::test
