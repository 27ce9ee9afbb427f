// `manobra run` as a child process: SIGINT, SIGTERM and SIGHUP end a real-time run cleanly
// (actions halted, mission_end in the trace, exit code 3), stuck steps included; a stuck step
// does not keep the process from exiting; a closed standard output (`manobra run … | head`) ends
// the run as aborted with mission_end; a trace that cannot be written (a file-size limit) ends
// the run as failed, the trace cut back to its last whole event.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <memory>
#include <optional>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "child.h"
#include "temp_dir.h"

namespace {

namespace fs = std::filesystem;
using manobra::test::Child;
using manobra::test::ChildExit;
using manobra::test::slurp;
using Exit = ChildExit;

class SignalRun : public ::testing::Test {
 protected:
  void SetUp() override {
    scratch_.emplace("signal");
    dir_ = scratch_->path();
  }
  void TearDown() override {
    child_.reset();
    scratch_.reset();
  }
  std::string write(const std::string& name, const std::string& text) {
    return scratch_->write(name, text).string();
  }
  std::string trace() const { return slurp(dir_ / "t.jsonl"); }
  std::string output() const { return slurp(dir_ / "out.txt"); }

  /// Starts `manobra run MISSION --trace t.jsonl ARGS…`, stdout and stderr to out.txt.
  void start(const std::string& mission, const std::vector<std::string>& args,
             manobra::test::ChildOptions options = {}) {
    std::vector<std::string> argv = {MANOBRA_EXE, "run", mission, "--trace",
                                     (dir_ / "t.jsonl").string()};
    argv.insert(argv.end(), args.begin(), args.end());
    options.output = dir_ / "out.txt";
    child_ = std::make_unique<Child>(argv, options);
    ASSERT_TRUE(child_->started());
  }
  /// Waits until the trace holds `text` (at most 10 s).
  bool wait_for_trace(const std::string& text) {
    return manobra::test::wait_until([&] { return trace().find(text) != std::string::npos; },
                                     10 * manobra::test::kSlowdown);
  }
  /// Sends `sig` (0: none) and waits for the exit, at most `bound` seconds; then SIGKILL.
  Exit finish(int sig, double bound) { return child_->finish(sig, bound); }

  /// Runs kLong in real time, sends `sig` once it runs, and checks the clean end.
  void stop_cleanly(int sig);

  std::optional<manobra::test::TempDir> scratch_;
  fs::path dir_;
  std::unique_ptr<Child> child_;
};

// 60 s of real time that a signal cuts short.
constexpr const char* kLong =
    R"(<MMAN="a"> <MAC="wait" DURATION="60"></MAC> <TTRANS="done" JPM="END">
</MMAN>
)";

void expect_clean_stop(const std::string& trace, const std::string& halted) {
  EXPECT_NE(trace.find("\"event\":\"action_halt\",\"sequence\":\"main\",\"maneuver\":\"a\","
                       "\"action\":\"" +
                       halted + "\""),
            std::string::npos)
      << trace;
  const auto last = trace.rfind("{\"t\":");
  ASSERT_NE(last, std::string::npos) << trace;
  // A stuck call abandoned on the way adds its failed action to the message.
  EXPECT_NE(trace.find("\"event\":\"mission_end\",\"result\":\"aborted\",\"message\":\"stop "
                       "requested",
                       last),
            std::string::npos)
      << trace;
}

void SignalRun::stop_cleanly(int sig) {
  start(write("m.mis", kLong), {"--realtime", "--step", "0.05", "-q"});
  ASSERT_TRUE(wait_for_trace("\"action_start\""));
  const Exit e = finish(sig, 10);
  ASSERT_TRUE(e.in_time) << "still running " << e.seconds << " s after signal " << sig;
  EXPECT_EQ(e.code, 3) << output();
  expect_clean_stop(trace(), "wait");
}

TEST_F(SignalRun, SigintHaltsTheActionsWritesMissionEndAndExitsThree) {
  stop_cleanly(SIGINT);
  EXPECT_NE(output().find("result: aborted"), std::string::npos) << output();
}

TEST_F(SignalRun, SigtermDoesTheSame) {
  stop_cleanly(SIGTERM);
}

TEST_F(SignalRun, SighupDoesTheSame) {  // the terminal went away
  stop_cleanly(SIGHUP);
}

TEST_F(SignalRun, SigpipeSentToTheProcessDoesTheSame) {
  stop_cleanly(SIGPIPE);
}

// Jumps back and forth every 0.01 s of simulated time: a timeline line and trace events each time.
constexpr const char* kPingPong =
    R"(<MMAN="a"> <TTRANS="always" JPM="b" TIME="0.01"> </MMAN>
<MMAN="b"> <TTRANS="always" JPM="a" TIME="0.01"> </MMAN>
)";

TEST_F(SignalRun, ClosedStandardOutputEndsTheRunAsAbortedWithMissionEnd) {
  // `manobra run … | head -c 1`: the reader goes away after one byte; the timeline would go on
  // for 10^4 jumps. Without SIGPIPE handled the process died of it, its trace cut short.
  int fds[2];
  ASSERT_EQ(::pipe2(fds, O_CLOEXEC), 0);  // the child keeps only its standard output
  manobra::test::ChildOptions options;
  options.stdout_fd = fds[1];
  start(write("m.mis", kPingPong), {"--until", "100"}, options);
  ::close(fds[1]);
  char byte = 0;
  ASSERT_EQ(::read(fds[0], &byte, 1), 1);
  ::close(fds[0]);
  const Exit e = finish(0, 60 * manobra::test::kSlowdown);
  ASSERT_TRUE(e.in_time) << "still running " << e.seconds << " s after its reader went away";
  EXPECT_EQ(e.signal, 0) << output();
  EXPECT_EQ(e.code, 3) << output();
  const std::string t = trace();
  EXPECT_TRUE(manobra::test::ends_with_mission_end(t, "aborted", "standard output closed"))
      << manobra::test::last_event(t);
}

