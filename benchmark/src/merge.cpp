// Shards joined: OMPL's benchmark log read back (the layout ompl::tools::Benchmark writes and
// ompl_benchmark_statistics reads), and the runs of one experiment's shards put back in order.
#include "manobra/benchmark/merge.h"

#include <fmt/format.h>

#include <algorithm>
#include <ctime>
#include <iomanip>
#include <map>
#include <optional>
#include <sstream>
#include <stdexcept>

namespace manobra::benchmark {

namespace {

/// A log that does not read as OMPL's layout: "FILE:LINE: expected …".
struct LogError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

/// A whole number of at most 9 digits.
std::optional<std::size_t> whole(std::string_view text) {
  if (text.empty() || text.size() > 9 || text.find_first_not_of("0123456789") != text.npos)
    return std::nullopt;
  return static_cast<std::size_t>(std::stoul(std::string(text)));
}

/// Splits "a<sep>b<sep>" into {a, b}; nullopt when the text does not end in `sep`.
std::optional<std::vector<std::string>> fields(const std::string& text, std::string_view sep) {
  std::vector<std::string> out;
  std::size_t pos = 0;
  while (pos < text.size()) {
    const std::size_t end = text.find(sep, pos);
    if (end == std::string::npos) return std::nullopt;
    out.push_back(text.substr(pos, end - pos));
    pos = end + sep.size();
  }
  return out;
}

/// The log, line by line; every reader throws a LogError naming the line.
class Lines {
 public:
  Lines(std::string_view text, const std::string& file) : text_(text), file_(file) {}
  [[noreturn]] void fail(std::string_view what) const {
    throw LogError(fmt::format("{}:{}: expected {}", file_, line_, what));
  }
  /// The next line without its newline.
  std::string next(std::string_view expected) {
    if (pos_ >= text_.size()) {
      ++line_;
      fail(std::string(expected) + ", found the end");
    }
    const std::size_t nl = text_.find('\n', pos_);
    const std::size_t end = nl == std::string_view::npos ? text_.size() : nl;
    std::string line(text_.substr(pos_, end - pos_));
    pos_ = end + 1;
    ++line_;
    return line;
  }
  /// The rest of a line that starts with `prefix`.
  std::string after(std::string_view prefix) {
    const std::string line = next(fmt::format("\"{}…\"", prefix));
    if (line.rfind(prefix, 0) != 0) fail(fmt::format("\"{}…\", found \"{}\"", prefix, line));
    return line.substr(prefix.size());
  }
  /// The part of a line "HEAD SUFFIX" before " SUFFIX".
  std::string before(std::string_view suffix) {
    const std::string line = next(fmt::format("\"… {}\"", suffix));
    const std::string tail = " " + std::string(suffix);
    if (line.size() <= tail.size() || line.compare(line.size() - tail.size(), tail.size(), tail))
      fail(fmt::format("\"… {}\", found \"{}\"", suffix, line));
    return line.substr(0, line.size() - tail.size());
  }
  /// A line "N SUFFIX".
  std::size_t count(std::string_view suffix) {
    const std::string head = before(suffix);
    const auto n = whole(head);
    if (!n) fail(fmt::format("a count before \"{}\", found \"{}\"", suffix, head));
    return *n;
  }
  /// A line "X SUFFIX" with X a number.
  double real(std::string_view suffix) {
    const std::string head = before(suffix);
    std::istringstream in(head);
    double v = 0;
    if (!(in >> v) || !in.eof()) fail(fmt::format("a number before \"{}\"", suffix));
    return v;
  }
  /// The text up to the next "|>>>" at a line end (a multi-line section's body).
  std::string section() {
    const std::size_t end = text_.find("|>>>\n", pos_);
    if (end == std::string_view::npos) fail("a section ending in |>>>");
    std::string body(text_.substr(pos_, end - pos_));
    line_ += static_cast<std::size_t>(std::count(body.begin(), body.end(), '\n')) + 1;
    pos_ = end + 5;
    return body;
  }
  /// "name = value" (planner settings, experiment properties).
  std::pair<std::string, std::string> assignment() {
    const std::string line = next("\"name = value\"");
    const std::size_t eq = line.find(" = ");
    if (eq == std::string::npos) fail(fmt::format("\"name = value\", found \"{}\"", line));
    return {line.substr(0, eq), line.substr(eq + 3)};
  }
  std::vector<std::string> names(std::size_t n) {
    std::vector<std::string> out;
    for (std::size_t i = 0; i < n; ++i) out.push_back(next("a property name"));
    return out;
  }
  /// One line of values, each ending in `sep`, by name. `keep_empty` false: the empty ones left
  /// out (OMPL writes a property a run lacks as empty).
  Properties values(const std::vector<std::string>& keys, const std::string& line,
                    std::string_view sep, bool keep_empty) {
    const auto vals = fields(line, sep);
    if (!vals || vals->size() != keys.size())
      fail(fmt::format("{} values each ending in \"{}\"", keys.size(), sep));
    Properties p;
    for (std::size_t i = 0; i < keys.size(); ++i)
      if (keep_empty || !(*vals)[i].empty()) p[keys[i]] = (*vals)[i];
    return p;
  }

