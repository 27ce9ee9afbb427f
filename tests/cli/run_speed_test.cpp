// `manobra run --realtime --speed X`: the real-time factor, and the refusals of a speed the
// clock does not take.
#include "cli_test_util.h"

namespace manobra::cli::test {
namespace {

using RunSpeed = CliTest;

/// 20 s of mission time.
constexpr const char* kTwenty =
    "<MMAN=\"a\"><TTRANS=\"elapsed\" SECONDS=\"20\" JPM=\"END\" TIME=\"1\"></MMAN>\n";

TEST_F(RunSpeed, NeedsRealtime) {
  write("m.mis", kTwenty);
  const auto r = run("run m.mis -q --speed 10");
  EXPECT_EQ(r.exit, 2);
  EXPECT_NE(r.err.find("--speed needs --realtime"), std::string::npos) << r.err;
}

TEST_F(RunSpeed, OutOfBoundsIsRefused) {
  write("m.mis", kTwenty);
  for (const char* speed : {"0", "0.001", "1001", "-2", "nan"}) {
    const auto r = run(std::string("run m.mis -q --realtime --speed ") + speed);
    EXPECT_EQ(r.exit, 2) << speed;
    EXPECT_NE(r.err.find("give 0.01 to 1000"), std::string::npos) << speed << ": " << r.err;
  }
  const auto r = run("run m.mis -q --realtime --speed fast");
  EXPECT_EQ(r.exit, 2);
  EXPECT_NE(r.err.find("--speed"), std::string::npos) << r.err;
}

TEST_F(RunSpeed, ARunAtSpeedTwoHundredEndsWithTheSameTrace) {
  // 20 s of mission time in about 0.1 s of wall time; the trace is the simulated run's.
  write("m.mis", kTwenty);
  const auto fast = run("run m.mis -q --realtime --speed 200 --trace fast.jsonl");
  ASSERT_EQ(fast.exit, 0) << fast.err;
  EXPECT_NE(fast.out.find("mission time: 20 s"), std::string::npos) << fast.out;
  ASSERT_EQ(run("run m.mis -q --trace simulated.jsonl").exit, 0);
  EXPECT_EQ(slurp(dir_ / "fast.jsonl"), slurp(dir_ / "simulated.jsonl"));
}

}  // namespace
}  // namespace manobra::cli::test
