#include "store.h"

#include <fmt/format.h>
#include <sqlite3.h>

#include <algorithm>
#include <chrono>
#include <ctime>
#include <utility>

namespace manobra::service::detail {

namespace {

constexpr const char* kSchema = R"(
CREATE TABLE IF NOT EXISTS runs (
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
  trace TEXT NOT NULL DEFAULT '',
  speed REAL
);
CREATE INDEX IF NOT EXISTS runs_by_state ON runs(state);
)";

constexpr const char* kColumns =
    "id, request, mission, map, state, result, detail, created, started, finished, exit_code, "
    "trace, speed";

/// The columns added since the first schema, each with its type: a store made before one was
/// added gets it at open.
constexpr std::pair<const char*, const char*> kAddedColumns[] = {{"speed", "REAL"}};

/// A prepared statement, finalized when it goes.
class Statement {
 public:
  Statement(sqlite3* db, const char* sql) { sqlite3_prepare_v2(db, sql, -1, &s_, nullptr); }
  ~Statement() { sqlite3_finalize(s_); }
  Statement(const Statement&) = delete;
  Statement& operator=(const Statement&) = delete;
  bool ok() const { return s_ != nullptr; }
  Statement& bind(int i, const std::string& text) {
    sqlite3_bind_text(s_, i, text.data(), static_cast<int>(text.size()), SQLITE_TRANSIENT);
    return *this;
  }
  Statement& bind(int i, std::int64_t n) {
    sqlite3_bind_int64(s_, i, n);
    return *this;
  }
  bool row() { return s_ && sqlite3_step(s_) == SQLITE_ROW; }
  bool done() { return s_ && sqlite3_step(s_) == SQLITE_DONE; }
  std::string text(int i) const {
    const auto* t = reinterpret_cast<const char*>(sqlite3_column_text(s_, i));
    return t ? std::string(t, static_cast<std::size_t>(sqlite3_column_bytes(s_, i))) : "";
  }
  std::int64_t integer(int i) const { return sqlite3_column_int64(s_, i); }
  std::optional<double> real(int i) const {
    if (sqlite3_column_type(s_, i) == SQLITE_NULL) return std::nullopt;
    return sqlite3_column_double(s_, i);
  }
  Statement& bind(int i, std::optional<double> x) {
    if (x)
      sqlite3_bind_double(s_, i, *x);
    else
      sqlite3_bind_null(s_, i);
    return *this;
  }

 private:
  sqlite3_stmt* s_ = nullptr;
};

RunRow row_of(const Statement& s) {
  RunRow r;
  r.id = s.integer(0);
  r.request = s.text(1);
  r.mission = s.text(2);
  r.map = s.text(3);
  r.state = s.text(4);
  r.result = s.text(5);
  r.detail = s.text(6);
  r.created = s.text(7);
  r.started = s.text(8);
  r.finished = s.text(9);
  r.exit_code = static_cast<int>(s.integer(10));
  r.trace = s.text(11);
  r.speed = s.real(12);
  return r;
}

/// Adds the columns a store made by an older schema lacks; the error when one cannot be added.
std::optional<std::string> migrate(sqlite3* db) {
  std::vector<std::string> have;
  {
    Statement s(db, "PRAGMA table_info(runs)");
    while (s.row()) have.push_back(s.text(1));
  }
  for (const auto& [name, type] : kAddedColumns) {
    if (std::find(have.begin(), have.end(), name) != have.end()) continue;
    const std::string sql = fmt::format("ALTER TABLE runs ADD COLUMN {} {}", name, type);
    if (sqlite3_exec(db, sql.c_str(), nullptr, nullptr, nullptr) != SQLITE_OK)
      return std::string(sqlite3_errmsg(db));
  }
  return std::nullopt;
}

}  // namespace

std::string utc_now() {
  const auto now = std::chrono::system_clock::now();
  const auto ms =
      std::chrono::duration_cast<std::chrono::milliseconds>(now.time_since_epoch()).count();
  const std::time_t secs = static_cast<std::time_t>(ms / 1000);
  std::tm tm{};
  ::gmtime_r(&secs, &tm);
  return fmt::format("{:04}-{:02}-{:02}T{:02}:{:02}:{:02}.{:03}Z", tm.tm_year + 1900, tm.tm_mon + 1,
                     tm.tm_mday, tm.tm_hour, tm.tm_min, tm.tm_sec, ms % 1000);
}

