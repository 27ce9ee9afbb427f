// The Planner Arena database: the tables, columns and values ompl_benchmark_statistics makes
// from OMPL's log, written directly from the recorded experiments, with OMPL's version set.
#include <ompl/base/PlannerStatus.h>
#include <ompl/util/Time.h>
#include <sqlite3.h>

#include <set>
#include <sstream>

#include "internal.h"
#include "manobra/support/files.h"
#include "manobra/support/text.h"

namespace manobra::benchmark {

namespace {

constexpr const char* kSchema = R"(CREATE TABLE IF NOT EXISTS experiments
  (id INTEGER PRIMARY KEY AUTOINCREMENT, name VARCHAR(512),
  totaltime REAL, timelimit REAL, memorylimit REAL, runcount INTEGER,
  version VARCHAR(128), hostname VARCHAR(1024), cpuinfo TEXT,
  date DATETIME, seed VARCHAR(24), setup TEXT);
  CREATE TABLE IF NOT EXISTS plannerConfigs
  (id INTEGER PRIMARY KEY AUTOINCREMENT,
  name VARCHAR(512) NOT NULL, settings TEXT);
  CREATE TABLE IF NOT EXISTS enums
  (name VARCHAR(512), value INTEGER, description TEXT,
  PRIMARY KEY (name, value));
  CREATE TABLE IF NOT EXISTS runs
  (id INTEGER PRIMARY KEY AUTOINCREMENT, experimentid INTEGER, plannerid INTEGER,
  FOREIGN KEY (experimentid) REFERENCES experiments(id) ON DELETE CASCADE,
  FOREIGN KEY (plannerid) REFERENCES plannerConfigs(id) ON DELETE CASCADE);
  CREATE TABLE IF NOT EXISTS progress
  (runid INTEGER, time REAL, PRIMARY KEY (runid, time),
  FOREIGN KEY (runid) REFERENCES runs(id) ON DELETE CASCADE))";

/// A value as the script stores it: NULL for empty, "nan" and "inf".
struct Value {
  std::optional<std::string> text;
};
Value value(const std::string& s) {
  if (s.empty() || s == "nan" || s == "inf") return {};
  return {s};
}

class Db {
 public:
  explicit Db(const std::filesystem::path& file) {
    if (sqlite3_open(file.c_str(), &db_) != SQLITE_OK) {
      // A failed open still allocates the handle; the destructor will not run, so close it here.
      const std::string why = db_ ? sqlite3_errmsg(db_) : "no database";
      sqlite3_close(db_);
      throw std::runtime_error("cannot open: " + why);
    }
  }
  ~Db() { sqlite3_close(db_); }
  Db(const Db&) = delete;
  Db& operator=(const Db&) = delete;

  void exec(const std::string& sql) {
    char* msg = nullptr;
    if (sqlite3_exec(db_, sql.c_str(), nullptr, nullptr, &msg) != SQLITE_OK) {
      const std::string m = msg ? msg : "error";
      sqlite3_free(msg);
      throw std::runtime_error(m + " in: " + sql.substr(0, 200));
    }
  }
  /// Runs `sql` with `args` bound in order; the rows' first column as text.
  std::vector<std::string> query(const std::string& sql, const std::vector<Value>& args = {},
                                 int column = 0) {
    sqlite3_stmt* st = nullptr;
    if (sqlite3_prepare_v2(db_, sql.c_str(), -1, &st, nullptr) != SQLITE_OK) fail(sql);
    for (std::size_t i = 0; i < args.size(); ++i) {
      const int k = static_cast<int>(i) + 1;
      if (args[i].text)  // TEXT columns hold UTF-8: other bytes as \xHH
        sqlite3_bind_text(st, k, support::escape_non_utf8(*args[i].text).c_str(), -1,
                          SQLITE_TRANSIENT);
      else
        sqlite3_bind_null(st, k);
    }
    std::vector<std::string> rows;
    int rc = 0;
    while ((rc = sqlite3_step(st)) == SQLITE_ROW) {
      const auto* t = sqlite3_column_text(st, column);
      rows.emplace_back(t ? reinterpret_cast<const char*>(t) : "");
    }
    const bool constraint = rc == SQLITE_CONSTRAINT;
    sqlite3_finalize(st);
    if (rc != SQLITE_DONE && !constraint) fail(sql);
    return rows;
  }
  std::int64_t last_id() { return sqlite3_last_insert_rowid(db_); }
  std::set<std::string> columns(const std::string& table) {
    const auto names = query("PRAGMA table_info(" + table + ")", {}, 1);
    return {names.begin(), names.end()};
  }

