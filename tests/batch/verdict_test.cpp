// Verdicts: every expectation kind, held and broken, over inline traces.
#include "manobra/batch/verdict.h"

#include <gtest/gtest.h>

namespace manobra::batch::test {
namespace {

const std::string kTrace =
    R"({"t":0,"event":"mission_start","message":"m.mis","step":0.01,"seed":3,"sequences":1}
{"t":0,"event":"maneuver_enter","sequence":"main","maneuver":"a"}
{"t":0.5,"event":"plan","sequence":"main","maneuver":"a","action":"goto","length":4.5,"min_clearance":0.75}
{"t":1,"event":"transition","sequence":"main","maneuver":"a","transition":"done","target":"b"}
{"t":1,"event":"maneuver_enter","sequence":"main","maneuver":"b"}
{"t":1.2,"event":"arrived","sequence":"main","maneuver":"b","clearance":0.4}
{"t":1.5,"event":"mission_end","result":"completed","message":"every sequence reached END"}
)";

TraceFacts facts(const std::string& text = kTrace, const Expectations& x = {}) {
  auto f = read_trace(text, x);
  EXPECT_TRUE(f) << f.error();
  return f ? *f : TraceFacts{};
}

TEST(ReadTrace, CollectsTheFacts) {
  const auto f = facts();
  EXPECT_TRUE(f.ended);
  EXPECT_EQ(f.result, "completed");
  EXPECT_EQ(f.mission_time, 1.5);
  EXPECT_EQ(f.entered, (std::vector<std::string>{"a", "b"}));
  EXPECT_EQ(f.clearances, 2u);
  EXPECT_EQ(f.least_clearance, 0.4);
  EXPECT_EQ(f.collisions, 0u);
  EXPECT_EQ(f.events, 7u);
}

TEST(ReadTrace, RefusesLinesThatAreNotEvents) {
  EXPECT_EQ(read_trace("{\"t\":0,\"event\":\"a\"}\n{\"t\":0,\"ev").error(),
            "trace line 2: not a JSON object");
  EXPECT_EQ(read_trace("[1]\n").error(), "trace line 1: not a JSON object");
  EXPECT_EQ(read_trace("{\"event\":\"x\"}\n").error(), "trace line 1: no \"t\" and \"event\"");
}

TEST(ReadTrace, KeepsBoundedFactsWhateverTheTracesLength) {
  // 100 000 error events: every one counted, the first kMaxErrors and the last kept.
  std::string text;
  for (int i = 0; i < 100'000; ++i)
    text += "{\"t\":" + std::to_string(i) + ",\"event\":\"error\",\"message\":\"e" +
            std::to_string(i) + "\",\"clearance\":" + std::to_string(1000 - i % 1000) + "}\n";
  const auto f = facts(text);
  EXPECT_EQ(f.events, 100'000u);
  EXPECT_EQ(f.error_count, 100'000u);
  EXPECT_EQ(f.errors.size(), TraceFacts::kMaxErrors);
  EXPECT_EQ(f.errors.front(), "e0");
  EXPECT_EQ(f.last_error, "e99999");
  EXPECT_EQ(f.clearances, 100'000u);
  EXPECT_EQ(f.least_clearance, 1.0);
}

TEST(ReadTrace, TheFirstBadLineEndsTheReading) {
  TraceReader reader;
  EXPECT_TRUE(reader.add_line(R"({"t":0,"event":"a"})"));
  EXPECT_EQ(reader.add_too_long_line(16).error(), "trace line 2: longer than 16 bytes");
  EXPECT_EQ(reader.add_line(R"({"t":1,"event":"b"})").error(),
            "trace line 2: longer than 16 bytes");
  EXPECT_EQ(reader.facts().events, 1u);
}

TEST(Check, NoMissionEndFails) {
  const auto f = facts("{\"t\":0,\"event\":\"mission_start\"}\n");
  EXPECT_EQ(check({}, f), std::vector<std::string>{"the trace has no mission_end"});
}

TEST(Check, Result) {
  Expectations x;
  EXPECT_TRUE(check(x, facts()).empty());
  x.result = "aborted";
  EXPECT_EQ(check(x, facts()), std::vector<std::string>{"result completed (expected aborted)"});
  x.result.reset();  // any
  EXPECT_TRUE(check(x, facts()).empty());
}

TEST(Check, AResultWithFailedActionsSaysWhichFailed) {
  const auto f = facts(
      "{\"t\":2,\"event\":\"mission_end\",\"result\":\"completed with failures\",\"message\":"
      "\"every sequence reached END; 1 action failed: goto in a at 1 s\",\"failed_actions\":1}\n");
  EXPECT_EQ(f.result, "completed with failures");
  EXPECT_EQ(f.failed_actions, 1);
  Expectations x;  // completed by default
  EXPECT_EQ(check(x, f),
            std::vector<std::string>{"result completed with failures (expected completed): every "
                                     "sequence reached END; 1 action failed: goto in a at 1 s"});
  x.result = "completed with failures";
  EXPECT_TRUE(check(x, f).empty());
}

TEST(Check, VisitedAndNotVisited) {
  Expectations x;
  x.visited = {"a", "b"};
  x.not_visited = {"c"};
  EXPECT_TRUE(check(x, facts()).empty());
  x.visited = {"a", "c"};
  x.not_visited = {"b"};
  EXPECT_EQ(check(x, facts()),
            (std::vector<std::string>{"maneuver c was never visited",
                                      "maneuver b was visited (it must not be)"}));
}

TEST(Check, MaxMissionTime) {
  Expectations x;
  x.max_mission_time = 1.5;
  EXPECT_TRUE(check(x, facts()).empty());
  x.max_mission_time = 1.49;
  EXPECT_EQ(check(x, facts()), std::vector<std::string>{"mission time 1.5 s (at most 1.49 s)"});
}

TEST(Check, MinClearanceOverEveryClearanceField) {
  Expectations x;
  x.min_clearance = 0.4;
  EXPECT_TRUE(check(x, facts()).empty());
  x.min_clearance = 0.5;
  EXPECT_EQ(check(x, facts()),
            std::vector<std::string>{"minimum clearance 0.4 m (at least 0.5 m)"});
  const auto bare = facts("{\"t\":2,\"event\":\"mission_end\",\"result\":\"completed\"}\n");
  EXPECT_EQ(check(x, bare),
            std::vector<std::string>{"no clearance in the trace (expected at least 0.5 m)"});
}

TEST(Check, NoCollision) {
  Expectations x;
  x.no_collision = true;
  EXPECT_TRUE(check(x, facts()).empty());
  const auto hit = facts(
      "{\"t\":3.25,\"event\":\"collision\",\"message\":\"box\"}\n{\"t\":4,\"event\":\"collision\"}"
      "\n"
      "{\"t\":5,\"event\":\"mission_end\",\"result\":\"completed\"}\n");
  EXPECT_EQ(check(x, hit), std::vector<std::string>{"2 collision(s), the first at 3.25 s"});
}

TEST(Check, TraceConditions) {
  Expectations x;
  TraceCondition fired{"transition", {{"target", "b"}, {"transition", "done"}}, 1.01, 1,
                       false,        "transition target=b before 1.01"};
  TraceCondition numeric{"plan", {{"length", "4.5"}}, std::nullopt, std::nullopt, false, "plan"};
  TraceCondition absent{"error", {}, std::nullopt, std::nullopt, true, "error"};
  x.trace = {fired, numeric, absent};
  EXPECT_TRUE(check(x, facts(kTrace, x)).empty());
  fired.before = 1;  // before is exclusive
  fired.text = "transition target=b before 1";
  numeric.match = {{"length", "4.50001"}};
  numeric.text = "plan length=4.50001";
  absent.event = "arrived";
  absent.text = "arrived";
  x.trace = {fired, numeric, absent};
  EXPECT_EQ(check(x, facts(kTrace, x)),
            (std::vector<std::string>{"trace has no transition target=b before 1",
                                      "trace has no plan length=4.50001",
                                      "trace has arrived (it must not)"}));
}

}  // namespace
}  // namespace manobra::batch::test
