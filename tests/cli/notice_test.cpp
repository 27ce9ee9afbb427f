// The load notice: on a terminal, loading or preparing a world that takes longer than the notice's
// delay says what it is doing and how long it took; off a terminal (a log, a batch child) it says
// nothing.
#include <gtest/gtest.h>

#include "cli_test_util.h"
#include "command.h"
#include "terminal.h"

namespace manobra::cli::test {
namespace {

const std::string kMap = std::string(MANOBRA_SOURCE_DIR) + "/maps/warehouse.bt";
constexpr const char* kNotice = "manobra: loading the world of ";

class Notice : public CliTest {};

TEST_F(Notice, MapPrepareOnATerminalSaysWhatItLoadsAndHowLong) {
  const auto r = manobra::test::run_on_terminal(
      {MANOBRA_BIN, "map", "prepare", kMap, "--cache", "c"}, dir_, {{"MANOBRA_NOTICE_AFTER", "0"}});
  ASSERT_FALSE(r.timed_out);
  EXPECT_EQ(r.exit, 0) << r.text;
  const auto at = r.text.find(kNotice + kMap + " ... ");
  ASSERT_NE(at, std::string::npos) << r.text;
  EXPECT_NE(r.text.find(" s\r\n", at), std::string::npos) << r.text;  // how long it took
  EXPECT_NE(r.text.find("prepared "), std::string::npos) << r.text;
}

TEST_F(Notice, RunAndCheckOnATerminalSayItToo) {
  write("m.mis",
        "<MMAN=\"a\">\n<MAC=\"hover\" DURATION=\"1\"></MAC>\n<TTRANS=\"done\" JPM=\"END\">\n"
        "</MMAN>\n");
  const auto r = manobra::test::run_on_terminal(
      {MANOBRA_BIN, "run", "m.mis", "-q", "--no-cache", "--map", kMap}, dir_,
      {{"MANOBRA_NOTICE_AFTER", "0"}});
  ASSERT_FALSE(r.timed_out);
  EXPECT_EQ(r.exit, 0) << r.text;
  EXPECT_NE(r.text.find(kNotice + kMap + " ... "), std::string::npos) << r.text;
  const auto c =
      manobra::test::run_on_terminal({MANOBRA_BIN, "check", "m.mis", "--no-cache", "--map", kMap},
                                     dir_, {{"MANOBRA_NOTICE_AFTER", "0"}});
  ASSERT_FALSE(c.timed_out);
  EXPECT_EQ(c.exit, 0) << c.text;
  EXPECT_NE(c.text.find(kNotice + kMap + " ... "), std::string::npos) << c.text;
}

TEST_F(Notice, OffATerminalOrBeforeTheDelayItSaysNothing) {
  const auto piped = manobra::test::run_command(
      "MANOBRA_NOTICE_AFTER=0 '" MANOBRA_BIN "' map prepare '" + kMap + "' --cache c", dir_, dir_);
  EXPECT_EQ(piped.exit, 0) << piped.err;
  EXPECT_EQ(piped.err.find(kNotice), std::string::npos) << piped.err;
  // On a terminal, a load shorter than the delay (an hour) says nothing either; a delay that is
  // not a number of seconds from 0 to 3600 is the default second.
  for (const char* after : {"3600", "-1", "soon"}) {
    const auto r =
        manobra::test::run_on_terminal({MANOBRA_BIN, "map", "prepare", kMap, "--cache", "c"}, dir_,
                                       {{"MANOBRA_NOTICE_AFTER", after}});
    EXPECT_EQ(r.exit, 0) << r.text;
    EXPECT_EQ(r.text.find(kNotice), std::string::npos) << after << ": " << r.text;
  }
}

}  // namespace
}  // namespace manobra::cli::test
