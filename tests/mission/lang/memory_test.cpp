// The loader's memory is bounded by what it keeps: not by tags counted in comments, not by the
// length of include chains times the number of inclusions, not by a long value quoted at every
// inclusion of its file.
#include <gtest/gtest.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <functional>
#include <new>
#include <string>

#include "child.h"
#include "lang_test_util.h"

namespace manobra::mission::test {
namespace {

constexpr std::size_t kMiB = std::size_t{1} << 20;

/// The process's address space now, in bytes (first field of /proc/self/statm, in pages).
std::size_t address_space() {
  std::FILE* f = std::fopen("/proc/self/statm", "r");
  unsigned long pages = 0;
  if (f != nullptr) {
    if (std::fscanf(f, "%lu", &pages) != 1) pages = 0;
    std::fclose(f);
  }
  return static_cast<std::size_t>(pages) * static_cast<std::size_t>(::sysconf(_SC_PAGESIZE));
}

/// What a child process that loads ended with.
enum Outcome { kLoaded = 0, kNoLimit = 2, kOutOfMemory = 3, kWrongResult = 4, kCrashed = 5 };

/// Runs `load` in a child process whose address space may grow by `budget` bytes at the most:
/// whether it loaded within it (and `load` found the result right) or how it failed.
int load_within(std::size_t budget, const std::function<bool()>& load) {
  const pid_t pid = ::fork();
  if (pid == 0) {
    const auto limit = static_cast<rlim_t>(address_space() + budget);
    const struct rlimit rl { limit, limit };
    if (::setrlimit(RLIMIT_AS, &rl) != 0) ::_exit(2);
    try {
      ::_exit(load() ? kLoaded : kWrongResult);
    } catch (const std::bad_alloc&) {
      ::_exit(kOutOfMemory);
    }
  }
  int status = 0;
  ::waitpid(pid, &status, 0);
  return WIFEXITED(status) ? WEXITSTATUS(status) : kCrashed;
}

// A sanitizer reserves terabytes of shadow memory: an address-space limit means nothing there.
#define SKIP_UNDER_SANITIZERS() \
  if (manobra::test::kSlowdown != 1.0) GTEST_SKIP() << "address-space limits under a sanitizer"

TEST(Memory, TagsInCommentsReserveNothing) {
  SKIP_UNDER_SANITIZERS();
  // 12 MiB of comments full of what looks like opening tags, around one small maneuver.
  std::string text = "<MMAN=\"a\"><TTRANS=\"always\" JPM=\"END\"></MMAN>\n";
  const std::string comment = "<!-- <TTRANS <MMAN <MAC {N <T<MM<MA{ -->\n";
  while (text.size() < 12 * kMiB) text += comment;
  EXPECT_EQ(
      load_within(
          256 * kMiB,
          [&] { return load_mission_text(text, builtins(), "m.mis").status == LoadStatus::Ok; }),
      kLoaded);
}

/// Sixteen files with long names, each including the next three times: the include chains of
/// the inclusions the element cap admits.
MemorySource deep_long_named_includes() {
  MemorySource src;
  const auto name = [](int i) {
    std::string n(200, char('a' + i));
    n += ".mis";
    return n;
  };
  src.add("top.mis", "<LFILE=\"" + name(0) + "\">");
  for (int i = 0; i < 16; ++i) {
    std::string text;
    for (int k = 0; k < 3 && i < 15; ++k) text += "<LFILE=\"" + name(i + 1) + "\">\n";
    if (i == 15) text = "<!-- the last one -->\n";
    src.add(name(i), text);
  }
  return src;
}

TEST(Memory, IncludeChainsAreSharedNotCopied) {
  SKIP_UNDER_SANITIZERS();
  const MemorySource src = deep_long_named_includes();
  LoadOptions o;
  o.limits.max_elements = 300'000;
  // 300 000 inclusions, 15 deep on average, 204-byte names: copied chains take over 1 GiB.
  EXPECT_EQ(load_within(128 * kMiB,
                        [&] {
                          const auto r = load_mission(src, "top.mis", builtins(), o);
                          return !r.diagnostics.empty() &&
                                 r.diagnostics[0].message.starts_with("more than 300000 elements");
                        }),
            kLoaded);
}

TEST(Memory, AsManyInclusionsAsTheElementCapAdmitsFitIn2GiB) {
  SKIP_UNDER_SANITIZERS();
  const MemorySource src = deep_long_named_includes();
  // 4 000 000 inclusions (the default cap), 15 deep on average: 16 bytes each, not 3.5 KiB.
  EXPECT_EQ(load_within(2048 * kMiB,
                        [&] {
                          const auto r = load_mission(src, "top.mis", builtins());
                          return !r.diagnostics.empty() &&
                                 r.diagnostics[0].message.starts_with("more than 4000000 elements");
                        }),
            kLoaded);
}

TEST(Memory, IncludeChainsOfDiagnosticsNameEveryFile) {
  const MemorySource src = deep_long_named_includes();
  LoadOptions o;
  o.limits.max_elements = 2'000;
  const auto r = load_mission(src, "top.mis", builtins(), o);
  ASSERT_FALSE(r.diagnostics.empty());
  const Diagnostic& d = r.diagnostics[0];
  EXPECT_EQ(d.message, "more than 2000 elements in the mission's files") << format_diagnostic(d);
  // The cut falls in a file of the chain: each file is named after its place in it.
  const auto place = [](const std::string& file) { return std::size_t(file[0] - 'a'); };
  ASSERT_NE(d.where.file, "top.mis");
  ASSERT_EQ(d.included_from.size(), place(d.where.file) + 1) << format_diagnostic(d);
  EXPECT_EQ(d.included_from.back().file, "top.mis");
  for (std::size_t i = 0; i + 1 < d.included_from.size(); ++i)
    EXPECT_EQ(place(d.included_from[i].file) + 1 + i, place(d.where.file)) << format_diagnostic(d);
}

TEST(Memory, ALongValueIncludedManyTimesGivesAShortLog) {
  // One 256 KiB value, wrong, in a file included 400 times.
  MemorySource src;
  std::string top;
  for (int i = 0; i < 400; ++i) top += "<LFILE=\"v.mis\">\n";
  src.add("top.mis", "<MMAN=\"m\">\n" + top + "<TTRANS=\"always\" JPM=\"END\"></MMAN>\n");
  src.add("v.mis", "<MAC=\"wait\" DURATION=\"" + std::string(256 * 1024, '9') + "x\"></MAC>\n");
  const auto r = load_mission(src, "top.mis", builtins());
  ASSERT_EQ(r.status, LoadStatus::Failed);
  const std::string log = all_lines(r);
  ASSERT_LT(log.size(), 64u * 1024) << log.substr(0, 2000);
  ASSERT_FALSE(r.diagnostics.empty());
  const Diagnostic& last = r.diagnostics.back();
  EXPECT_EQ(last.code, Code::CM);
  EXPECT_EQ(last.where.file, "v.mis");
  EXPECT_NE(last.message.find("more errors in v.mis not shown"), std::string::npos) << log;
  // The first error quotes the start of the value, cut.
  EXPECT_NE(r.diagnostics[0].message.find("\"999"), std::string::npos) << r.diagnostics[0].message;
  EXPECT_NE(r.diagnostics[0].message.find("…\""), std::string::npos) << r.diagnostics[0].message;
}

}  // namespace
}  // namespace manobra::mission::test
