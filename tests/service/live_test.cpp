// The live state of GET /api/v1/runs/{id}, kept as the trace grows: after any number of lines
// it is the state read from the whole trace so far (the reference below, the way it was read on
// every request before), on the shipped missions' traces; its memory is bounded.
#include "live.h"

#include <fstream>
#include <map>
#include <set>

#include "command.h"
#include "service_test_util.h"

namespace manobra::service::test {
namespace {

using detail::LiveRuns;
using detail::LiveState;

/// The reference: the live state read from the whole trace at once.
json reference_state(const fs::path& trace, double clock_rate) {
  std::ifstream in(trace, std::ios::binary);
  detail::Progress progress;
  std::map<std::string, std::set<std::string>> maneuvers;
  std::set<std::string> actions;
  json variables = json::object();
  std::uint64_t events = 0;
  json last_t = nullptr;
  std::string line;
  while (std::getline(in, line)) {
    ++events;
    const auto e = json::parse(line, nullptr, false);
    if (!e.is_object()) continue;
    const std::string name = e.value("event", "");
    const std::string seq = e.value("sequence", "");
    const std::string man = e.value("maneuver", "");
    last_t = e.value("t", json(nullptr));
    if (name == "maneuver_enter") maneuvers[seq].insert(man);
    if (name == "maneuver_exit") maneuvers[seq].erase(man);
    const std::string act = man + ":" + e.value("action", "");
    if (name == "action_start") actions.insert(act);
    if (name == "action_end" || name == "action_halt") actions.erase(act);
    if (name == "var_set" && e.contains("var")) variables[e.value("var", "")] = e["value"];
    progress.on_event(e);
  }
  const double now =
      (last_t.is_number() ? last_t.get<double>() : 0.0) + detail::mission_ahead(trace, clock_rate);
  json active = json::object();
  for (const auto& [seq, names] : maneuvers)
    if (!names.empty()) active[seq] = names;
  return {{"active_maneuvers", active}, {"running_actions", actions},
          {"variables", variables},     {"t", last_t},
          {"events", events},           {"progress", progress.report(now)}};
}

class Live : public ::testing::Test {
 protected:
  TempDir dir_{"service_live"};

  /// The trace of a shipped mission (under missions/), over `map` (under maps/) when given.
  std::string shipped_trace(const std::string& mission, const std::string& map = "") {
    const fs::path trace = dir_ / "shipped.jsonl";
    std::string command = std::string("'" MANOBRA_EXE "' run '") + MANOBRA_SOURCE_DIR +
                          "/missions/" + mission + "' -q --trace '" + trace.string() + "' --log '" +
                          (dir_ / "m.log").string() + "'";
    if (!map.empty())
      command += std::string(" --map '") + MANOBRA_SOURCE_DIR + "/maps/" + map + "'";
    const auto r = manobra::test::run_command(command, dir_.path());
    EXPECT_NE(r.exit, 2) << mission << ": " << r.err;
    return slurp(trace);
  }