 private:
  [[noreturn]] void fail(const std::string& what) {
    throw std::runtime_error(what + ": " + (db_ ? sqlite3_errmsg(db_) : "no database"));
  }
  sqlite3* db_ = nullptr;
};

std::vector<std::string> words(const std::string& s) {
  std::istringstream in(s);
  std::vector<std::string> out;
  for (std::string w; in >> w;) out.push_back(w);
  return out;
}

/// "solution length REAL" → {"solution_length", "REAL"} (the script's column naming).
std::pair<std::string, std::string> column_of(const std::string& key, const char* glue) {
  const auto w = words(key);
  std::string name;
  for (std::size_t i = 0; i + 1 < w.size(); ++i) name += (i && *glue ? glue : "") + w[i];
  return {name, w.empty() ? "" : w.back()};
}

std::string placeholders(std::size_t n) {
  std::string s;
  for (std::size_t i = 0; i < n; ++i) s += i ? ",?" : "?";
  return s;
}

void add_columns(Db& db, const std::string& table,
                 const std::vector<std::pair<std::string, std::string>>& cols) {
  auto have = db.columns(table);
  for (const auto& [name, type] : cols)
    if (have.insert(name).second) db.exec("ALTER TABLE " + table + " ADD " + name + " " + type);
}

void write_experiment(Db& db, const Experiment& e) {
  std::vector<std::pair<std::string, std::string>> props;
  std::vector<std::string> names{"name",     "totaltime", "timelimit", "memorylimit",
                                 "runcount", "version",   "hostname",  "cpuinfo",
                                 "date",     "seed",      "setup"};
  std::ostringstream total, tl, ml;
  total << e.total_duration;
  tl << e.max_time;
  ml << e.max_mem;
  std::vector<Value> values{{e.name},
                            {total.str()},
                            {tl.str()},
                            {ml.str()},
                            {std::to_string(e.run_count)},
                            {ompl_version()},
                            {e.host.empty() ? "UNKNOWN" : e.host},
                            {e.cpu_info},
                            {ompl::time::as_string(e.start)},
                            {std::to_string(e.seed)},
                            {e.setup_info}};
  for (const auto& [key, v] : e.parameters) {
    auto [name, type] = column_of(key, "");
    for (char& c : name)
      if (c == '-') c = '_';
    props.emplace_back(name, type);
    names.push_back(name);
    values.push_back({v});
  }
  add_columns(db, "experiments", props);
  std::string cols;
  for (const auto& n : names) cols += (cols.empty() ? "" : ",") + n;
  db.query("INSERT INTO experiments (" + cols + ") VALUES (" + placeholders(values.size()) + ")",
           values);
  const auto experiment = std::to_string(db.last_id());

  for (const PlannerResults& p : e.planners) {
    std::string settings;
    for (const auto& [k, v] : p.common) settings += k + " = " + v + "\n;";
    auto found = db.query("SELECT id FROM plannerConfigs WHERE (name=? AND settings=?)",
                          {{p.name}, {settings}});
    std::string planner;
    if (found.empty()) {
      db.query("INSERT INTO plannerConfigs VALUES (?,?,?)", {{}, {p.name}, {settings}});
      planner = std::to_string(db.last_id());
    } else {
      planner = found.front();
    }
    std::set<std::string> keys;
    for (const auto& run : p.runs)
      for (const auto& [k, _] : run) keys.insert(k);
    std::vector<std::pair<std::string, std::string>> run_cols;
    std::string cols_text = "experimentid,plannerid";
    for (const auto& k : keys) {
      run_cols.push_back(column_of(k, "_"));
      cols_text += "," + run_cols.back().first;
    }
    add_columns(db, "runs", run_cols);
    const std::string insert =
        "INSERT INTO runs (" + cols_text + ") VALUES (" + placeholders(keys.size() + 2) + ")";
    std::vector<std::string> run_ids;
    for (const auto& run : p.runs) {
      std::vector<Value> v{{experiment}, {planner}};
      for (const auto& k : keys) {
        const auto it = run.find(k);
        v.push_back(value(it == run.end() ? std::string() : it->second));
      }
      db.query(insert, v);
      run_ids.push_back(std::to_string(db.last_id()));
    }
    const auto progress = detail::progress_of(p);
    if (progress.empty()) continue;
    std::vector<std::pair<std::string, std::string>> prog_cols;
    std::string prog_text = "runid";
    for (const auto& [k, _] : progress.front().front()) {
      prog_cols.push_back(column_of(k, "_"));
      prog_text += "," + prog_cols.back().first;
    }
    add_columns(db, "progress", prog_cols);
    const std::string insert_progress = "INSERT OR IGNORE INTO progress (" + prog_text +
                                        ") VALUES (" + placeholders(prog_cols.size() + 1) + ")";
    for (std::size_t r = 0; r < progress.size() && r < run_ids.size(); ++r)
      for (const auto& sample : progress[r]) {
        std::vector<Value> v{{run_ids[r]}};
        for (const auto& [_, x] : sample) v.push_back(value(x));
        db.query(insert_progress, v);
      }
  }
}

}  // namespace

tl::expected<void, std::string> write_database(const std::vector<Experiment>& experiments,
                                               const std::filesystem::path& file) {
  try {
    std::error_code ec;
    if (const auto dir = file.parent_path(); !dir.empty())
      std::filesystem::create_directories(dir, ec);
    // Built in a temporary beside the file and renamed over it once committed: a failed write
    // leaves the old database (or whatever is at the path) untouched.
    auto out = support::AtomicFile::create(file);
    if (!out) return tl::unexpected(support::format_file_error(out.error()));
    {
      Db db(out->temporary());  // an empty file is an empty database to SQLite
      db.exec("PRAGMA FOREIGN_KEYS = ON");
      db.exec("BEGIN");
      db.exec(kSchema);
      if (db.query("SELECT * FROM enums WHERE name IS 'status'").empty())
        for (int i = 0; i < ompl::base::PlannerStatus::TYPE_COUNT; ++i)
          db.query(
              "INSERT INTO enums VALUES (?,?,?)",
              {{"status"},
               {std::to_string(i)},
               {ompl::base::PlannerStatus(static_cast<ompl::base::PlannerStatus::StatusType>(i))
                    .asString()}});
      for (const auto& e : experiments) write_experiment(db, e);
      db.exec("COMMIT");
    }  // closed before the rename
    if (auto w = out->commit(); !w) return tl::unexpected(support::format_file_error(w.error()));
  } catch (const std::exception& e) {
    return tl::unexpected(file.string() + ": " + e.what());
  }
  return {};
}

}  // namespace manobra::benchmark
