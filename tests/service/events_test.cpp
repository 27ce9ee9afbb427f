// The event streams: every trace line as one event, in order, resumed from Last-Event-ID,
// heartbeats while nothing happens, and a client that goes away mid-run leaves the run alone.
#include "service_test_util.h"

namespace manobra::service::test {
namespace {

struct Event {
  std::string id, name, data;
};

/// The events of a stream's body (comments such as heartbeats left out).
std::vector<Event> events_of(const std::string& body) {
  std::vector<Event> out;
  std::size_t from = 0;
  for (std::size_t end; (end = body.find("\n\n", from)) != std::string::npos; from = end + 2) {
    Event e;
    std::size_t at = from;
    while (at < end) {
      const std::size_t nl = std::min(body.find('\n', at), end);
      const std::string line = body.substr(at, nl - at);
      if (line.rfind("id: ", 0) == 0) e.id = line.substr(4);
      if (line.rfind("event: ", 0) == 0) e.name = line.substr(7);
      if (line.rfind("data: ", 0) == 0) e.data = line.substr(6);
      at = nl + 1;
    }
    if (!e.name.empty()) out.push_back(e);
  }
  return out;
}

std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> out;
  std::size_t from = 0;
  for (std::size_t nl; (nl = text.find('\n', from)) != std::string::npos; from = nl + 1)
    out.push_back(text.substr(from, nl - from));
  return out;
}

class Events : public ::testing::Test {
 protected:
  TempDir dir_{"service_events"};
  std::string stream(const Served& s, std::int64_t id, std::vector<std::string> headers = {},
                     const std::string& query = "") {
    headers.push_back("Authorization: Bearer " + s.token());
    const Http h = s.raw(request_text(
        "GET", "/api/v1/runs/" + std::to_string(id) + "/events" + query, s.host(), headers, ""));
    EXPECT_EQ(h.status, 200);
    EXPECT_EQ(h.headers.at("content-type"), "text/event-stream");
    return h.body;
  }
};

TEST_F(Events, AFinishedRunReplaysItsTraceLineForLine) {
  Served s(dir_.path());
  const auto id = s.submit({{"mission", "industrial_robot.mis"}});
  ASSERT_EQ(s.wait_ended(id), "completed");
  const auto trace = lines_of(s.call("GET", "/api/v1/runs/" + std::to_string(id) + "/trace").body);
  const auto events = events_of(stream(s, id));
  ASSERT_EQ(events.size(), trace.size() + 1);  // and the end
  for (std::size_t i = 0; i < trace.size(); ++i) {
    EXPECT_EQ(events[i].id, std::to_string(i + 1));
    EXPECT_EQ(events[i].data, trace[i]);
    EXPECT_NE(trace[i].find("\"event\":\"" + events[i].name + "\""), std::string::npos);
  }
  EXPECT_EQ(events.back().name, "end");
  EXPECT_EQ(events.back().data, "{\"id\":" + std::to_string(id) + ",\"state\":\"completed\"}");
}

TEST_F(Events, ALiveRunStreamsEveryEventInOrderWithHeartbeats) {
  Served s(dir_.path(), {"--heartbeat", "0.05"});
  const std::string mission =
      "<MMAN=\"a\">\n  <MAC=\"wait\" DURATION=\"0.6\"></MAC>\n  <TTRANS=\"done\" JPM=\"b\">\n"
      "</MMAN>\n<MMAN=\"b\">\n  <MAC=\"wait\" DURATION=\"0.6\"></MAC>\n"
      "  <TTRANS=\"done\" JPM=\"END\">\n</MMAN>\n";
  const auto id = s.submit({{"mission_text", mission}, {"clock", "realtime"}});
  ASSERT_GT(id, 0);
  const std::string body = stream(s, id, {}, "?token=" + s.token());  // as EventSource sends it
  EXPECT_NE(body.find(": heartbeat\n\n"), std::string::npos);
  const auto events = events_of(body);
  const auto trace = lines_of(slurp(dir_ / "runs" / std::to_string(id) / "trace.jsonl"));
  ASSERT_EQ(events.size(), trace.size() + 1);
  for (std::size_t i = 0; i < trace.size(); ++i) EXPECT_EQ(events[i].data, trace[i]);
  EXPECT_EQ(events.back().name, "end");
}

TEST_F(Events, LastEventIdResumesAfterIt) {
  Served s(dir_.path());
  const auto id = s.submit({{"mission", "industrial_robot.mis"}});
  ASSERT_EQ(s.wait_ended(id), "completed");
  const auto trace = lines_of(s.call("GET", "/api/v1/runs/" + std::to_string(id) + "/trace").body);
  ASSERT_GT(trace.size(), 5u);
  const auto events = events_of(stream(s, id, {"Last-Event-ID: 5"}));
  ASSERT_EQ(events.size(), trace.size() - 5 + 1);
  EXPECT_EQ(events[0].id, "6");
  EXPECT_EQ(events[0].data, trace[5]);
  EXPECT_EQ(
      s.call("GET", "/api/v1/runs/" + std::to_string(id) + "/events", "", {"Last-Event-ID: x"})
          .status,
      400);
}

TEST_F(Events, AClientThatGoesAwayDoesNotStallTheRun) {
  Served s(dir_.path());
  const auto id =
      s.submit({{"mission_text", one_action("wait", " DURATION=\"1\"")}, {"clock", "realtime"}});
  ASSERT_GT(id, 0);
  for (int i = 0; i < 3;
       ++i) {  // readers that leave after the first event, and one that never reads
    const int fd = connect_to(s.port());
    send_all(fd, request_text("GET", "/api/v1/runs/" + std::to_string(id) + "/events", s.host(),
                              {"Authorization: Bearer " + s.token()}, ""));
    if (i < 2)
      read_until(fd,
                 [](const std::string& all) { return all.find("id: 1\n") != std::string::npos; });
    ::close(fd);
  }
  EXPECT_EQ(s.wait_ended(id), "completed");
  EXPECT_EQ(s.call("GET", "/api/v1/health", "", {}, false).status, 200);
}

TEST_F(Events, OneStreamCarriesSeveralRunsAndResumesEach) {
  Served s(dir_.path());
  const auto a = s.submit({{"mission", "industrial_robot.mis"}});
  const auto b = s.submit({{"mission", "includes.mis"}, {"seed", 2}});
  ASSERT_EQ(s.wait_ended(a), "completed");
  ASSERT_EQ(s.wait_ended(b), "completed");
  const std::string target = "/api/v1/events?runs=" + std::to_string(a) + "," + std::to_string(b);
  const auto trace_a = lines_of(s.call("GET", "/api/v1/runs/" + std::to_string(a) + "/trace").body);
  const auto trace_b = lines_of(s.call("GET", "/api/v1/runs/" + std::to_string(b) + "/trace").body);
  const Http h = s.call("GET", target + "&token=" + s.token(), "", {}, false);
  ASSERT_EQ(h.status, 200);
  std::map<std::int64_t, std::vector<std::string>> got;
  std::size_t ends = 0;
  for (const auto& e : events_of(h.body)) {
    if (e.name == "end") {
      ++ends;
      continue;
    }
    const json d = json::parse(e.data);
    got[d["run"].get<std::int64_t>()].push_back(d["line"].dump());
  }
  EXPECT_EQ(ends, 2u);
  ASSERT_EQ(got[a].size(), trace_a.size());
  ASSERT_EQ(got[b].size(), trace_b.size());
  for (std::size_t i = 0; i < trace_b.size(); ++i)
    EXPECT_EQ(json::parse(got[b][i]), json::parse(trace_b[i]));
  // resumed from a position: only what comes after it, per run
  const std::string from =
      std::to_string(a) + ":" + std::to_string(trace_a.size()) + "," + std::to_string(b) + ":3";
  const auto resumed = events_of(s.call("GET", target, "", {"Last-Event-ID: " + from}).body);
  ASSERT_EQ(resumed.size(), trace_b.size() - 3 + 2);
  EXPECT_EQ(json::parse(resumed[0].data)["seq"], 4);
  EXPECT_EQ(s.call("GET", "/api/v1/events?runs=999").status, 404);
  EXPECT_EQ(s.call("GET", "/api/v1/events?runs=x").status, 400);
}

}  // namespace
}  // namespace manobra::service::test