  json reference_at(const std::string& trace, std::size_t bytes) const;
};

/// The reference on the first `bytes` of `trace` (written to a file in `dir`).
json reference_cut(const fs::path& dir, const std::string& trace, std::size_t bytes) {
  const fs::path cut = dir / "cut.jsonl";
  write_file(cut, trace.substr(0, bytes));
  return reference_state(cut, 0);
}

json Live::reference_at(const std::string& trace, std::size_t bytes) const {
  return reference_cut(dir_.path(), trace, bytes);
}

/// The state after each line equals the reference on the lines so far (every line for a short
/// trace, about 200 evenly spaced and the last for a long one); fed to a LiveRuns in pieces that
/// cut lines in two, each answer is the reference on the whole lines so far.
void expect_same_as_reference(const std::string& trace, const fs::path& dir) {
  ASSERT_FALSE(trace.empty());
  std::vector<std::size_t> ends;  // the byte after each line
  for (std::size_t at = trace.find('\n'); at != std::string::npos; at = trace.find('\n', at + 1))
    ends.push_back(at + 1);
  ASSERT_FALSE(ends.empty());
  const std::size_t every = std::max<std::size_t>(1, ends.size() / 200);
  LiveState live;
  std::size_t from = 0;
  for (std::size_t n = 0; n < ends.size(); ++n) {
    live.on_line(std::string_view(trace).substr(from, ends[n] - 1 - from));
    from = ends[n];
    if (n % every == 0 || n + 1 == ends.size()) {
      ASSERT_EQ(live.report(0), reference_cut(dir, trace, ends[n])) << "after line " << n + 1;
    }
  }
  // Through LiveRuns as the file grows, in pieces of a prime size that cut lines anywhere.
  LiveRuns runs(4);
  const fs::path growing = dir / "growing.jsonl";
  write_file(growing, "");
  const std::size_t piece = std::max<std::size_t>(1, trace.size() / 97);
  for (std::size_t at = 0; at < trace.size(); at += piece) {
    std::ofstream(growing, std::ios::app | std::ios::binary)
        << trace.substr(at, std::min(piece, trace.size() - at));
    const std::size_t written = std::min(at + piece, trace.size());
    const std::size_t whole = trace.rfind('\n', written - 1);
    const std::size_t upto = whole == std::string::npos ? 0 : whole + 1;
    ASSERT_EQ(runs.state(1, growing, true, 0), reference_cut(dir, trace, upto)) << "at " << written;
  }
  const json end = runs.state(1, growing, false, 0);
  EXPECT_EQ(end, reference_state(growing, 0));
  EXPECT_EQ(runs.state(1, growing, false, 0), end);  // kept
}

TEST_F(Live, TheStateAfterEachLineIsTheWholeTracesOnTheShippedMissions) {
  for (const char* mission :
       {"includes.mis", "industrial_robot.mis", "low_light.mis", "vacuum_robot.mis"}) {
    SCOPED_TRACE(mission);
    expect_same_as_reference(shipped_trace(mission), dir_.path());
  }
  const std::pair<const char*, const char*> planning[] = {
      {"planning/warehouse_patrol.mis", "warehouse.bt"},
      {"planning/urban_survey.mis", "urban.bt"},
      {"planning/tunnel_inspection.mis", "tunnel.bt"},
  };
  for (const auto& [mission, map] : planning) {
    SCOPED_TRACE(mission);
    const std::string trace = shipped_trace(mission, map);
    EXPECT_NE(trace.find("\"event\":\"plan\""), std::string::npos);
    expect_same_as_reference(trace, dir_.path());
  }
}

TEST_F(Live, ARunsAheadIsItsSpeedTimesTheWallTimeSinceTheLastWrite) {
  const fs::path trace = write_file(dir_ / "t.jsonl", "{\"t\":1,\"event\":\"mission_start\"}\n");
  EXPECT_EQ(detail::mission_ahead(trace, 0), 0.0);
  const double slow = detail::mission_ahead(trace, 1);
  const double fast = detail::mission_ahead(trace, 100);
  EXPECT_GE(slow, 0.0);
  EXPECT_GE(fast, 100 * slow);  // read later, at a hundred times the rate
}

TEST_F(Live, ALineOverTheBoundIsCountedNotKept) {
  const std::string huge = "{\"t\":2,\"event\":\"var_set\",\"var\":\"X\",\"value\":\"" +
                           std::string(detail::kMaxLine, 'x') + "\"}";
  const fs::path trace = write_file(
      dir_ / "t.jsonl", "{\"t\":1,\"event\":\"mission_start\"}\n" + huge +
                            "\n{\"t\":3,\"event\":\"mission_end\",\"result\":\"completed\"}\n");
  LiveRuns runs(2);
  const json s = runs.state(1, trace, true, 0);
  EXPECT_EQ(s["events"], 3);
  EXPECT_TRUE(s["variables"].empty()) << s["variables"].dump().size();
  EXPECT_EQ(s["t"], 3);
}

TEST_F(Live, AtMostItsCapacityOfRunsIsKeptAndAForgottenOneIsReadAgain) {
  std::vector<fs::path> traces;
  for (int i = 0; i < 5; ++i)
    traces.push_back(write_file(dir_ / ("t" + std::to_string(i) + ".jsonl"),
                                "{\"t\":" + std::to_string(i) +
                                    ",\"event\":\"maneuver_enter\",\"sequence\":\"main\","
                                    "\"maneuver\":\"m" +
                                    std::to_string(i) + "\"}\n"));
  LiveRuns runs(3);
  std::vector<json> first;
  for (int i = 0; i < 5; ++i) first.push_back(runs.state(i, traces[i], i % 2 == 0, 0));
  EXPECT_EQ(runs.kept(), 3u);
  for (int i = 0; i < 5; ++i) {
    EXPECT_EQ(runs.state(i, traces[i], i % 2 == 0, 0), first[i]) << i;
    EXPECT_EQ(first[i], reference_state(traces[i], 0)) << i;
    EXPECT_LE(runs.kept(), 3u);
  }
}

TEST_F(Live, ARequestDuringARunAnswersTheWholeTracesState) {
  Served s(dir_.path());
  const auto id =
      s.submit({{"mission_text", one_action("wait", " DURATION=\"60\"")}, {"clock", "realtime"}});
  ASSERT_GT(id, 0);
  // The run waits in its action after its first few events: the trace holds still.
  ASSERT_TRUE(wait_until([&] { return s.run(id)["live"]["events"].get<int>() >= 3; }, 30));
  const json live = s.run(id)["live"];
  const std::string trace = s.call("GET", "/api/v1/runs/" + std::to_string(id) + "/trace").body;
  EXPECT_EQ(live, reference_at(trace, trace.size()));
  EXPECT_EQ(live["active_maneuvers"]["main"][0], "a") << live;
  EXPECT_EQ(live["running_actions"][0], "a:wait") << live;
  s.call("POST", "/api/v1/runs/" + std::to_string(id) + "/abort");
  ASSERT_EQ(s.wait_ended(id), "aborted");
  const std::string whole = s.call("GET", "/api/v1/runs/" + std::to_string(id) + "/trace").body;
  EXPECT_EQ(s.run(id)["live"], reference_at(whole, whole.size()));
  EXPECT_TRUE(s.run(id)["live"]["running_actions"].empty());
}

}  // namespace
}  // namespace manobra::service::test
