// Faults: a run whose plugin action crashes ends only that run; the service killed outright and
// started again shows the run it was running as interrupted and keeps the others.
#include "service_test_util.h"
#include "slowdown.h"

namespace manobra::service::test {
namespace {

class Faults : public ::testing::Test {
 protected:
  TempDir dir_{"service_faults"};
};

TEST_F(Faults, ACrashingActionEndsOnlyItsRun) {
  Served s(dir_.path(), {"--plugin", TROUBLE_PLUGIN});
  const auto slow =
      s.submit({{"mission_text", one_action("wait", " DURATION=\"1\"")}, {"clock", "realtime"}});
  const auto crash = s.submit({{"mission_text", one_action("crash")}});
  ASSERT_GT(slow, 0);
  ASSERT_GT(crash, 0);
  EXPECT_EQ(s.wait_ended(crash), "crashed");
  EXPECT_NE(s.run(crash)["detail"].get<std::string>().find("SIGSEGV"), std::string::npos)
      << s.run(crash);
  EXPECT_EQ(s.wait_ended(slow), "completed");
  EXPECT_EQ(s.call("GET", "/api/v1/health", "", {}, false).status, 200);
}

TEST_F(Faults, AHangingActionIsStoppedAtTheWallLimit) {
  Served s(dir_.path(), {"--plugin", TROUBLE_PLUGIN, "--wall-limit", "1"});
  const auto hang = s.submit({{"mission_text", one_action("hang")}});
  ASSERT_GT(hang, 0);
  EXPECT_EQ(s.wait_ended(hang), "timeout");
}

TEST_F(Faults, AnActionThatExhaustsMemoryEndsOnlyItsRun) {
  Served s(dir_.path(), {"--plugin", TROUBLE_PLUGIN, "--memory-limit", "1024"});
  const auto hog = s.submit({{"mission_text", one_action("hog")}});
  ASSERT_GT(hog, 0);
  // Under AddressSanitizer the child ends by its RSS limit, reported as a failed run, as batch
  // reports it; either way only that run ends and the next one completes.
  EXPECT_EQ(s.wait_ended(hog), manobra::test::kAddressSanitizer ? "failed" : "out_of_memory")
      << s.run(hog);
  const auto ok = s.submit({{"mission", "industrial_robot.mis"}});
  EXPECT_EQ(s.wait_ended(ok), "completed");
}

TEST_F(Faults, KilledMidRunTheServiceShowsThatRunInterruptedAfterARestart) {
  std::int64_t done = -1, cut = -1;
  {
    Served s(dir_.path());
    done = s.submit({{"mission", "industrial_robot.mis"}});
    ASSERT_EQ(s.wait_ended(done), "completed");
    // two maneuvers taking turns every 50 ms: its trace grows as long as its child lives
    const std::string ping_pong =
        "<MMAN=\"a\">\n  <MAC=\"wait\" DURATION=\"0.05\"></MAC>\n  <TTRANS=\"done\" JPM=\"b\">\n"
        "</MMAN>\n<MMAN=\"b\">\n  <MAC=\"wait\" DURATION=\"0.05\"></MAC>\n"
        "  <TTRANS=\"done\" JPM=\"a\">\n</MMAN>\n";
    cut = s.submit({{"mission_text", ping_pong}, {"clock", "realtime"}});
    ASSERT_TRUE(wait_until([&] { return s.run(cut)["live"]["events"].get<int>() >= 3; }, 30));
    s.kill();
  }
  Served again(dir_.path());
  EXPECT_EQ(again.run(cut)["state"], "interrupted");
  EXPECT_EQ(again.run(done)["state"], "completed");
  EXPECT_EQ(again.call("GET", "/api/v1/runs?state=running").body_json()["total"], 0);
  // its child did not outlive the service: the trace no longer grows
  const fs::path trace = dir_ / "runs" / std::to_string(cut) / "trace.jsonl";
  const auto size = fs::file_size(trace);
  std::this_thread::sleep_for(std::chrono::milliseconds(500));
  EXPECT_EQ(fs::file_size(trace), size);
}

}  // namespace
}  // namespace manobra::service::test
