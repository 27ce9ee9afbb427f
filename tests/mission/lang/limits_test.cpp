// Resource limits are clean <CM>s, and no input crashes or hangs the loader.
#include <gtest/gtest.h>

#include <random>

#include "lang_test_util.h"

namespace manobra::mission::test {
namespace {

TEST(Limits, HundredThousandNestedLevelsGiveACleanCM) {
  std::string text;
  const int levels = 100000;
  text.reserve(levels * 35);
  for (int i = 0; i < levels; ++i) text += "<MMAN=\"m\"><MAC=\"sub\">";
  for (int i = 0; i < levels; ++i) text += "</MAC></MMAN>";
  const auto r = load(text);
  ASSERT_EQ(r.status, LoadStatus::Failed);
  ASSERT_EQ(r.diagnostics.size(), 1u) << all_lines(r);
  EXPECT_EQ(r.diagnostics[0].code, Code::CM);
  EXPECT_NE(r.diagnostics[0].message.find("nested deeper than 128"), std::string::npos);
}

TEST(Limits, DepthAddsUpAcrossIncludedFiles) {
  MemorySource src;
  std::string open, close;
  for (int i = 0; i < 40; ++i) open += "<MMAN=\"m\"><MAC=\"sub\">", close += "</MAC></MMAN>";
  src.add("top.mis", open + "<LFILE=\"a.mis\">" + close);
  src.add("a.mis", open + "<LFILE=\"b.mis\">" + close);
  src.add("b.mis", open + close);
  const auto r = load_mission(src, "top.mis", builtins());
  ASSERT_FALSE(r.diagnostics.empty());
  EXPECT_EQ(r.diagnostics[0].code, Code::CM) << all_lines(r);
  EXPECT_EQ(r.diagnostics[0].where.file, "a.mis");  // 80 levels in top.mis, 48 more here
  EXPECT_NE(r.diagnostics[0].message.find("deeper than 128"), std::string::npos);
}

TEST(Limits, ElementCountAcrossFiles) {
  MemorySource src;
  std::string many;
  for (int i = 0; i < 30; ++i)
    many += "<MMAN=\"m" + std::to_string(i) + "\"><TTRANS=\"always\" JPM=\"END\"></MMAN>";
  src.add("top.mis", "<LFILE=\"a.mis\"><LFILE=\"b.mis\">");
  src.add("a.mis", many);
  src.add("b.mis", "<MMAN=\"x\"><TTRANS=\"always\" JPM=\"END\"></MMAN>" + many);
  LoadOptions o;
  o.limits.max_elements = 80;
  const auto r = load_mission(src, "top.mis", builtins(), o);
  ASSERT_FALSE(r.diagnostics.empty());
  bool cm = false;
  for (const auto& d : r.diagnostics)
    cm |= d.code == Code::CM && d.where.file == "b.mis" &&
          d.message.find("more than") != std::string::npos;
  EXPECT_TRUE(cm) << all_lines(r);
}

TEST(Limits, ElementCountCountsAFileEachTimeItIsIncluded) {
  // One small file included many times expands to many elements: bounded like any other.
  MemorySource src;
  std::string top;
  for (int i = 0; i < 10; ++i) top += "<LFILE=\"a.mis\">\n";
  src.add("top.mis", top);
  src.add("a.mis", "<MMAN=\"a\"><TTRANS=\"always\" JPM=\"END\"></MMAN>");
  LoadOptions o;
  o.limits.max_elements = 25;  // 10 LFILEs and 2 elements each time: 30
  const auto r = load_mission(src, "top.mis", builtins(), o);
  bool cm = false;
  for (const auto& d : r.diagnostics)
    cm |= d.code == Code::CM && d.message == "more than 25 elements in the mission's files";
  EXPECT_TRUE(cm) << all_lines(r);
}

TEST(Limits, ElementCountIncludesWhatFollowsAnInclusion) {
  // a.mis is read while top.mis still is: the elements after the LFILE count too.
  MemorySource src;
  std::string inner, outer;
  for (int i = 0; i < 30; ++i) {
    inner += "<MMAN=\"a" + std::to_string(i) + "\"><TTRANS=\"always\" JPM=\"END\"></MMAN>";
    outer += "<MMAN=\"t" + std::to_string(i) + "\"><TTRANS=\"always\" JPM=\"END\"></MMAN>";
  }
  src.add("top.mis", "<LFILE=\"a.mis\">\n" + outer);
  src.add("a.mis", inner);
  LoadOptions o;
  o.limits.max_elements = 80;
  const auto r = load_mission(src, "top.mis", builtins(), o);
  ASSERT_EQ(r.diagnostics.size(), 1u) << all_lines(r);
  EXPECT_EQ(r.diagnostics[0].code, Code::CM);
  // Element 81: the 1 LFILE, 60 in a.mis, then t0 … t9 and 9 transitions; t9's transition.
  EXPECT_EQ(r.diagnostics[0].where, (Location{"top.mis", 2, 417}));
  EXPECT_EQ(r.diagnostics[0].message, "more than 80 elements in the mission's files");
}

TEST(Limits, DiagnosticsAreCappedForTheWholeLoad) {
  std::string text = "<MMAN=\"a\">";
  for (int i = 0; i < 5000; ++i) text += "<TTRANS=\"always\" JPM=\"x\">";
  text += "</MMAN>";
  LoadOptions o;
  o.limits.max_diagnostics = 50;
  const auto r = load_mission_text(text, builtins(), "m.mis", o);
  ASSERT_EQ(r.diagnostics.size(), 51u);
  EXPECT_EQ(r.diagnostics.back().code, Code::CM);
  EXPECT_NE(r.diagnostics.back().message.find("more than 50 errors"), std::string::npos);
}

TEST(Robustness, EveryPrefixOfAValidMissionLoadsWithoutCrashing) {
  const std::string text =
      "<VAR>{N=“x” TYPE=”int” VAL=”-3”}</VAR>\r\n<!-- c -->\n"
      "<MSEQ=\"s\" INIT=\"a\"><MMAN=\"a\"><MAC=\"sub\" INIT=\"0\"><MMAN=\"b\">"
      "<MAC=\"set\" VAR=\"x\" VAL=\"$x\"></MAC><TTRANS=\"done\" JPM=\"END\" TIME=\"0.5\">"
      "</MMAN></MAC><TTRANS=\"var\" VAR=\"x\" OP=\"<=\" VALUE=\"3\" JPM=\"ABORT\"><LFILE=\"x.mis\">"
      "</MMAN></MSEQ>";
  for (std::size_t n = 0; n <= text.size(); ++n) {
    const auto r = load(text.substr(0, n));
    if (r.status == LoadStatus::Ok) {
      EXPECT_TRUE(r.diagnostics.empty());
    } else {
      EXPECT_FALSE(r.diagnostics.empty()) << n;
    }
    for (const auto& d : r.diagnostics) {
      EXPECT_GE(d.where.line, 1u);
      EXPECT_GE(d.where.column, 1u);
      EXPECT_EQ(format_diagnostic(d).find('\n'), std::string::npos);
    }
  }
}

TEST(Robustness, RandomBytesAndTokenSoup) {
  std::mt19937 rng(12345);
  const std::vector<std::string> pieces = {"<MMAN=\"a\">",
                                           "</MMAN>",
                                           "<MAC=\"sub\">",
                                           "</MAC>",
                                           "<TTRANS=\"always\" JPM=\"a\">",
                                           "<VAR>",
                                           "</VAR>",
                                           "{N=\"x\" TYPE=\"int\" VAL=\"1\"}",
                                           "<MSEQ=\"s\">",
                                           "</MSEQ>",
                                           "<LFILE=\"m.mis\">",
                                           "\"",
                                           "“",
                                           "”",
                                           "<",
                                           ">",
                                           "=",
                                           "<!--",
                                           "-->",
                                           "\r\n",
                                           "\xC3",
                                           "\0",
                                           "$x",
                                           "{",
                                           "}",
                                           "<MAC=\"wait\" DURATION=\"1\">",
                                           "INIT=\"9\""};
  for (int round = 0; round < 2000; ++round) {
    std::string text;
    const int n = static_cast<int>(rng() % 40);
    for (int i = 0; i < n; ++i) {
      if (rng() % 4 == 0)
        text += static_cast<char>(rng() % 256);
      else
        text += pieces[rng() % pieces.size()];
    }
    const auto r = load(text);
    EXPECT_EQ(r.status == LoadStatus::Ok, r.diagnostics.empty());
  }
}

}  // namespace
}  // namespace manobra::mission::test
