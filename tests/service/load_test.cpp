// Load over loopback, bounded in count and time: many runs submitted at once beyond --max-runs
// (a 429 is retried: none lost) and watched by many event-stream clients (every stream equals its
// trace file line for line), the service's memory bounded; and the latency from a line written
// to a trace to an event-stream client receiving it. Small counts by default; the figures of
// docs/service.md come from larger ones (MANOBRA_LOAD_* below). Figures are printed, never
// asserted: the machine is shared.
#include <fcntl.h>
#include <fmt/format.h>

#include <algorithm>
#include <atomic>
#include <condition_variable>
#include <cstdlib>
#include <deque>
#include <fstream>
#include <mutex>
#include <random>
#include <sstream>
#include <thread>

#include "manobra/service/service.h"
#include "service_test_util.h"

namespace manobra::service::test {
namespace {

using SteadyClock = std::chrono::steady_clock;

int env_int(const char* name, int fallback) {
  const char* v = std::getenv(name);
  return v != nullptr && *v != '\0' ? std::atoi(v) : fallback;
}

double percentile(std::vector<double> v, double p) {
  if (v.empty()) return 0;
  std::sort(v.begin(), v.end());
  return v[std::min(v.size() - 1, static_cast<std::size_t>(p * static_cast<double>(v.size())))];
}

/// VmRSS of process `pid` in bytes (0 when it is gone).
std::uint64_t rss_of(pid_t pid) {
  std::ifstream in("/proc/" + std::to_string(pid) + "/status");
  for (std::string line; std::getline(in, line);)
    if (line.rfind("VmRSS:", 0) == 0) return std::stoull(line.substr(6)) * 1024;
  return 0;
}

/// The children of `pid` that run `manobra run` (from /proc/*/stat and cmdline).
std::vector<pid_t> run_children_of(pid_t pid) {
  std::vector<pid_t> out;
  std::error_code ec;
  for (const auto& e : fs::directory_iterator("/proc", ec)) {
    const std::string name = e.path().filename().string();
    if (name.find_first_not_of("0123456789") != std::string::npos) continue;
    std::ifstream in(e.path() / "stat");
    std::string stat;
    std::getline(in, stat);
    const auto close = stat.rfind(')');
    if (close == std::string::npos) continue;
    std::istringstream rest(stat.substr(close + 2));
    char state = 0;
    pid_t ppid = 0;
    rest >> state >> ppid;
    if (ppid != pid) continue;
    std::ifstream cmd(e.path() / "cmdline");
    std::string exe, sub;
    std::getline(cmd, exe, '\0');
    std::getline(cmd, sub, '\0');
    if (sub == "run") out.push_back(std::stoi(name));
  }
  return out;
}

/// An event stream read as it comes: each event's id and data handed to `on_event` (false:
/// stop); returns when the server closes or `on_event` says stop.
void read_stream(
    int fd,
    const std::function<bool(std::uint64_t, const std::string&, const std::string&)>& on_event) {
  std::string buf;
  char chunk[65536];
  bool body = false;
  for (;;) {
    const ssize_t n = ::recv(fd, chunk, sizeof chunk, 0);
    if (n <= 0) return;
    buf.append(chunk, static_cast<std::size_t>(n));
    if (!body) {
      const auto end = buf.find("\r\n\r\n");
      if (end == std::string::npos) continue;
      buf.erase(0, end + 4);
      body = true;
    }
    std::size_t at;
    while ((at = buf.find("\n\n")) != std::string::npos) {
      std::string block = buf.substr(0, at);
      buf.erase(0, at + 2);
      std::uint64_t id = 0;
      std::string event, data;
      std::istringstream lines(block);
      for (std::string line; std::getline(lines, line);) {
        if (!line.empty() && line.back() == '\r') line.pop_back();
        if (line.rfind("id: ", 0) == 0) id = std::strtoull(line.c_str() + 4, nullptr, 10);
        if (line.rfind("event: ", 0) == 0) event = line.substr(7);
        if (line.rfind("data: ", 0) == 0) data = line.substr(6);
      }
      if (!event.empty() && !on_event(id, event, data)) return;
    }
  }
}

int open_stream(int port, const std::string& host, const std::string& token,
                const std::string& target) {
  const int fd = connect_to(port);
  if (fd < 0) return -1;
  send_all(fd, "GET " + target + " HTTP/1.1\r\nHost: " + host + "\r\nAuthorization: Bearer " +
                   token + "\r\n\r\n");
  return fd;
}

// A mission of a few events per 0.1 s of mission time: a variable toggled by two maneuvers until
// its time limit (20 s: it ends `timeout`); simulated, it runs in milliseconds.
constexpr const char* kChatty = R"(<VAR>
{N="x" TYPE="unsigned char" VAL="0"}
</VAR>
<MMAN="a">
  <MAC="set" VAR="x" VAL="1"></MAC>
  <TTRANS="elapsed" SECONDS="0.1" JPM="b">
</MMAN>
<MMAN="b">
  <MAC="set" VAR="x" VAL="0"></MAC>
  <TTRANS="elapsed" SECONDS="0.1" JPM="a">
</MMAN>
)";

TEST(Load, ManyRunsAndClientsLoseNothing) {
  const int runs = env_int("MANOBRA_LOAD_RUNS", 6);
  const int max_runs = env_int("MANOBRA_LOAD_MAX_RUNS", 2);
  const int clients = env_int("MANOBRA_LOAD_CLIENTS", 3);
  TempDir dir("service_load");
  Served s(dir.path(), {"--max-runs", std::to_string(max_runs)});
  ASSERT_GT(s.port(), 0) << s.output();
  const pid_t service = s.child().pid();
  const json body = {{"mission_text", kChatty}, {"until", 20}};

  std::mutex mutex;
  std::condition_variable cv;
  std::deque<std::int64_t> queue;
  std::vector<std::int64_t> ids;
  bool submitted = false;
  std::atomic<int> retries{0};
  std::atomic<bool> done{false};
  const auto start = SteadyClock::now();
  const auto deadline = start + std::chrono::seconds(env_int("MANOBRA_LOAD_SECONDS", 300));

  // Submitted at once: several submitters, each taking the next run, retrying a 429.
  std::atomic<int> next{0}, submitting{std::min(runs, 16)};
  const auto submit = [&] {
    while (next++ < runs && SteadyClock::now() < deadline) {
      for (;;) {
        const Http h = s.call("POST", "/api/v1/runs", body.dump());
        if (h.status == 201) {
          std::lock_guard lock(mutex);
          queue.push_back(h.body_json()["id"].get<std::int64_t>());
          ids.push_back(queue.back());
          cv.notify_all();
          break;
        }
        if (h.status != 429) {  // full: retried once a run has ended; anything else is a failure
          ADD_FAILURE() << h.status << " " << h.body;
          break;
        }
        ++retries;
        std::this_thread::sleep_for(std::chrono::milliseconds(5));
        if (SteadyClock::now() > deadline) break;
      }
    }
    std::lock_guard lock(mutex);
    if (--submitting == 0) submitted = true;
    cv.notify_all();
  };
  std::vector<std::thread> submitters;
  for (int i = 0, n = submitting.load(); i < n; ++i) submitters.emplace_back(submit);

  std::atomic<std::uint64_t> events{0};
  std::atomic<int> complete{0}, mismatched{0};
  std::vector<std::thread> watchers;
  for (int c = 0; c < clients; ++c) {
    watchers.emplace_back([&] {
      for (;;) {
        std::int64_t id = 0;
        {
          std::unique_lock lock(mutex);
          cv.wait(lock, [&] { return !queue.empty() || submitted; });
          if (queue.empty()) return;
          id = queue.front();
          queue.pop_front();
        }
        std::vector<std::string> got;
        std::string end_state;
        const int fd = open_stream(s.port(), s.host(), s.token(),
                                   "/api/v1/runs/" + std::to_string(id) + "/events");
        read_stream(fd, [&](std::uint64_t seq, const std::string& event, const std::string& data) {
          if (event == "end") {
            end_state = json::parse(data).value("state", "");
            return false;
          }
          if (seq != got.size() + 1) return false;  // out of order: the comparison fails
          got.push_back(data);
          return true;
        });
        ::close(fd);
        events += got.size();
        std::vector<std::string> trace;
        std::ifstream in(dir.path() / "runs" / std::to_string(id) / "trace.jsonl");
        for (std::string line; std::getline(in, line);) trace.push_back(line);
        if (got == trace && !trace.empty() && end_state == "timeout")
          ++complete;
        else
          ++mismatched;
      }
    });
  }

  std::vector<double> get_ms;
  std::uint64_t max_rss = 0, child_rss_sum = 0, child_samples = 0;
  std::thread poller([&] {
    std::mt19937 pick(1);
    while (!done.load()) {
      std::int64_t id = 0;
      {
        std::lock_guard lock(mutex);
        if (!ids.empty()) id = ids[pick() % ids.size()];
      }
      if (id > 0) {
        const auto from = SteadyClock::now();
        const Http h = s.call("GET", "/api/v1/runs/" + std::to_string(id));
        if (h.status == 200)
          get_ms.push_back(
              std::chrono::duration<double, std::milli>(SteadyClock::now() - from).count());
      }
      max_rss = std::max(max_rss, rss_of(service));
      for (const pid_t child : run_children_of(service)) {
        if (const auto r = rss_of(child); r > 0) {
          child_rss_sum += r;
          ++child_samples;
        }
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
  });

  for (auto& t : submitters) t.join();
  for (auto& w : watchers) w.join();
  const double seconds = std::chrono::duration<double>(SteadyClock::now() - start).count();
  done = true;
  poller.join();
  EXPECT_EQ(static_cast<int>(ids.size()), runs) << "runs lost before they were accepted";
  EXPECT_EQ(complete.load(), runs) << mismatched.load() << " streams differ from their traces";
  // Bounded: the service holds no trace in memory; 256 MiB is far above what it needs.
  EXPECT_LT(max_rss, 256u << 20);
  const std::string figures = fmt::format(
      "{} runs (--max-runs {}, {} 429s retried), {} clients: {} events in {:.2f} s = {:.0f} "
      "events/s delivered; GET /runs/{{id}} p50 {:.2f} ms p99 {:.2f} ms ({} requests); service "
      "RSS max {:.1f} MiB; run child RSS mean {:.1f} MiB",
      runs, max_runs, retries.load(), clients, events.load(), seconds,
      static_cast<double>(events.load()) / seconds, percentile(get_ms, 0.5),
      percentile(get_ms, 0.99), get_ms.size(), static_cast<double>(max_rss) / (1 << 20),
      child_samples ? static_cast<double>(child_rss_sum) / child_samples / (1 << 20) : 0.0);
  std::cout << "load: " << figures << '\n';
  RecordProperty("figures", figures);
}

TEST(Load, LatencyFromTraceLineToStreamClient) {
  const int rate = env_int("MANOBRA_LOAD_RATE", 200);
  const int count = env_int("MANOBRA_LOAD_EVENTS", 200);
  const int clients = env_int("MANOBRA_LOAD_LATENCY_CLIENTS", 1);
  TempDir dir("service_latency");
  // The run's child only waits (the writer below plays its part); check goes to manobra.
  const fs::path fake = dir.path() / "fake-manobra";
  write_file(fake, std::string("#!/bin/sh\nif [ \"$1\" = run ]; then exec sleep 600; fi\nexec '") +
                       MANOBRA_EXE + "' \"$@\"\n");
  fs::permissions(fake, fs::perms::owner_all);
  ServiceOptions o;
  o.port = 0;
  o.root = dir.path();
  o.maps = fs::path(MANOBRA_SOURCE_DIR) / "maps";
  o.store = dir.path() / "runs.db";
  o.executable = fake.string();
  o.grace = 0.2;
  auto service = Service::create(o);
  ASSERT_TRUE(service) << service.error();
  std::thread serving([&] { (*service)->run(); });
  const int port = (*service)->port();
  const std::string host = "127.0.0.1:" + std::to_string(port), token = (*service)->token();
  const auto call = [&](const std::string& method, const std::string& target,
                        const std::string& b = "") {
    const int fd = connect_to(port);
    send_all(fd, request_text(method, target, host, {"Authorization: Bearer " + token}, b));
    const Http h = parse_response(read_until(fd));
    ::close(fd);
    return h;
  };
  const Http submitted =
      call("POST", "/api/v1/runs",
           json({{"mission_text", one_action("wait", " DURATION=\"600\"")}}).dump());
  ASSERT_EQ(submitted.status, 201) << submitted.body;
  const auto id = submitted.body_json()["id"].get<std::int64_t>();
  ASSERT_TRUE(wait_until(
      [&] {
        return call("GET", "/api/v1/runs/" + std::to_string(id)).body_json()["state"] == "running";
      },
      30));

  std::vector<std::vector<double>> latencies(static_cast<std::size_t>(clients));
  std::atomic<int> connected{0};
  std::vector<std::thread> readers;
  for (int c = 0; c < clients; ++c) {
    readers.emplace_back([&, c] {
      const int fd =
          open_stream(port, host, token, "/api/v1/runs/" + std::to_string(id) + "/events");
      ++connected;
      read_stream(fd, [&](std::uint64_t, const std::string&, const std::string& data) {
        const auto now = SteadyClock::now().time_since_epoch().count();
        const json j = json::parse(data, nullptr, false);
        if (!j.is_object() || !j.contains("stamp")) return true;
        latencies[static_cast<std::size_t>(c)].push_back(
            static_cast<double>(now - j["stamp"].get<std::int64_t>()) / 1e6);
        return static_cast<int>(latencies[static_cast<std::size_t>(c)].size()) < count;
      });
      ::close(fd);
    });
  }
  wait_until([&] { return connected.load() == clients; }, 10);
  std::this_thread::sleep_for(std::chrono::milliseconds(200));  // the streams are open
  const fs::path trace = dir.path() / "runs" / std::to_string(id) / "trace.jsonl";
  const int out = ::open(trace.c_str(), O_WRONLY | O_CREAT | O_APPEND | O_CLOEXEC, 0644);
  ASSERT_GE(out, 0);
  const auto from = SteadyClock::now();
  for (int k = 0; k < count; ++k) {
    std::this_thread::sleep_until(from + std::chrono::microseconds(1'000'000LL * k / rate));
    const std::string line = fmt::format("{{\"t\":{},\"event\":\"probe\",\"stamp\":{}}}\n", k,
                                         SteadyClock::now().time_since_epoch().count());
    ASSERT_EQ(::write(out, line.data(), line.size()), static_cast<ssize_t>(line.size()));
  }
  ::close(out);
  for (auto& r : readers) r.join();
  call("POST", "/api/v1/runs/" + std::to_string(id) + "/abort");
  (*service)->request_stop();
  serving.join();
  std::vector<double> all;
  for (const auto& l : latencies) {
    EXPECT_EQ(static_cast<int>(l.size()), count) << "a client missed events";
    all.insert(all.end(), l.begin(), l.end());
  }
  const std::string figures = fmt::format(
      "{} events at {}/s to {} client(s): latency p50 {:.2f} ms p99 {:.2f} ms max {:.2f} ms", count,
      rate, clients, percentile(all, 0.5), percentile(all, 0.99), percentile(all, 1.0));
  std::cout << "latency: " << figures << '\n';
  RecordProperty("figures", figures);
}

}  // namespace
}  // namespace manobra::service::test
