// `manobra list-actions` / `list-transitions`: the registries and their parameters.
#include <nlohmann/json.hpp>
#include <set>
#include <string>

#include "cli_test_util.h"

namespace manobra::cli::test {
namespace {

using ListCli = CliTest;

TEST_F(ListCli, ActionsAsText) {
  const auto r = run("list-actions");
  EXPECT_EQ(r.exit, 0);
  EXPECT_NE(
      r.out.find("wait: succeeds DURATION seconds after it started\n"
                 "  DURATION     number [s], required, min 0, max 1000000000: how long to wait\n"),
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
  // mission/'s built-ins come first, then the planning module's actions and transitions.
  const auto a = nlohmann::json::parse(run("list-actions --json").out);
  ASSERT_GE(a.size(), 3u);
  EXPECT_EQ(a[0]["name"], "sub");
  EXPECT_EQ(a[0]["holds_sub_maneuvers"], true);
  EXPECT_EQ(a[1]["params"][0]["name"], "DURATION");
  EXPECT_EQ(a[1]["params"][0]["unit"], "s");
  EXPECT_EQ(a[1]["params"][0]["min"], 0.0);
  std::set<std::string> actions;
  for (const auto& e : a) actions.insert(e["name"].get<std::string>());
  for (const char* name : {"wait", "set", "straight", "curve", "tunnel", "goto", "home", "hover"})
    EXPECT_TRUE(actions.count(name)) << name;
  const auto t = nlohmann::json::parse(run("list-transitions --json").out);
  ASSERT_GE(t.size(), 6u);
  EXPECT_EQ(t[2]["name"], "ended");
  EXPECT_EQ(t[5]["name"], "var");
  EXPECT_EQ(t[5]["params"][1]["choices"].size(), 6u);
  EXPECT_EQ(t[5]["has_execute"], false);
  bool low_light_executes = false;
  for (const auto& e : t)
    if (e["name"] == "low_light") low_light_executes = e["has_execute"].get<bool>();
  EXPECT_TRUE(low_light_executes);
}

TEST_F(ListCli, Usage) {
  EXPECT_EQ(run("list-actions --bogus").exit, 2);
}

}  // namespace
}  // namespace manobra::cli::test
