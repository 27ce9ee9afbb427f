// A scratch directory per test, spec files in it, the shipped maps, and small readers.
#pragma once

#include <gtest/gtest.h>
#include <sqlite3.h>
#include <unistd.h>

#include <filesystem>
#include <optional>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <string>

#include "manobra/benchmark/run.h"
#include "manobra/benchmark/spec.h"

#include "temp_dir.h"

namespace manobra::benchmark::test {

namespace fs = std::filesystem;

using manobra::test::slurp;

inline std::string maps_dir() {
  std::string dir = MANOBRA_SOURCE_DIR;
  dir.append("/maps");
  return dir;
}

/// One problem over the shipped maze (home to the maze's first corner region), quick to plan.
inline std::string small_spec(const std::string& planners, const std::string& extra = "") {
  return "name: small\nseed: 7\nruns: 2\ntime_limit: 2\nmemory_limit: 1024\n"
         "budget: {checks: 100000, iterations: 5000}\n" +
         extra +
         "problems:\n"
         "  - name: maze_hop\n"
         "    map: " +
         maps_dir() +
         "/maze.bt\n"
         "    start: home\n"
         "    action: goto\n"
         "    params: {X: 5, Y: 1.4, Z: 1.5}\n"
         "planners:\n" +
         planners;
}

class BenchTest : public ::testing::Test {
 protected:
  void SetUp() override {
    scratch_.emplace("bench");
    dir_ = scratch_->path();
  }
  void TearDown() override { scratch_.reset(); }
  fs::path write(const std::string& name, const std::string& text) {
    const fs::path p = dir_ / name;
    std::ofstream(p, std::ios::binary) << text;
    return p;
  }
  SpecResult parse(const std::string& text) { return parse_bench_spec(text, "s.yaml", dir_); }
  /// Every error of `text`, formatted, joined by " | ".
  std::string errors_of(const std::string& text) {
    const auto r = parse(text);
    if (r) return "(no error)";
    std::string all;
    for (const auto& e : r.error()) all += (all.empty() ? "" : " | ") + support::format_error(e);
    return all;
  }
  /// The errors run_bench reports for a spec that parses.
  std::string run_errors(const std::string& text) {
    const auto s = parse(text);
    if (!s) return "(parse error) " + support::format_error(s.error().front());
    const auto r = run_bench(*s);
    if (r) return "(no error)";
    std::string all;
    for (const auto& e : r.error()) all += (all.empty() ? "" : " | ") + support::format_error(e);
    return all;
  }
  std::optional<manobra::test::TempDir> scratch_;  ///< removed afterwards unless the test failed
  fs::path dir_;
};

/// Table name → column names of an SQLite database.
inline std::map<std::string, std::set<std::string>> schema_of(const fs::path& db_file) {
  std::map<std::string, std::set<std::string>> out;
  sqlite3* db = nullptr;
  if (sqlite3_open_v2(db_file.c_str(), &db, SQLITE_OPEN_READONLY, nullptr) != SQLITE_OK) {
    sqlite3_close(db);
    return out;
  }
  sqlite3_stmt* st = nullptr;
  sqlite3_prepare_v2(db, "SELECT name FROM sqlite_master WHERE type='table'", -1, &st, nullptr);
  std::vector<std::string> tables;
  while (sqlite3_step(st) == SQLITE_ROW)
    tables.emplace_back(reinterpret_cast<const char*>(sqlite3_column_text(st, 0)));
  sqlite3_finalize(st);
  for (const auto& t : tables) {
    auto& cols = out[t];
    sqlite3_prepare_v2(db, ("PRAGMA table_info(" + t + ")").c_str(), -1, &st, nullptr);
    while (sqlite3_step(st) == SQLITE_ROW)
      cols.insert(reinterpret_cast<const char*>(sqlite3_column_text(st, 1)));
    sqlite3_finalize(st);
  }
  sqlite3_close(db);
  return out;
}

/// The first column of every row of `sql`, as text ("NULL" for null).
inline std::vector<std::string> query(const fs::path& db_file, const std::string& sql) {
  std::vector<std::string> out;
  sqlite3* db = nullptr;
  if (sqlite3_open_v2(db_file.c_str(), &db, SQLITE_OPEN_READONLY, nullptr) == SQLITE_OK) {
    sqlite3_stmt* st = nullptr;
    if (sqlite3_prepare_v2(db, sql.c_str(), -1, &st, nullptr) == SQLITE_OK)
      while (sqlite3_step(st) == SQLITE_ROW) {
        const auto* t = sqlite3_column_text(st, 0);
        out.emplace_back(t ? reinterpret_cast<const char*>(t) : "NULL");
      }
    sqlite3_finalize(st);
  }
  sqlite3_close(db);
  return out;
}

}  // namespace manobra::benchmark::test
