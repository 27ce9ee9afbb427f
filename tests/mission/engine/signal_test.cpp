// `manobra run` as a child process: SIGINT and SIGTERM end a real-time run cleanly (actions
// halted, mission_end in the trace, exit code 3), stuck steps included; a stuck step does not
// keep the process from exiting.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

namespace {

namespace fs = std::filesystem;
using SteadyClock = std::chrono::steady_clock;

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

struct Exit {
  int code = -1;   ///< exit status, or -1 when killed by a signal
  double seconds;  ///< from the signal (or the start) to the exit
  bool in_time;    ///< it exited within the bound (otherwise it was killed)
};

class SignalRun : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("manobra_signal_" + std::to_string(::getpid()) + "_" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::string write(const std::string& name, const std::string& text) {
    std::ofstream(dir_ / name, std::ios::binary) << text;
    return (dir_ / name).string();
  }
  std::string trace() const { return slurp(dir_ / "t.jsonl"); }
  std::string output() const { return slurp(dir_ / "out.txt"); }

  /// Starts `manobra run MISSION --trace t.jsonl ARGS…`, stdout and stderr to out.txt.
  void start(const std::string& mission, const std::vector<std::string>& args) {
    std::vector<std::string> argv = {MANOBRA_EXE, "run", mission, "--trace",
                                     (dir_ / "t.jsonl").string()};
    argv.insert(argv.end(), args.begin(), args.end());
    const std::string out = (dir_ / "out.txt").string();
    std::vector<char*> raw;  // made before fork: the child only calls async-signal-safe functions
    for (auto& a : argv) raw.push_back(a.data());
    raw.push_back(nullptr);
    pid_ = ::fork();
    ASSERT_GE(pid_, 0);
    if (pid_ == 0) {
      const int fd = ::open(out.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
      ::dup2(fd, 1);
      ::dup2(fd, 2);
      ::execv(raw[0], raw.data());
      ::_exit(127);
    }
    started_ = SteadyClock::now();
  }
  /// Waits until the trace holds `text` (at most 10 s).
  bool wait_for_trace(const std::string& text) {
    for (int i = 0; i < 1000; ++i) {
      if (trace().find(text) != std::string::npos) return true;
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
    return false;
  }
  /// Sends `sig` (0: none) and waits for the exit, at most `bound` seconds; then SIGKILL.
  Exit finish(int sig, double bound) {
    Exit e{};
    const auto from = SteadyClock::now();
    if (sig != 0) ::kill(pid_, sig);
    int status = 0;
    for (;;) {
      const pid_t r = ::waitpid(pid_, &status, WNOHANG);
      const double waited = std::chrono::duration<double>(SteadyClock::now() - from).count();
      if (r == pid_) {
        e.in_time = true;
        e.seconds = waited;
        break;
      }
      if (waited > bound) {
        ::kill(pid_, SIGKILL);
        ::waitpid(pid_, &status, 0);
        e.in_time = false;
        e.seconds = waited;
        break;
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(5));
    }
    e.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    return e;
  }

  /// Runs kLong in real time, sends `sig` once it runs, and checks the clean end.
  void stop_cleanly(int sig);

  fs::path dir_;
  pid_t pid_ = -1;
  SteadyClock::time_point started_;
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