TEST_F(SignalRun, TraceWriteErrorEndsTheRunAsFailedAndNeverCutsALine) {
  // A file-size limit of 4 KiB (SIGXFSZ ignored, so write() fails with EFBIG): the trace of 10^4
  // jumps does not fit. Before, the run went on to its time limit, the trace cut mid-line.
  manobra::test::ChildOptions options;
  options.file_size_limit = 4096;
  start(write("m.mis", kPingPong), {"--until", "100", "-q"}, options);
  const Exit e = finish(0, 60 * manobra::test::kSlowdown);
  ASSERT_TRUE(e.in_time);
  const std::string out = output();
  EXPECT_EQ(e.code, 1) << out;
  EXPECT_NE(out.find("result: failed\n"), std::string::npos) << out;
  EXPECT_NE(out.find("manobra: cannot write the trace " + (dir_ / "t.jsonl").string() +
                     ": File too large; it ends after its last whole event, before "),
            std::string::npos)
      << out;
  const std::string t = trace();
  ASSERT_FALSE(t.empty());
  EXPECT_LE(t.size(), 4096u);
  EXPECT_EQ(t.back(), '\n');
  std::istringstream lines(t);
  int count = 0;
  for (std::string line; std::getline(lines, line); ++count) {
    EXPECT_EQ(line.rfind("{\"t\":", 0), 0u) << line;
    EXPECT_EQ(line.back(), '}') << line;
  }
  EXPECT_GT(count, 10);
}

// A stuck step in one sequence, a 60 s wait in the other; a call limit of 60 s, so only the
// signal ends the wait for the stuck call (after its grace of 0.5 s).
constexpr const char* kStuck = R"(<MSEQ="main"> <MMAN="a"> <MAC="wait" DURATION="60"></MAC>
<TTRANS="done" JPM="END"> </MMAN> </MSEQ>
<MSEQ="other"> <MMAN="s"> <MAC="stuck"></MAC> <TTRANS="failed" JPM="END"> </MMAN> </MSEQ>
)";

TEST_F(SignalRun, SigintWhileAStepIsStuckStillEndsTheRunCleanly) {
  start(write("m.mis", kStuck),
        {"--realtime", "--step", "0.05", "-q", "--call-limit", "60", "--plugin", STUCK_PLUGIN});
  ASSERT_TRUE(wait_for_trace("\"action_start\",\"sequence\":\"other\""));
  std::this_thread::sleep_for(std::chrono::milliseconds(200));  // the step is stuck by now
  const Exit e = finish(SIGINT, 10);
  ASSERT_TRUE(e.in_time) << "still running " << e.seconds << " s after SIGINT";
  EXPECT_EQ(e.code, 3) << output();
  const std::string t = trace();
  expect_clean_stop(t, "wait");
  EXPECT_NE(t.find("\"event\":\"call_overrun\",\"sequence\":\"other\",\"maneuver\":\"s\","
                   "\"action\":\"stuck\",\"message\":\"step of action stuck had not returned "
                   "0.5 s after the stop request"),
            std::string::npos)
      << t;
  EXPECT_NE(output().find("1 call(s) into actions or transitions never returned"),
            std::string::npos)
      << output();
}

TEST_F(SignalRun, AStuckStepDoesNotKeepTheProcessFromEnding) {
  // The stuck step fails its action after 0.3 s; the other sequence ends the mission at 0.5 s.
  const std::string m = write("m.mis", R"(<MSEQ="main"> <MMAN="a"> <MAC="wait" DURATION="0.5">
</MAC> <TTRANS="done" JPM="END"> </MMAN> </MSEQ>
<MSEQ="other"> <MMAN="s"> <MAC="stuck"></MAC> <TTRANS="failed" JPM="END"> </MMAN> </MSEQ>
)");
  start(m, {"--realtime", "--step", "0.05", "--call-limit", "0.3", "--plugin", STUCK_PLUGIN});
  const Exit e = finish(0, 15);
  ASSERT_TRUE(e.in_time) << "still running after " << e.seconds << " s";
  EXPECT_EQ(e.code, 5) << output();  // the stuck action failed on the way to END
  const std::string out = output();
  EXPECT_NE(out.find("result: completed with failures"), std::string::npos) << out;
  EXPECT_NE(out.find("errors: 1"), std::string::npos) << out;
  EXPECT_NE(out.find("0.05  [other] call overrun in s: step of action stuck has not returned "
                     "after 0.3 s"),
            std::string::npos)
      << out;
  EXPECT_NE(out.find("manobra: 1 call(s) into actions or transitions never returned (see the "
                     "trace's call_overrun events); exiting without waiting for them"),
            std::string::npos)
      << out;
  const std::string t = trace();
  EXPECT_NE(t.find("\"t\":0.05,\"event\":\"call_overrun\""), std::string::npos) << t;
  EXPECT_NE(t.find("\"t\":0.5,\"event\":\"mission_end\",\"result\":\"completed with failures\""),
            std::string::npos)
      << t;
}

TEST_F(SignalRun, CallLimitMustNotBeNegative) {
  start(write("m.mis", kLong), {"--call-limit", "-1"});
  const Exit e = finish(0, 10);
  ASSERT_TRUE(e.in_time);
  EXPECT_EQ(e.code, 2) << output();
}

}  // namespace
