// LFILE: the three positions, paths relative to the including file, confinement to the mission
// root, cycles, depth, and the include chain in diagnostics.
#include <fmt/format.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "lang_test_util.h"
#include "temp_dir.h"

namespace manobra::mission::test {
namespace {

namespace fs = std::filesystem;

LoadResult load_from(const MemorySource& src, std::string_view top = "top.mis",
                     LoadLimits limits = {}) {
  LoadOptions o;
  o.limits = limits;
  return load_mission(src, top, builtins(), o);
}

TEST(Lfile, TheThreePositions) {
  MemorySource src;
  src.add("top.mis",
          "<LFILE=\"inc/maneuvers.mis\">\n"
          "<MMAN=\"main\">\n<LFILE=\"inc/action.mis\">\n<LFILE=\"inc/transitions.mis\">\n"
          "</MMAN>\n");
  src.add("inc/maneuvers.mis", "<MMAN=\"first\"><TTRANS=\"always\" JPM=\"main\"></MMAN>\n");
  src.add("inc/action.mis", "<MAC=\"wait\" DURATION=\"1\"></MAC>\n");
  src.add("inc/transitions.mis",
          "<TTRANS=\"done\" JPM=\"END\">\n<TTRANS=\"failed\" JPM=\"first\">\n");
  const auto r = load_from(src);
  ASSERT_EQ(r.status, LoadStatus::Ok) << all_lines(r);
  const auto& m = *r.mission;
  ASSERT_EQ(m.maneuvers.size(), 2u);
  EXPECT_EQ(m.maneuvers[0].name, "first");
  EXPECT_EQ(m.location(m.maneuvers[0].where).file, "inc/maneuvers.mis");
  EXPECT_EQ(m.sequences[0].init, 0u);  // the included maneuver comes first
  EXPECT_EQ(m.maneuvers[1].actions.size(), 1u);
  EXPECT_EQ(m.location(m.actions[0].where), (Location{"inc/action.mis", 1, 1}));
  EXPECT_EQ(m.maneuvers[1].transitions.size(), 2u);
  EXPECT_EQ(m.transitions[2].jump.maneuver, 0u);
}

TEST(Lfile, SubManeuversAndVariablesThroughLfile) {
  MemorySource src;
  src.add("top.mis",
          "<LFILE=\"vars.mis\">\n<MMAN=\"a\"><MAC=\"sub\"><LFILE=\"legs.mis\"></MAC>"
          "<TTRANS=\"done\" JPM=\"END\"></MMAN>");
  src.add("vars.mis", "<VAR>{N=\"n\" TYPE=\"int\" VAL=\"0\"}</VAR>");
  src.add("legs.mis",
          "<MMAN=\"l0\"><MAC=\"set\" VAR=\"n\" VAL=\"1\"></MAC>"
          "<TTRANS=\"done\" JPM=\"l1\"></MMAN>"
          "<MMAN=\"l1\"><TTRANS=\"always\" JPM=\"END\"></MMAN>");
  const auto r = load_from(src);
  ASSERT_EQ(r.status, LoadStatus::Ok) << all_lines(r);
  EXPECT_EQ(r.mission->variables.size(), 1u);
  EXPECT_EQ(r.mission->actions[0].sub_maneuvers.size(), 2u);
}

TEST(Lfile, PathsAreRelativeToTheIncludingFile) {
  MemorySource src;
  src.add("top.mis", "<LFILE=\"a/one.mis\">");
  src.add("a/one.mis", "<LFILE=\"two.mis\"><LFILE=\"./b/../../three.mis\">");
  src.add("a/two.mis", "<MMAN=\"two\"><TTRANS=\"always\" JPM=\"END\"></MMAN>");
  src.add("three.mis", "<MMAN=\"three\"><TTRANS=\"always\" JPM=\"END\"></MMAN>");
  const auto r = load_from(src);
  ASSERT_EQ(r.status, LoadStatus::Ok) << all_lines(r);
  EXPECT_EQ(r.mission->location(r.mission->maneuvers[1].where).file, "three.mis");
}

TEST(Lfile, ErrorsNameTheIncludeChain) {
  MemorySource src;
  src.add("top.mis", "<MMAN=\"a\">\n  <LFILE=\"inc/t.mis\">\n</MMAN>");
  src.add("inc/t.mis", "<!-- transitions -->\n<LFILE=\"u.mis\">");
  src.add("inc/u.mis", "\n\n   <TTRANS=\"always\" JPM=\"zz\">");
  const auto r = load_from(src);
  ASSERT_EQ(r.diagnostics.size(), 1u) << all_lines(r);
  EXPECT_EQ(format_diagnostic(r.diagnostics[0]),
            "<TJPM> inc/u.mis:3:26: JPM \"zz\": no such maneuver (nor END or ABORT) "
            "(included from inc/t.mis:2:1, top.mis:2:3)");
}

TEST(Lfile, ReadingErrorsInAnIncludedFileCarryTheChain) {
  MemorySource src;
  src.add("top.mis", "<LFILE=\"x.mis\">");
  src.add("x.mis",
          "<MMAN=\"a\">\n<FOO>\n" + std::string("<TTRANS=\"always\" JPM=\"END\">") + "</MMAN>");
  const auto r = load_from(src);
  ASSERT_EQ(r.diagnostics.size(), 1u) << all_lines(r);
  EXPECT_EQ(format_diagnostic(r.diagnostics[0]),
            "<LF> x.mis:2:1: unknown tag <FOO> (included from top.mis:1:1)");
}

TEST(Lfile, ContentMustFitWhereItStands) {
  MemorySource src;
  src.add("top.mis",
          "<MMAN=\"a\">\n<LFILE=\"m.mis\">\n<TTRANS=\"always\" JPM=\"END\">\n</MMAN>\n"
          "<LFILE=\"t.mis\">\n");
  src.add("m.mis", "<MMAN=\"b\"><TTRANS=\"always\" JPM=\"END\"></MMAN>");
  src.add("t.mis", "<TTRANS=\"always\" JPM=\"END\">");
  const auto r = load_from(src);
  ASSERT_EQ(r.diagnostics.size(), 2u) << all_lines(r);
  EXPECT_EQ(format_diagnostic(r.diagnostics[0]),
            "<LF> m.mis:1:1: a maneuver begins only at the top level, in a <MSEQ> or inside an "
            "action <MAC>…</MAC>, not inside a maneuver (included from top.mis:2:1)");
  EXPECT_EQ(format_diagnostic(r.diagnostics[1]),
            "<LF> t.mis:1:1: a transition stands only inside a maneuver, before its </MMAN> "
            "(included from top.mis:5:1)");
}

TEST(Lfile, VarThroughLfileAfterManeuversIsAV) {
  MemorySource src;
  src.add("top.mis", "<MMAN=\"a\"><TTRANS=\"always\" JPM=\"END\"></MMAN>\n<LFILE=\"v.mis\">");
  src.add("v.mis", "<VAR>{N=\"n\" TYPE=\"int\" VAL=\"0\"}</VAR>");
  const auto r = load_from(src);
  ASSERT_EQ(r.diagnostics.size(), 1u) << all_lines(r);
  EXPECT_EQ(r.diagnostics[0].code, Code::AV);
  EXPECT_EQ(r.diagnostics[0].where, (Location{"v.mis", 1, 1}));
  EXPECT_EQ(r.diagnostics[0].included_from, (std::vector<Location>{{"top.mis", 2, 1}}));
}

TEST(Lfile, RefusedPaths) {
  const auto one_error = [](std::string_view lfile, std::string_view part) {
    MemorySource src;
    src.add("top.mis", "<MMAN=\"a\">\n <LFILE=\"" + std::string(lfile) +
                           "\">\n<TTRANS=\"always\" JPM=\"END\"></MMAN>");
    src.add("secret.mis", "<TTRANS=\"always\" JPM=\"END\">");
    const auto r = load_from(src);
    ASSERT_EQ(r.diagnostics.size(), 1u) << all_lines(r);
    EXPECT_EQ(r.diagnostics[0].code, Code::LF);
    EXPECT_EQ(r.diagnostics[0].where, (Location{"top.mis", 2, 2}));
    EXPECT_TRUE(r.diagnostics[0].included_from.empty());
    EXPECT_NE(r.diagnostics[0].message.find(part), std::string::npos) << all_lines(r);
  };
  one_error("/etc/passwd", "must be relative");
  one_error("../secret.mis", "leaves the mission root");
  one_error("a/../../secret.mis", "leaves the mission root");
  one_error("a\\secret.mis", "'/'-separated");
  one_error("", "LFILE needs a file's path");
  one_error(".", "leaves the mission root");
  one_error("missing.mis", "cannot read LFILE \"missing.mis\": no such file");
  one_error("top.mis", "LFILE cycle: top.mis -> top.mis");
}

TEST(Lfile, CyclesAcrossFiles) {
  MemorySource src;
  src.add("top.mis", "<LFILE=\"a.mis\">");
  src.add("a.mis", "<LFILE=\"b.mis\">");
  src.add("b.mis", "\n<LFILE=\"a.mis\">");
  const auto r = load_from(src);
  ASSERT_GE(r.diagnostics.size(), 1u);
  EXPECT_EQ(format_diagnostic(r.diagnostics[0]),
            "<LF> b.mis:2:1: LFILE cycle: a.mis -> b.mis -> a.mis (included from a.mis:1:1, "
            "top.mis:1:1)");
}

TEST(Lfile, SharedFileIncludedTwiceIsReadOnce) {
  MemorySource src;
  src.add("top.mis", "<MMAN=\"a\"><LFILE=\"t.mis\"></MMAN><MMAN=\"b\"><LFILE=\"t.mis\"></MMAN>");
  src.add("t.mis", "<TTRANS=\"always\" JPM=\"END\">");
  const auto r = load_from(src);
  ASSERT_EQ(r.status, LoadStatus::Ok) << all_lines(r);
  EXPECT_EQ(r.mission->transitions.size(), 2u);
  src.add("t.mis", "<TTRANS=\"always\" JPM=\"END\"><FOO>");
  const auto bad = load_from(src);
  EXPECT_EQ(bad.diagnostics.size(), 1u) << all_lines(bad);  // the reading error, once
}

TEST(LfileLimits, IncludeDepth) {
  MemorySource src;
  src.add("top.mis", "<LFILE=\"f1.mis\">");
  for (int i = 1; i <= 20; ++i)
    src.add(fmt::format("f{}.mis", i), fmt::format("<LFILE=\"f{}.mis\">", i + 1));
  LoadLimits l;
  l.max_include_depth = 5;
  const auto r = load_from(src, "top.mis", l);
  ASSERT_GE(r.diagnostics.size(), 1u);
  EXPECT_EQ(r.diagnostics[0].code, Code::CM);
  EXPECT_EQ(r.diagnostics[0].where.file, "f5.mis");
  EXPECT_EQ(r.diagnostics[0].included_from.size(), 5u);
  EXPECT_NE(r.diagnostics[0].message.find("deeper than 5 files"), std::string::npos);
}

TEST(LfileLimits, FileSizeAndTotalSize) {
  MemorySource src;
  const std::string body = "<MMAN=\"b\"><TTRANS=\"always\" JPM=\"END\"></MMAN>";
  src.add("top.mis", "<LFILE=\"big.mis\">\n<LFILE=\"small.mis\">");
  src.add("big.mis", body + std::string(200, ' '));
  src.add("small.mis", "<MMAN=\"c\"><TTRANS=\"always\" JPM=\"END\"></MMAN>");
  LoadLimits l;
  l.max_file_bytes = 100;
  auto r = load_from(src, "top.mis", l);
  ASSERT_EQ(r.diagnostics.size(), 1u) << all_lines(r);
  EXPECT_EQ(r.diagnostics[0].code, Code::CM);
  EXPECT_EQ(r.diagnostics[0].where, (Location{"top.mis", 1, 1}));
  EXPECT_NE(r.diagnostics[0].message.find("larger than 100 bytes"), std::string::npos);
  l = {};
  l.max_total_bytes = 100;
  r = load_from(src, "top.mis", l);
  ASSERT_GE(r.diagnostics.size(), 1u) << all_lines(r);
  EXPECT_EQ(r.diagnostics[0].code, Code::CM);
  EXPECT_NE(r.diagnostics[0].message.find("together exceed 100 bytes"), std::string::npos);
}

class DiskLfile : public ::testing::Test {
 protected:
  void SetUp() override { fs::create_directories(dir_ / "root" / "inc"); }
  void write(const fs::path& p, std::string_view text) { dir_.write(p, text); }
  manobra::test::TempDir dir_{"lfile"};
};

TEST_F(DiskLfile, LoadsFromDiskWithRootRelativeNames) {
  write("root/top.mis", "<MMAN=\"a\"><LFILE=\"inc/t.mis\"></MMAN>");
  write("root/inc/t.mis", "<TTRANS=\"always\" JPM=\"nowhere\">");
  const auto r = load_mission_file(dir_ / "root" / "top.mis", builtins());
  ASSERT_EQ(r.diagnostics.size(), 1u) << all_lines(r);
  EXPECT_EQ(r.diagnostics[0].where.file, "inc/t.mis");
  EXPECT_EQ(r.diagnostics[0].included_from[0].file, (dir_ / "root" / "top.mis").string());
}

TEST_F(DiskLfile, SymbolicLinksOutOfTheRootAreRefused) {
  write("outside.mis", "<TTRANS=\"always\" JPM=\"END\">");
  fs::create_symlink(dir_ / "outside.mis", dir_ / "root" / "inc" / "link.mis");
  write("root/top.mis", "<MMAN=\"a\"><LFILE=\"inc/link.mis\"></MMAN>");
  const auto r = load_mission_file(dir_ / "root" / "top.mis", builtins());
  ASSERT_GE(r.diagnostics.size(), 1u) << all_lines(r);
  EXPECT_EQ(r.diagnostics[0].code, Code::LF);
  EXPECT_NE(r.diagnostics[0].message.find("resolves outside the mission root"), std::string::npos);
}

TEST_F(DiskLfile, DirectoriesAndMissingFiles) {
  write("root/top.mis", "<MMAN=\"a\"><LFILE=\"inc\"><LFILE=\"nope.mis\"></MMAN>");
  const auto r = load_mission_file(dir_ / "root" / "top.mis", builtins());
  ASSERT_GE(r.diagnostics.size(), 2u) << all_lines(r);
  EXPECT_NE(r.diagnostics[0].message.find("not a regular file"), std::string::npos);
  EXPECT_NE(r.diagnostics[1].message.find("no such file"), std::string::npos);
}

TEST_F(DiskLfile, RootOptionAndTopFileOutsideTheRoot) {
  write("root/inc/top.mis", "<MMAN=\"a\"><LFILE=\"../shared.mis\"></MMAN>");
  write("root/shared.mis", "<TTRANS=\"always\" JPM=\"END\">");
  EXPECT_EQ(load_mission_file(dir_ / "root" / "inc" / "top.mis", builtins()).diagnostics.size(),
            1u);  // ../shared.mis leaves inc/
  const auto r = load_mission_file(dir_ / "root" / "inc" / "top.mis", builtins(), dir_ / "root");
  EXPECT_EQ(r.status, LoadStatus::Ok) << all_lines(r);
  const auto out =
      load_mission_file(dir_ / "root" / "shared.mis", builtins(), dir_ / "root" / "inc");
  ASSERT_EQ(out.diagnostics.size(), 1u);
  EXPECT_NE(out.diagnostics[0].message.find("outside the mission root"), std::string::npos);
  const auto missing = load_mission_file(dir_ / "root" / "none.mis", builtins());
  ASSERT_EQ(missing.diagnostics.size(), 1u);
  EXPECT_EQ(missing.diagnostics[0].where.line, 1u);
  EXPECT_NE(missing.diagnostics[0].message.find("no such file"), std::string::npos);
  const auto no_root = load_mission_file(dir_ / "root" / "top.mis", builtins(), dir_ / "nope");
  ASSERT_EQ(no_root.diagnostics.size(), 1u);
  EXPECT_NE(no_root.diagnostics[0].message.find("no such directory"), std::string::npos);
}

}  // namespace
}  // namespace manobra::mission::test