 private:
  std::string_view text_;
  const std::string& file_;
  std::size_t pos_ = 0, line_ = 0;
};

/// The sample detail::progress_of writes for a run without samples.
bool is_filler(const Properties& sample) {
  return std::all_of(sample.begin(), sample.end(), [](const auto& kv) {
    return kv.first == "time REAL" ? kv.second == "0" : kv.second == "nan";
  });
}

PlannerResults parse_planner(Lines& in) {
  PlannerResults p;
  p.name = in.next("a planner name");
  for (std::size_t i = 0, n = in.count("common properties"); i < n; ++i)
    p.common.insert(in.assignment());
  const auto keys = in.names(in.count("properties for each run"));
  for (std::size_t r = 0, n = in.count("runs"); r < n; ++r)
    p.runs.push_back(in.values(keys, in.next("a run's values"), "; ", false));
  p.progress.resize(p.runs.size());
  const std::string line = in.next("\".\" or the progress properties");
  if (line == ".") return p;
  const std::string tail = " progress properties for each run";
  const auto n = line.size() > tail.size() && line.ends_with(tail)
                     ? whole(std::string_view(line).substr(0, line.size() - tail.size()))
                     : std::nullopt;
  if (!n) in.fail("\".\" or \"N progress properties for each run\"");
  const auto pkeys = in.names(*n);
  if (in.count("runs") != p.runs.size()) in.fail(fmt::format("progress of {} runs", p.runs.size()));
  for (std::size_t r = 0; r < p.runs.size(); ++r) {
    const auto samples = fields(in.next("a run's progress samples"), ";");
    if (!samples) in.fail("progress samples each ending in \";\"");
    for (const auto& s : *samples) p.progress[r].push_back(in.values(pkeys, s, ",", true));
    // A run without samples (one shorter than OMPL's sampling period, or crashed) is written
    // with one filler sample (time 0, nothing known): read back as no samples, as it was.
    if (p.progress[r].size() == 1 && is_filler(p.progress[r].front())) p.progress[r].clear();
  }
  if (in.next("\".\"") != ".") in.fail("\".\"");
  return p;
}

Experiment parse_log(Lines& in) {
  Experiment e;
  in.after("OMPL version");
  e.name = in.after("Experiment ");
  for (std::size_t i = 0, n = in.count("experiment properties"); i < n; ++i)
    e.parameters.insert(in.assignment());
  const auto problem = e.parameters.find("problem STRING");
  e.problem = problem != e.parameters.end() ? problem->second : e.name;
  e.host = in.after("Running on ");
  std::tm tm{};
  std::istringstream when(in.after("Starting at "));
  when >> std::get_time(&tm, "%Y-%m-%d %H:%M:%S");
  if (when.fail()) in.fail("\"Starting at YYYY-MM-DD HH:MM:SS\"");
  tm.tm_isdst = -1;  // OMPL writes local time
  e.start = std::chrono::system_clock::from_time_t(std::mktime(&tm));
  for (std::string* body : {&e.setup_info, &e.cpu_info}) {
    if (in.next("\"<<<|\"") != "<<<|") in.fail("\"<<<|\"");
    *body = in.section();
  }
  const auto seed = whole(in.before("is the random seed"));
  if (!seed || *seed > 0xFFFFFFFFu) in.fail("a seed before \"is the random seed\"");
  e.seed = static_cast<std::uint32_t>(*seed);
  e.max_time = in.real("seconds per run");
  e.max_mem = in.real("MB per run");
  e.run_count = static_cast<unsigned>(in.count("runs per planner"));
  e.total_duration = in.real("seconds spent to collect the data");
  for (std::size_t i = 0, n = in.count("enum type"); i < n; ++i) in.next("an enum's values");
  for (std::size_t i = 0, n = in.count("planners"); i < n; ++i)
    e.planners.push_back(parse_planner(in));
  return e;
}

}  // namespace

tl::expected<Experiment, std::string> parse_ompl_log(std::string_view text,
                                                     const std::string& file) {
  try {
    Lines in(text, file);
    return parse_log(in);
  } catch (const LogError& e) {
    return tl::unexpected(std::string(e.what()));
  }
}

namespace {

tl::expected<void, std::string> join_into(Experiment& into, const Experiment& part) {
  const auto differ = [&](const char* what) {
    return tl::unexpected(
        fmt::format("the shards of {} differ in their {}: not one bench", into.name, what));
  };
  if (part.run_count != into.run_count) return differ("runs per planner");
  if (part.max_time != into.max_time || part.max_mem != into.max_mem) return differ("limits");
  if (part.seed != into.seed) return differ("seed");
  if (part.parameters != into.parameters) return differ("experiment properties");
  if (part.planners.size() != into.planners.size()) return differ("planners");
  for (std::size_t i = 0; i < part.planners.size(); ++i) {
    const PlannerResults& p = part.planners[i];
    PlannerResults& q = into.planners[i];
    if (p.name != q.name || p.common != q.common) return differ("planners");
    q.runs.insert(q.runs.end(), p.runs.begin(), p.runs.end());
    auto progress = p.progress;
    progress.resize(p.runs.size());
    q.progress.resize(q.runs.size() - p.runs.size());
    q.progress.insert(q.progress.end(), progress.begin(), progress.end());
  }
  into.total_duration += part.total_duration;
  into.start = std::min(into.start, part.start);
  if (into.setup_info.empty()) into.setup_info = part.setup_info;
  if (into.cpu_info.empty()) into.cpu_info = part.cpu_info;
  if ((", " + into.host + ", ").find(", " + part.host + ", ") == std::string::npos)
    into.host += ", " + part.host;
  return {};
}

/// The runs of one planner in run-index order; every index once.
tl::expected<void, std::string> order_runs(const Experiment& e, PlannerResults& p) {
  std::vector<std::optional<std::size_t>> at(e.run_count);
  for (std::size_t k = 0; k < p.runs.size(); ++k) {
    const auto it = p.runs[k].find("run index INTEGER");
    const std::string index = it == p.runs[k].end() ? std::string() : it->second;
    const auto n = whole(index);
    if (!n || *n >= e.run_count)
      return tl::unexpected(fmt::format("{} {}: a run without a run index below {} ({})", e.name,
                                        p.name, e.run_count,
                                        index.empty() ? "none" : "\"" + index + "\""));
    if (at[*n])
      return tl::unexpected(
          fmt::format("{} {}: run {} is given twice (a shard given twice?)", e.name, p.name, *n));
    at[*n] = k;
  }
  PlannerResults ordered{p.name, p.common, {}, {}};
  for (std::size_t r = 0; r < at.size(); ++r) {
    if (!at[r])
      return tl::unexpected(fmt::format("{} {}: run {} of {} is in no shard (a shard missing?)",
                                        e.name, p.name, r, e.run_count));
    ordered.runs.push_back(std::move(p.runs[*at[r]]));
    ordered.progress.push_back(std::move(p.progress[*at[r]]));
  }
  p = std::move(ordered);
  return {};
}

}  // namespace

tl::expected<std::vector<Experiment>, std::string> merge_shards(
    const std::vector<Experiment>& parts) {
  if (parts.empty()) return tl::unexpected(std::string("nothing to merge"));
  std::vector<Experiment> out;
  std::map<std::string, std::size_t> index;
  for (const Experiment& part : parts) {
    const auto [it, fresh] = index.try_emplace(part.name, out.size());
    if (fresh) {
      out.push_back(part);
      for (auto& p : out.back().planners) p.progress.resize(p.runs.size());
      continue;
    }
    if (auto j = join_into(out[it->second], part); !j) return tl::unexpected(j.error());
  }
  for (Experiment& e : out)
    for (PlannerResults& p : e.planners)
      if (auto o = order_runs(e, p); !o) return tl::unexpected(o.error());
  return out;
}

}  // namespace manobra::benchmark