tl::expected<std::unique_ptr<Store>, std::string> Store::open(const std::filesystem::path& file) {
  std::unique_ptr<Store> s(new Store());
  if (sqlite3_open_v2(
          file.c_str(), &s->db_,
          SQLITE_OPEN_READWRITE | SQLITE_OPEN_CREATE | SQLITE_OPEN_NOFOLLOW | SQLITE_OPEN_FULLMUTEX,
          nullptr) != SQLITE_OK) {
    const std::string why = s->db_ ? sqlite3_errmsg(s->db_) : "out of memory";
    return tl::unexpected(fmt::format("cannot open the store {}: {}", file.string(), why));
  }
  sqlite3_busy_timeout(s->db_, 5000);
  char* err = nullptr;
  const std::string setup =
      std::string("PRAGMA journal_mode=WAL; PRAGMA synchronous=NORMAL;") + kSchema;
  if (sqlite3_exec(s->db_, setup.c_str(), nullptr, nullptr, &err) != SQLITE_OK) {
    const std::string why = err ? err : "unknown error";
    sqlite3_free(err);
    return tl::unexpected(fmt::format("cannot use the store {}: {}", file.string(), why));
  }
  if (const auto why = migrate(s->db_))
    return tl::unexpected(fmt::format("cannot update the store {}: {}", file.string(), *why));
  Statement mark(s->db_,
                 "UPDATE runs SET state='interrupted', detail='the service stopped while it ran', "
                 "finished=?1 WHERE state IN ('queued','running','paused')");
  if (!mark.ok() || !mark.bind(1, utc_now()).done())
    return tl::unexpected(
        fmt::format("cannot update the store {}: {}", file.string(), sqlite3_errmsg(s->db_)));
  s->interrupted_ = sqlite3_changes(s->db_);
  return s;
}

Store::~Store() {
  sqlite3_close_v2(db_);
}

tl::expected<std::int64_t, std::string> Store::insert(const std::string& request,
                                                      const std::string& mission,
                                                      const std::string& map,
                                                      std::optional<double> speed) {
  std::lock_guard lock(mutex_);
  Statement s(db_,
              "INSERT INTO runs (request, mission, map, state, created, speed) VALUES (?1, ?2, "
              "?3, 'queued', ?4, ?5)");
  if (!s.ok() ||
      !s.bind(1, request).bind(2, mission).bind(3, map).bind(4, utc_now()).bind(5, speed).done())
    return tl::unexpected(std::string("cannot store the run: ") + sqlite3_errmsg(db_));
  return sqlite3_last_insert_rowid(db_);
}

void Store::set_trace(std::int64_t id, const std::string& trace) {
  std::lock_guard lock(mutex_);
  Statement s(db_, "UPDATE runs SET trace=?1 WHERE id=?2");
  s.bind(1, trace).bind(2, id).done();
}

void Store::set_running(std::int64_t id) {
  std::lock_guard lock(mutex_);
  Statement s(db_, "UPDATE runs SET state='running', started=?1 WHERE id=?2");
  s.bind(1, utc_now()).bind(2, id).done();
}

void Store::set_state(std::int64_t id, const std::string& state) {
  std::lock_guard lock(mutex_);
  Statement s(db_, "UPDATE runs SET state=?1 WHERE id=?2");
  s.bind(1, state).bind(2, id).done();
}

void Store::set_finished(std::int64_t id, const std::string& state, const std::string& result,
                         const std::string& detail, int exit_code) {
  std::lock_guard lock(mutex_);
  Statement s(db_,
              "UPDATE runs SET state=?1, result=?2, detail=?3, exit_code=?4, finished=?5 WHERE "
              "id=?6");
  s.bind(1, state).bind(2, result).bind(3, detail).bind(4, std::int64_t{exit_code});
  s.bind(5, utc_now()).bind(6, id).done();
}

std::optional<RunRow> Store::get(std::int64_t id) {
  std::lock_guard lock(mutex_);
  Statement s(db_, fmt::format("SELECT {} FROM runs WHERE id=?1", kColumns).c_str());
  s.bind(1, id);
  if (!s.row()) return std::nullopt;
  return row_of(s);
}

std::vector<RunRow> Store::list(const std::string& state, std::int64_t offset, std::int64_t limit) {
  std::lock_guard lock(mutex_);
  Statement s(db_, fmt::format("SELECT {} FROM runs WHERE (?1 = '' OR state = ?1) ORDER BY id "
                               "DESC LIMIT ?2 OFFSET ?3",
                               kColumns)
                       .c_str());
  s.bind(1, state).bind(2, limit).bind(3, offset);
  std::vector<RunRow> rows;
  while (s.row()) rows.push_back(row_of(s));
  return rows;
}

std::int64_t Store::count(const std::string& state) {
  std::lock_guard lock(mutex_);
  Statement s(db_, "SELECT COUNT(*) FROM runs WHERE (?1 = '' OR state = ?1)");
  s.bind(1, state);
  return s.row() ? s.integer(0) : 0;
}

std::map<std::string, std::int64_t> Store::counts_by_state() {
  std::lock_guard lock(mutex_);
  Statement s(db_, "SELECT state, COUNT(*) FROM runs GROUP BY state");
  std::map<std::string, std::int64_t> counts;
  while (s.row()) counts[s.text(0)] = s.integer(1);
  return counts;
}

}  // namespace manobra::service::detail
