// Files no person would write: 100 MB missions, include bombs, NUL bytes on disk, binary files
// (an ELF executable, a PNG image) given as missions. Each is a clean error naming the file.
#include <fmt/format.h>
#include <sys/resource.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "lang_test_util.h"
#include "temp_dir.h"

namespace manobra::mission::test {
namespace {

namespace fs = std::filesystem;

long max_rss_kib() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return u.ru_maxrss;
}

class Faults : public ::testing::Test {
 protected:
  fs::path write(const std::string& name, std::string_view bytes) {
    return dir_.write(name, bytes);
  }
  manobra::test::TempDir dir_{"faults"};
};

TEST_F(Faults, AHundredMegabyteMissionIsACleanCMWithoutReadingIt) {
  // 100 MB of a real mission, repeated: the size alone refuses it (64 MiB per file).
  const std::string unit = "<MMAN=\"m\"><TTRANS=\"always\" JPM=\"END\"></MMAN>\n";
  {
    std::ofstream out(dir_ / "big.mis", std::ios::binary);
    std::string block;
    while (block.size() < (1u << 20)) block += unit;
    for (int i = 0; i < 100; ++i) out << block;
  }
  ASSERT_GE(fs::file_size(dir_ / "big.mis"), 100'000'000u);
  const long before = max_rss_kib();
  const auto r = load_mission_file(dir_ / "big.mis", builtins());
  const long grown_mib = (max_rss_kib() - before) / 1024;
  EXPECT_EQ(r.status, LoadStatus::Failed);
  ASSERT_EQ(r.diagnostics.size(), 1u) << all_lines(r);
  EXPECT_EQ(r.diagnostics[0].code, Code::CM);
  EXPECT_NE(r.diagnostics[0].message.find("larger than 67108864 bytes"), std::string::npos)
      << all_lines(r);
  EXPECT_LT(grown_mib, 32) << "the loader read the file it refused";
  // The same held in memory.
  std::string text;
  text.reserve(100u << 20);
  while (text.size() < (100u << 20)) text += unit;
  const auto m = load_mission_text(text, builtins(), "big.mis");
  ASSERT_EQ(m.diagnostics.size(), 1u) << all_lines(m);
  EXPECT_EQ(m.diagnostics[0].code, Code::CM);
}

TEST(FaultsBomb, AFileIncludingItselfTwiceIsACycleErrorAtEachPlace) {
  MemorySource src;
  src.add("top.mis", "<MMAN=\"a\"><LFILE=\"top.mis\"><LFILE=\"top.mis\"></MMAN>");
  const auto r = load_mission(src, "top.mis", builtins());
  EXPECT_EQ(r.status, LoadStatus::Failed);
  ASSERT_EQ(r.diagnostics.size(), 2u) << all_lines(r);
  EXPECT_EQ(format_diagnostic(r.diagnostics[0]),
            "<LF> top.mis:1:11: LFILE cycle: top.mis -> top.mis");
  EXPECT_EQ(format_diagnostic(r.diagnostics[1]),
            "<LF> top.mis:1:28: LFILE cycle: top.mis -> top.mis");
}

TEST(FaultsBomb, EachLevelIncludingTheNextFourTimesStopsAtTheElementLimit) {
  // 12 levels of four inclusions each: 4^11 (4 million) copies of the leaf if expanded. The
  // element limit (100 000 here, 4 million by default) counts every copy and stops it there.
  MemorySource src;
  src.add("top.mis", "<MMAN=\"a\"><LFILE=\"f1.mis\"></MMAN>");
  for (int i = 1; i < 12; ++i) {
    std::string level;
    for (int k = 0; k < 4; ++k) level += fmt::format("<LFILE=\"f{}.mis\">\n", i + 1);
    src.add(fmt::format("f{}.mis", i), level);
  }
  src.add("f12.mis", "<TTRANS=\"always\" JPM=\"END\">\n");
  LoadOptions o;
  o.limits.max_elements = 100'000;
  const auto r = load_mission(src, "top.mis", builtins(), o);
  EXPECT_EQ(r.status, LoadStatus::Failed);
  ASSERT_FALSE(r.diagnostics.empty());
  bool limit = false;
  for (const auto& d : r.diagnostics)
    limit |= d.code == Code::CM && d.message == "more than 100000 elements in the mission's files";
  EXPECT_TRUE(limit) << all_lines(r);
  EXPECT_LE(r.diagnostics.size(), 1001u);
}

TEST(FaultsBomb, ABombDeeperThanTheIncludeDepthStopsThere) {
  // 40 levels of doubling (2^40 leaves if expanded): refused at the include depth, every path
  // below the limit stops at once.
  MemorySource src;
  src.add("top.mis", "<MMAN=\"a\"><LFILE=\"f1.mis\"></MMAN>");
  for (int i = 1; i < 40; ++i)
    src.add(fmt::format("f{}.mis", i),
            fmt::format("<LFILE=\"f{0}.mis\"><LFILE=\"f{0}.mis\">", i + 1));
  src.add("f40.mis", "<TTRANS=\"always\" JPM=\"END\">");
  const auto r = load_mission(src, "top.mis", builtins());
  EXPECT_EQ(r.status, LoadStatus::Failed);
  ASSERT_FALSE(r.diagnostics.empty());
  EXPECT_EQ(r.diagnostics[0].code, Code::CM) << all_lines(r);
  EXPECT_NE(r.diagnostics[0].message.find("deeper than 16 files"), std::string::npos)
      << all_lines(r);
  EXPECT_LE(r.diagnostics.size(), 1001u);
}

/// The load failed, its first diagnostic an <LF> at line:column whose message says `says`.
void expect_first_lf(const LoadResult& r, std::uint32_t line, std::uint32_t column,
                     std::string_view says) {
  EXPECT_EQ(r.status, LoadStatus::Failed);
  ASSERT_FALSE(r.diagnostics.empty());
  EXPECT_EQ(r.diagnostics[0].code, Code::LF);
  EXPECT_EQ(r.diagnostics[0].where.line, line);
  EXPECT_EQ(r.diagnostics[0].where.column, column);
  EXPECT_NE(r.diagnostics[0].message.find(says), std::string::npos) << all_lines(r);
}

TEST_F(Faults, NulBytesInAFileOnDiskAreLFAtTheirPlace) {
  const std::string text =
      "<MMAN=\"a\">\n  <TTRANS=\"always\" " + std::string(2, '\0') + "JPM=\"END\">\n</MMAN>\n";
  expect_first_lf(load_mission_file(write("nul.mis", text), builtins()), 2, 20, "NUL");
}

TEST_F(Faults, InvalidUtf8InAFileOnDiskIsLFAtItsPlace) {
  // An overlong encoding of '/' (0xC0 0xAF) inside a target name.
  const auto file =
      write("bad.mis", "<MMAN=\"a\">\n<TTRANS=\"always\" JPM=\"E\xC0\xAFND\">\n</MMAN>\n");
  expect_first_lf(load_mission_file(file, builtins()), 2, 24, "0xC0");
}

/// A binary file given as a mission: errors from its first byte, capped, each one line.
void expect_binary_refused(const LoadResult& r, std::string_view first_says) {
  EXPECT_EQ(r.status, LoadStatus::Failed);
  EXPECT_FALSE(r.mission);
  ASSERT_FALSE(r.diagnostics.empty());
  EXPECT_EQ(r.diagnostics[0].where.line, 1u) << all_lines(r);
  EXPECT_EQ(r.diagnostics[0].where.column, 1u) << all_lines(r);
  EXPECT_NE(r.diagnostics[0].message.find(first_says), std::string::npos) << all_lines(r);
  EXPECT_LE(r.diagnostics.size(), 1001u);
  for (const auto& d : r.diagnostics)
    EXPECT_EQ(format_diagnostic(d).find('\n'), std::string::npos) << format_diagnostic(d);
}

TEST_F(Faults, AnExecutableGivenAsAMissionIsRefusedCleanly) {
  // This test program itself: an ELF file of several megabytes.
  std::ifstream self("/proc/self/exe", std::ios::binary);
  const std::string elf((std::istreambuf_iterator<char>(self)), {});
  ASSERT_EQ(elf.substr(0, 4),
            "\x7F"
            "ELF");
  expect_binary_refused(load_mission_file(write("prog.mis", elf), builtins()), "U+007F");
}

TEST_F(Faults, AnImageGivenAsAMissionIsRefusedCleanly) {
  // A PNG: its signature, an IHDR chunk and bytes of every value.
  std::string png("\x89PNG\r\n\x1a\n\0\0\0\x0dIHDR\0\0\0\x10\0\0\0\x10\x08\x06\0\0\0", 29);
  for (int round = 0; round < 64; ++round)
    for (int b = 0; b < 256; ++b) png += static_cast<char>((b * 37 + round) & 0xFF);
  expect_binary_refused(load_mission_file(write("picture.png", png), builtins()), "0x89");
}

}  // namespace
}  // namespace manobra::mission::test
