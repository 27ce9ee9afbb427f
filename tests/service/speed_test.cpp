// A real-time run's speed: POST /api/v1/runs takes it with clock "realtime" only and within the
// clock's bounds, keeps it with the run and hands it to the run.
#include "service_test_util.h"

namespace manobra::service::test {
namespace {

class Speed : public ::testing::Test {
 protected:
  TempDir dir_{"service_speed"};
};

/// 20 s of mission time.
const std::string kTwenty = one_action("wait", " DURATION=\"20\"");

TEST_F(Speed, ARealTimeRunGoesAtItsSpeedAndShowsIt) {
  Served s(dir_.path());
  const auto id = s.submit({{"mission_text", kTwenty}, {"clock", "realtime"}, {"speed", 200}});
  ASSERT_GT(id, 0);
  // About 0.1 s of wall time at speed 200; at speed 1 it would take 20 s (a sanity bound only).
  EXPECT_EQ(s.wait_ended(id, 15), "completed");
  const json run = s.run(id);
  EXPECT_EQ(run["speed"], 200.0) << run;
  EXPECT_EQ(run["request"]["speed"], 200) << run;
  const std::string trace = s.call("GET", "/api/v1/runs/" + std::to_string(id) + "/trace").body;
  EXPECT_NE(trace.find("\"event\":\"mission_end\",\"result\":\"completed\""), std::string::npos)
      << trace;
}

TEST_F(Speed, RealTimeIsSpeedOneUnlessGivenAndSimulatedHasNone) {
  Served s(dir_.path());
  const auto realtime =
      s.submit({{"mission_text", one_action("wait", " DURATION=\"0.1\"")}, {"clock", "realtime"}});
  const auto simulated = s.submit({{"mission_text", kTwenty}});
  ASSERT_GT(realtime, 0);
  ASSERT_GT(simulated, 0);
  EXPECT_EQ(s.wait_ended(realtime), "completed");
  EXPECT_EQ(s.wait_ended(simulated), "completed");
  EXPECT_EQ(s.run(realtime)["speed"], 1.0);
  EXPECT_FALSE(s.run(simulated).contains("speed")) << s.run(simulated);
}

TEST_F(Speed, ASpeedWithoutRealTimeOrOutOfBoundsIs400) {
  Served s(dir_.path());
  const auto refused = [&](json body, const std::string& says) {
    body["mission_text"] = kTwenty;
    const Http h = s.call("POST", "/api/v1/runs", body.dump());
    EXPECT_EQ(h.status, 400) << body << ": " << h.body;
    EXPECT_NE(h.body_json().value("detail", "").find(says), std::string::npos)
        << body << ": " << h.body;
  };
  refused({{"speed", 10}}, "\"speed\" needs \"clock\": \"realtime\"");
  refused({{"speed", 10}, {"clock", "simulated"}}, "\"speed\" needs \"clock\": \"realtime\"");
  for (const double bad : {0.0, 0.001, -1.0, 1000.5, 1e9})
    refused({{"speed", bad}, {"clock", "realtime"}}, "\"speed\" must be 0.01 to 1000");
  refused({{"speed", "fast"}, {"clock", "realtime"}}, "\"speed\" must be a number");
  EXPECT_EQ(s.call("GET", "/api/v1/runs").body_json()["total"], 0);  // none was stored
}

}  // namespace
}  // namespace manobra::service::test
