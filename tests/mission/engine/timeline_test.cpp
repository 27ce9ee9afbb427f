// The terminal timeline: what a person watching a run reads.
#include <gtest/gtest.h>

#include <cmath>
#include <sstream>

#include "manobra/mission/trace.h"

namespace manobra::mission::test {
namespace {

Event exec_event(Micros t, std::string status = "true") {
  Event e;
  e.t = t;
  e.event = "exec";
  e.sequence = "main";
  e.maneuver = "traverse";
  e.transition = "low_light";
  e.status = std::move(status);
  return e;
}

Event transition_event(Micros t) {
  Event e;
  e.t = t;
  e.event = "transition";
  e.sequence = "main";
  e.maneuver = "traverse";
  e.transition = "done";
  e.target = "return";
  return e;
}

TEST(Timeline, RepeatedExecuteRunsShowOnceThenAsOneCountedLine) {
  std::ostringstream out;
  TimelineSink sink(out);
  for (Micros t = 1'000'000; t <= 3'000'000; t += 500'000) sink.on_event(exec_event(t));
  sink.on_event(transition_event(3'200'000));
  EXPECT_EQ(out.str(),
            "         1  [main] traverse exec low_light (test true)\n"
            "         3  [main] traverse exec low_light (test true), 4 more times since 1.5\n"
            "       3.2  [main] traverse --done--> return\n");
}

TEST(Timeline, AnExecWithAnotherOutcomeIsShownAtOnce) {
  std::ostringstream out;
  TimelineSink sink(out);
  sink.on_event(exec_event(1'000'000));
  sink.on_event(exec_event(1'500'000));
  sink.on_event(exec_event(2'000'000, "false"));
  sink.on_event(exec_event(2'500'000));
  EXPECT_EQ(out.str(),
            "         1  [main] traverse exec low_light (test true)\n"
            "       1.5  [main] traverse exec low_light (test true), 1 more time since 1.5\n"
            "         2  [main] traverse exec low_light (test false)\n"
            "       2.5  [main] traverse exec low_light (test true)\n");
}

TEST(Timeline, VerboseShowsEveryExec) {
  std::ostringstream out;
  TimelineSink sink(out, /*verbose=*/true);
  sink.on_event(exec_event(1'000'000));
  sink.on_event(exec_event(1'500'000));
  EXPECT_EQ(out.str(),
            "         1  [main] traverse exec low_light (test true)\n"
            "       1.5  [main] traverse exec low_light (test true)\n");
}

TEST(Trace, BytesThatAreNotUtf8AreEscapedInTheTraceAndTheTimeline) {
  // A mission path in Latin-1 and a message cut inside "túnel": the trace line stays JSON (the
  // byte as the text \xHH), the timeline shows the same.
  Event e;
  e.t = 0;
  e.event = "mission_start";
  e.message = "/m/caf\xe9.mis";
  EXPECT_EQ(to_json_line(e), R"({"t":0,"event":"mission_start","message":"/m/caf\\xE9.mis"})");
  e.event = "error";
  e.maneuver = "t\xc3";
  e.message = "in t\xc3";
  std::ostringstream out;
  TimelineSink sink(out);
  sink.on_event(e);
  EXPECT_EQ(out.str(), "         0  error in t\\xC3: in t\\xC3\n");
  const std::string line = to_json_line(e);
  EXPECT_NE(line.find(R"("maneuver":"t\\xC3")"), std::string::npos) << line;
}

TEST(Trace, PointsAreWrittenAsArraysOfXyz) {
  Event e;
  e.t = 1'500'000;
  e.event = "plan";
  e.fields.push_back({"length", 2.5});
  e.fields.push_back({"path", EventPoints{{0, 0.5, 1.25}, {2, -1, std::nan("")}}});
  e.fields.push_back({"none", EventPoints{}});
  EXPECT_EQ(to_json_line(e),
            R"({"t":1.5,"event":"plan","length":2.5,"path":[[0,0.5,1.25],[2,-1,null]],"none":[]})");
}

}  // namespace
}  // namespace manobra::mission::test
