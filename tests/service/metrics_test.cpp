// GET /metrics in the Prometheus text format: every line a valid exposition line, each sample of
// a declared family, histogram buckets cumulative with +Inf equal to the count; the route
// classes, the event counters and the resident memory.
#include "metrics.h"

#include <cmath>
#include <sstream>

#include "service_test_util.h"

namespace manobra::service::test {
namespace {

using detail::Metrics;
using detail::route_class;

struct Sample {
  std::string name, labels_but_le, le;
  double value = 0;
};

/// Checks the exposition text; the samples (empty and a failure when a line is invalid).
std::vector<Sample> parse_exposition(const std::string& text) {
  static const std::regex help(R"(^# HELP [a-zA-Z_:][a-zA-Z0-9_:]* .*$)");
  static const std::regex type(
      R"(^# TYPE ([a-zA-Z_:][a-zA-Z0-9_:]*) (counter|gauge|histogram|summary|untyped)$)");
  static const std::regex sample(
      R"re(^([a-zA-Z_:][a-zA-Z0-9_:]*)(\{([a-zA-Z_][a-zA-Z0-9_]*="(?:[^"\\\n]|\\.)*"(?:,[a-zA-Z_][a-zA-Z0-9_]*="(?:[^"\\\n]|\\.)*")*)\})? (NaN|[+-]Inf|[-+]?[0-9]*\.?[0-9]+(?:[eE][-+]?[0-9]+)?)$)re");
  static const std::regex label(R"re(([a-zA-Z_][a-zA-Z0-9_]*)="((?:[^"\\]|\\.)*)")re");
  std::map<std::string, std::string> families;
  std::vector<Sample> out;
  EXPECT_TRUE(!text.empty() && text.back() == '\n') << "the text ends with a newline";
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) {
    std::smatch m;
    if (std::regex_match(line, help)) continue;
    if (std::regex_match(line, m, type)) {
      EXPECT_EQ(families.count(m[1]), 0u) << "declared twice: " << line;
      families[m[1]] = m[2];
      continue;
    }
    if (!std::regex_match(line, m, sample)) {
      ADD_FAILURE() << "not an exposition line: \"" << line << "\"";
      return {};
    }
    Sample s;
    s.name = m[1];
    const std::string labels = m[3];
    for (auto it = std::sregex_iterator(labels.begin(), labels.end(), label);
         it != std::sregex_iterator(); ++it) {
      if ((*it)[1] == "le")
        s.le = (*it)[2];
      else
        s.labels_but_le += (*it)[0].str() + ",";
    }
    s.value = std::stod(m[4]);
    std::string family = s.name;
    for (const char* suffix : {"_bucket", "_sum", "_count"}) {
      const std::string x = suffix;
      if (family.size() > x.size() && family.compare(family.size() - x.size(), x.size(), x) == 0 &&
          families.count(family.substr(0, family.size() - x.size())) &&
          families[family.substr(0, family.size() - x.size())] == "histogram")
        family = family.substr(0, family.size() - x.size());
    }
    EXPECT_EQ(families.count(family), 1u) << "no TYPE before " << line;
    out.push_back(s);
  }
  return out;
}

/// Every histogram's buckets: `le` ascending to +Inf, counts cumulative, +Inf equal to _count.
/// How many label sets were checked.
int check_histograms(const std::vector<Sample>& samples, const std::string& name) {
  std::map<std::string, std::vector<const Sample*>> buckets;
  std::map<std::string, double> counts;
  for (const auto& s : samples) {
    if (s.name == name + "_bucket") buckets[s.labels_but_le].push_back(&s);
    if (s.name == name + "_count") counts[s.labels_but_le] = s.value;
  }
  for (const auto& [labels, list] : buckets) {
    double le = -INFINITY, value = 0;
    for (const Sample* b : list) {
      const double next = b->le == "+Inf" ? INFINITY : std::stod(b->le);
      EXPECT_GT(next, le) << labels;
      EXPECT_GE(b->value, value) << labels << " le=" << b->le << ": buckets are cumulative";
      le = next;
      value = b->value;
    }
    EXPECT_EQ(list.back()->le, "+Inf") << labels;
    EXPECT_EQ(counts.count(labels), 1u) << labels;
    if (counts.count(labels)) {
      EXPECT_EQ(list.back()->value, counts[labels]) << labels;
    }
  }
  return static_cast<int>(buckets.size());
}

TEST(Metrics, RouteClasses) {
  EXPECT_EQ(route_class("GET", "/api/v1/health"), "health");
  EXPECT_EQ(route_class("GET", "/api/v1/runs"), "runs");
  EXPECT_EQ(route_class("POST", "/api/v1/runs"), "runs");
  EXPECT_EQ(route_class("GET", "/api/v1/runs/7"), "run");
  EXPECT_EQ(route_class("GET", "/api/v1/runs/7/"), "run");
  EXPECT_EQ(route_class("POST", "/api/v1/runs/7/pause"), "control");
  EXPECT_EQ(route_class("GET", "/api/v1/runs/7/events"), "events");
  EXPECT_EQ(route_class("GET", "/api/v1/events"), "events");
  EXPECT_EQ(route_class("GET", "/api/v1/runs/7/trace"), "files");
  EXPECT_EQ(route_class("GET", "/api/v1/maps/cave.bt"), "maps");
  EXPECT_EQ(route_class("GET", "/metrics"), "metrics");
  EXPECT_EQ(route_class("GET", "/"), "page");
  EXPECT_EQ(route_class("GET", "/x/y"), "other");
}

TEST(Metrics, HistogramBucketsAreCumulativeAndEndAtTheCount) {
  Metrics m;
  using std::chrono::microseconds;
  for (const int us : {50, 50, 300, 2000, 40'000, 3'000'000}) m.observe("run", microseconds(us));
  m.observe("health", microseconds(5));
  for (int i = 0; i < 7; ++i) m.count_event();
  const std::string text = m.text();
  const auto samples = parse_exposition(text);
  ASSERT_FALSE(samples.empty()) << text;
  EXPECT_EQ(check_histograms(samples, "manobra_http_request_duration_seconds"), 2) << text;
  EXPECT_NE(text.find("_bucket{route=\"run\",le=\"0.0001\"} 2\n"), std::string::npos) << text;
  EXPECT_NE(text.find("_bucket{route=\"run\",le=\"0.0005\"} 3\n"), std::string::npos) << text;
  EXPECT_NE(text.find("_bucket{route=\"run\",le=\"2.5\"} 5\n"), std::string::npos) << text;
  EXPECT_NE(text.find("_bucket{route=\"run\",le=\"+Inf\"} 6\n"), std::string::npos) << text;
  EXPECT_NE(text.find("\nmanobra_sse_events_total 7\n"), std::string::npos) << text;
  EXPECT_EQ(m.events(), 7u);
}

TEST(Metrics, TheServiceExposesValidText) {
  TempDir dir("service_metrics");
  Served s(dir.path());
  const auto id = s.submit({{"mission_text", one_action("wait", " DURATION=\"1\"")}});
  ASSERT_GT(id, 0);
  s.wait_ended(id);
  for (int i = 0; i < 3; ++i) s.run(id);
  const auto stream = s.call("GET", "/api/v1/runs/" + std::to_string(id) + "/events");
  ASSERT_EQ(stream.status, 200);
  const Http h = s.call("GET", "/metrics");
  ASSERT_EQ(h.status, 200);
  const auto samples = parse_exposition(h.body);
  ASSERT_FALSE(samples.empty()) << h.body;
  EXPECT_GE(check_histograms(samples, "manobra_http_request_duration_seconds"), 3) << h.body;
  const auto value = [&](const std::string& name, const std::string& labels = "") {
    for (const auto& x : samples)
      if (x.name == name && x.labels_but_le == labels) return x.value;
    return -1.0;
  };
  EXPECT_GE(value("manobra_http_request_duration_seconds_count", "route=\"run\","), 3) << h.body;
  EXPECT_EQ(value("manobra_runs", "state=\"completed\","), 1) << h.body;
  EXPECT_EQ(value("manobra_runs", "state=\"paused\","), 0) << h.body;
  const auto lines = std::count(stream.body.begin(), stream.body.end(), '\n');
  EXPECT_GT(lines, 0);
  EXPECT_GE(value("manobra_sse_events_total"), 5) << h.body;  // the run's trace, streamed
  EXPECT_GE(value("manobra_sse_events_per_second"), 0) << h.body;
  EXPECT_GT(value("manobra_resident_memory_bytes"), 1 << 20) << h.body;
}

}  // namespace
}  // namespace manobra::service::test
