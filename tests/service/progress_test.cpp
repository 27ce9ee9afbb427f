// The progress of the active planning action (GET /api/v1/runs/{id}, live.progress), on the
// shipped warehouse patrol: read from the trace, the ETA of each flown leg is when it arrives.
#include "progress.h"

#include <sstream>

#include "service_test_util.h"

namespace manobra::service::test {
namespace {

using detail::Progress;

class RunProgress : public ::testing::Test {
 protected:
  TempDir dir_{"service_progress"};
};

const json kPatrol = {{"mission", "planning/warehouse_patrol.mis"}, {"map", "warehouse.bt"}};

std::vector<json> trace_events(const std::string& trace) {
  std::vector<json> out;
  std::istringstream in(trace);
  for (std::string line; std::getline(in, line);) out.push_back(json::parse(line));
  return out;
}

TEST_F(RunProgress, EachFlownLegArrivesAtItsEta) {
  Served s(dir_.path());
  const auto id = s.submit(kPatrol);
  ASSERT_GT(id, 0) << s.output();
  ASSERT_EQ(s.wait_ended(id, 120), "completed") << s.run(id);
  EXPECT_TRUE(s.run(id)["live"]["progress"].is_null()) << s.run(id);  // nothing flies now
  const auto events =
      trace_events(s.call("GET", "/api/v1/runs/" + std::to_string(id) + "/trace").body);
  Progress progress;
  json flying;  // the report just after the leg's plan
  double plan_t = 0, duration = 0;
  int legs = 0, waypoint_legs = 0;
  for (const auto& e : events) {
    progress.on_event(e);
    const std::string name = e.value("event", "");
    const double t = e.value("t", 0.0);
    if (name == "plan" && e.contains("duration")) {
      flying = progress.report(t);
      plan_t = t;
      duration = e["duration"].get<double>();
      ASSERT_EQ(flying["phase"], "flying") << flying;
      EXPECT_EQ(flying["flown"], 0.0);
      EXPECT_EQ(flying["remaining"], e["length"]);
      EXPECT_EQ(flying["eta"], e["duration"]);
      EXPECT_GT(flying["speed"].get<double>(), 0.0);
      const double half = e["duration"].get<double>() / 2;
      const json mid = progress.report(t + half);
      EXPECT_NEAR(mid["flown"].get<double>(), e["length"].get<double>() / 2, 1e-9) << mid;
      EXPECT_NEAR(mid["eta"].get<double>(), half, 1e-9) << mid;
      if (flying.contains("legs")) ++waypoint_legs;
    }
    if (name == "arrived") {
      ASSERT_FALSE(flying.is_null()) << e;
      const json done = progress.report(t);
      EXPECT_EQ(done["phase"], "arrived");
      EXPECT_EQ(done["remaining"], 0.0);
      EXPECT_EQ(done["eta"], 0.0);
      // It arrives when the plan said, to within the 10 ms steps it advances by.
      EXPECT_NEAR(t, plan_t + duration, 0.021) << e;
      ++legs;
    }
    if (name == "action_end" || name == "action_halt") {
      const json after = progress.report(t);
      if (!after.is_null()) {
        EXPECT_NE(after["action"], e["action"]) << after;
      }
    }
  }
  EXPECT_GE(legs, 8);  // at least the arrivals its shipped test counts (3 + 1 + 1 + 3)
  EXPECT_GT(waypoint_legs, 0);
}

TEST_F(RunProgress, ARealTimeRunReportsItsLegInFlight) {
  Served s(dir_.path());
  json body = kPatrol;
  body["clock"] = "realtime";
  const auto id = s.submit(body);
  ASSERT_GT(id, 0) << s.output();
  json p;
  ASSERT_TRUE(wait_until(
      [&] {
        p = s.run(id)["live"]["progress"];
        return p.is_object() && p.value("phase", "") == "flying";
      },
      60))
      << s.run(id);
  EXPECT_EQ(p["maneuver"], "to_aisle") << p;
  EXPECT_EQ(p["leg"], 1) << p;
  EXPECT_GE(p["remaining"].get<double>(), 0.0);
  EXPECT_LE(p["flown"].get<double>(), p["length"].get<double>());
  EXPECT_GE(p["eta"].get<double>(), 0.0);
  s.call("POST", "/api/v1/runs/" + std::to_string(id) + "/abort");
  EXPECT_EQ(s.wait_ended(id), "aborted");
}

}  // namespace
}  // namespace manobra::service::test
