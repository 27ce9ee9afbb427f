// The runs' store: a store made by an earlier schema opens, keeps its rows and takes the columns
// added since.
#include "store.h"

#include <gtest/gtest.h>
#include <sqlite3.h>

#include "temp_dir.h"

namespace manobra::service::detail {
namespace {

/// The schema before a run kept its speed, with one finished run in it.
constexpr const char* kFirstSchema = R"(
CREATE TABLE runs (
  id INTEGER PRIMARY KEY AUTOINCREMENT,
  request TEXT NOT NULL,
  mission TEXT NOT NULL,
  map TEXT NOT NULL,
  state TEXT NOT NULL,
  result TEXT NOT NULL DEFAULT '',
  detail TEXT NOT NULL DEFAULT '',
  created TEXT NOT NULL,
  started TEXT NOT NULL DEFAULT '',
  finished TEXT NOT NULL DEFAULT '',
  exit_code INTEGER NOT NULL DEFAULT -1,
  trace TEXT NOT NULL DEFAULT ''
);
CREATE INDEX runs_by_state ON runs(state);
INSERT INTO runs (request, mission, map, state, result, created, exit_code, trace) VALUES
  ('{"mission":"a.mis"}', 'a.mis', '', 'completed', 'completed', '2026-01-02T03:04:05.000Z', 0,
   'runs/1/trace.jsonl');
)";

TEST(Store, AStoreOfTheFirstSchemaOpensAndKeepsItsRuns) {
  manobra::test::TempDir dir("store");
  const auto file = dir.path() / "runs.db";
  sqlite3* db = nullptr;
  ASSERT_EQ(sqlite3_open(file.c_str(), &db), SQLITE_OK);
  ASSERT_EQ(sqlite3_exec(db, kFirstSchema, nullptr, nullptr, nullptr), SQLITE_OK);
  sqlite3_close(db);

  auto store = Store::open(file);
  ASSERT_TRUE(store) << store.error();
  const auto old = (*store)->get(1);
  ASSERT_TRUE(old);
  EXPECT_EQ(old->state, "completed");
  EXPECT_EQ(old->trace, "runs/1/trace.jsonl");
  EXPECT_FALSE(old->speed);
  const auto id = (*store)->insert("{}", "b.mis", "", 20.0);
  ASSERT_TRUE(id) << id.error();
  EXPECT_EQ((*store)->get(*id)->speed, 20.0);
  EXPECT_EQ((*store)->list("", 0, 10).size(), 2u);
  store->reset();

  auto again = Store::open(file);  // migrated once: opens as the current schema
  ASSERT_TRUE(again) << again.error();
  EXPECT_EQ((*again)->get(*id)->speed, 20.0);
  EXPECT_FALSE((*again)->get(1)->speed);
}

TEST(Store, ASimulatedRunHasNoSpeed) {
  manobra::test::TempDir dir("store");
  auto store = Store::open(dir.path() / "runs.db");
  ASSERT_TRUE(store) << store.error();
  const auto id = (*store)->insert("{}", "a.mis", "");
  ASSERT_TRUE(id);
  EXPECT_FALSE((*store)->get(*id)->speed);
}

}  // namespace
}  // namespace manobra::service::detail
