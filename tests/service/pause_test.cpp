// Pause and resume over the API: a real-time run's mission clock stops and goes on, its trace
// gets `paused` and `resumed`; simulated runs, fixed-wing vehicles and ended runs are refused.
#include <chrono>
#include <sstream>
#include <thread>

#include "service_test_util.h"

namespace manobra::service::test {
namespace {

class Pause : public ::testing::Test {
 protected:
  TempDir dir_{"service_pause"};
  std::string target(std::int64_t id, const std::string& what) const {
    return "/api/v1/runs/" + std::to_string(id) + "/" + what;
  }
};

/// The trace's lines whose event is `name`.
std::vector<json> events_named(const std::string& trace, const std::string& name) {
  std::vector<json> out;
  std::istringstream in(trace);
  for (std::string line; std::getline(in, line);) {
    const json j = json::parse(line, nullptr, false);
    if (j.is_object() && j.value("event", "") == name) out.push_back(j);
  }
  return out;
}

TEST_F(Pause, ARealTimeRunPausesAndResumes) {
  Served s(dir_.path());
  const auto id =
      s.submit({{"mission_text", one_action("wait", " DURATION=\"0.5\"")}, {"clock", "realtime"}});
  ASSERT_GT(id, 0);
  ASSERT_TRUE(wait_until([&] { return s.run(id)["live"]["events"].get<int>() >= 3; }, 30))
      << s.run(id);
  const Http paused = s.call("POST", target(id, "pause"));
  ASSERT_EQ(paused.status, 200) << paused.body;
  EXPECT_EQ(paused.body_json()["state"], "paused");
  EXPECT_EQ(s.call("POST", target(id, "pause")).status, 409);  // already paused
  EXPECT_EQ(s.run(id)["state"], "paused");
  // Held well past its 0.5 s of mission time: a paused run does not end.
  std::this_thread::sleep_for(std::chrono::milliseconds(1500));
  EXPECT_EQ(s.run(id)["state"], "paused");
  const Http resumed = s.call("POST", target(id, "resume"));
  ASSERT_EQ(resumed.status, 200) << resumed.body;
  EXPECT_EQ(s.wait_ended(id), "completed");
  EXPECT_EQ(s.call("POST", target(id, "resume")).status, 409);  // ended
  EXPECT_EQ(s.call("POST", target(id, "pause")).status, 409);
  const std::string trace = s.call("GET", target(id, "trace")).body;
  const auto p = events_named(trace, "paused"), r = events_named(trace, "resumed");
  ASSERT_EQ(p.size(), 1u) << trace;
  ASSERT_EQ(r.size(), 1u) << trace;
  EXPECT_EQ(p[0]["t"], r[0]["t"]) << trace;  // no mission time passed while paused
  EXPECT_LT(p[0]["t"].get<double>(), 0.5) << trace;
  EXPECT_TRUE(
      manobra::test::ends_with_mission_end(trace, "completed", "every sequence reached END"))
      << trace;
}

TEST_F(Pause, AbortWhilePausedEndsTheRunAborted) {
  Served s(dir_.path());
  const auto id =
      s.submit({{"mission_text", one_action("wait", " DURATION=\"60\"")}, {"clock", "realtime"}});
  ASSERT_GT(id, 0);
  ASSERT_TRUE(wait_until([&] { return s.run(id)["live"]["events"].get<int>() >= 3; }, 30));
  ASSERT_EQ(s.call("POST", target(id, "pause")).status, 200);
  EXPECT_EQ(s.call("POST", target(id, "abort")).status, 202);
  EXPECT_EQ(s.wait_ended(id), "aborted");
  const std::string trace = s.call("GET", target(id, "trace")).body;
  EXPECT_TRUE(manobra::test::ends_with_mission_end(trace, "aborted", "stop requested")) << trace;
}

TEST_F(Pause, SimulatedRunsFixedWingAndUnknownRunsAreRefused) {
  Served s(dir_.path());
  const auto sim = s.submit({{"mission_text", one_action("wait", " DURATION=\"1000000\"")}});
  ASSERT_GT(sim, 0);
  const Http h = s.call("POST", target(sim, "pause"));
  EXPECT_EQ(h.status, 409) << h.body;
  EXPECT_NE(h.body_json().value("detail", "").find("simulated"), std::string::npos) << h.body;
  s.call("POST", target(sim, "abort"));
  const auto plane = s.submit({{"mission_text", one_action("wait", " DURATION=\"60\"")},
                               {"clock", "realtime"},
                               {"map", "cave.bt"},
                               {"vehicle", "fixed_wing"}});
  ASSERT_GT(plane, 0);
  const Http f = s.call("POST", target(plane, "pause"));
  EXPECT_EQ(f.status, 409) << f.body;
  EXPECT_NE(f.body_json().value("detail", "").find("fixed-wing"), std::string::npos) << f.body;
  s.call("POST", target(plane, "abort"));
  EXPECT_EQ(s.call("POST", target(12345, "pause")).status, 404);
  EXPECT_EQ(s.call("GET", target(sim, "pause")).status, 405);
  s.wait_ended(sim);
  s.wait_ended(plane);
}

TEST_F(Pause, APausedRunIsInterruptedWhenTheServiceDies) {
  std::int64_t id = 0;
  {
    Served s(dir_.path());
    id =
        s.submit({{"mission_text", one_action("wait", " DURATION=\"60\"")}, {"clock", "realtime"}});
    ASSERT_GT(id, 0);
    ASSERT_TRUE(wait_until([&] { return s.run(id)["live"]["events"].get<int>() >= 3; }, 30));
    ASSERT_EQ(s.call("POST", target(id, "pause")).status, 200);
    s.kill();
  }
  Served again(dir_.path());
  EXPECT_EQ(again.run(id)["state"], "interrupted");
}

}  // namespace
}  // namespace manobra::service::test
