#include "manobra/support/files.h"

#include <gtest/gtest.h>
#include <sys/resource.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <csignal>

#include "temp_dir.h"

namespace manobra::support {
namespace {

namespace fs = std::filesystem;

/// The entries of a directory (to see that no temporary is left behind).
std::vector<std::string> listing(const fs::path& dir) {
  std::vector<std::string> out;
  for (const auto& e : fs::directory_iterator(dir)) out.push_back(e.path().filename().string());
  std::sort(out.begin(), out.end());
  return out;
}

TEST(ReadFile, ReadsARegularFileWhole) {
  test::TempDir dir("files");
  const std::string bytes("a\0b\xff\n", 5);
  const auto p = dir.write("f.bin", bytes);
  const auto got = read_file(p);
  ASSERT_TRUE(got) << format_file_error(got.error());
  EXPECT_EQ(*got, bytes);
  EXPECT_EQ(read_file(dir.write("empty", "")).value(), "");
}

TEST(ReadFile, RefusesWhatIsMissingADirectoryOrNotRegular) {
  test::TempDir dir("files");
  const auto missing = read_file(dir / "nope");
  ASSERT_FALSE(missing);
  EXPECT_EQ(format_file_error(missing.error()),
            (dir / "nope").string() + ": cannot open: No such file or directory");
  const auto d = read_file(dir.path());
  ASSERT_FALSE(d);
  EXPECT_EQ(d.error().message, "is a directory, not a file");
  // A FIFO with no writer: refused at once, never waited on.
  ASSERT_EQ(::mkfifo((dir / "fifo").c_str(), 0600), 0);
  const auto fifo = read_file(dir / "fifo");
  ASSERT_FALSE(fifo);
  EXPECT_EQ(fifo.error().message, "is not a regular file");
  // A character device that never ends.
  const auto zero = read_file("/dev/zero");
  ASSERT_FALSE(zero);
  EXPECT_EQ(zero.error().message, "is not a regular file");
}

TEST(ReadFile, RefusesMoreThanItsBound) {
  test::TempDir dir("files");
  const auto p = dir.write("big", std::string(1001, 'x'));
  EXPECT_TRUE(read_file(p, 1001));
  const auto got = read_file(p, 1000);
  ASSERT_FALSE(got);
  EXPECT_EQ(got.error().message, "is 1001 bytes, more than the 1000 bytes allowed");
}

TEST(OutputPath, RefusesWhatIsNotARegularFile) {
  test::TempDir dir("files");
  EXPECT_TRUE(check_output_path(dir / "new.txt"));
  EXPECT_TRUE(check_output_path(dir.write("old.txt", "x")));
  ASSERT_EQ(::mkfifo((dir / "fifo").c_str(), 0600), 0);
  EXPECT_EQ(check_output_path(dir / "fifo").error().message, "exists and is not a regular file");
  EXPECT_EQ(check_output_path(dir.path()).error().message, "is a directory, not a file");
  fs::create_symlink(dir / "old.txt", dir / "link");
  EXPECT_EQ(check_output_path(dir / "link").error().message,
            "is a symbolic link; give the file itself");
  EXPECT_FALSE(check_output_path("/dev/null"));
}

TEST(WriteAtomic, ReplacesTheFileAndLeavesNoTemporary) {
  test::TempDir dir("files");
  const auto p = dir.write("out.json", "old");
  ASSERT_TRUE(write_file_atomic(p, "new"));
  EXPECT_EQ(test::slurp(p), "new");
  ASSERT_TRUE(write_file_atomic(dir / "fresh.txt", "x"));
  EXPECT_EQ(listing(dir.path()), (std::vector<std::string>{"fresh.txt", "out.json"}));
}

TEST(WriteAtomic, NeverTouchesWhatIsNotARegularFile) {
  test::TempDir dir("files");
  ASSERT_EQ(::mkfifo((dir / "fifo").c_str(), 0600), 0);
  const auto r = write_file_atomic(dir / "fifo", "x");
  ASSERT_FALSE(r);
  struct stat st {};
  ASSERT_EQ(::lstat((dir / "fifo").c_str(), &st), 0);
  EXPECT_TRUE(S_ISFIFO(st.st_mode));  // still the FIFO, not removed or replaced
  const auto link_target = dir.write("target.txt", "keep");
  fs::create_symlink(link_target, dir / "link");
  EXPECT_FALSE(write_file_atomic(dir / "link", "x"));
  EXPECT_TRUE(fs::is_symlink(dir / "link"));
  EXPECT_EQ(test::slurp(link_target), "keep");
  EXPECT_FALSE(write_file_atomic(dir / "no_such_dir" / "f.txt", "x"));
}

TEST(WriteAtomic, AFailedWriteKeepsTheOldFile) {
  test::TempDir dir("files");
  const auto p = dir.write("db.sqlite", "precious");
  // A file-size limit below the new contents: the write fails with EFBIG (SIGXFSZ ignored).
  rlimit old{};
  ASSERT_EQ(::getrlimit(RLIMIT_FSIZE, &old), 0);
  const auto previous = std::signal(SIGXFSZ, SIG_IGN);
  rlimit small{4096, old.rlim_max};
  ASSERT_EQ(::setrlimit(RLIMIT_FSIZE, &small), 0);
  const auto r = write_file_atomic(p, std::string(100000, 'x'));
  ::setrlimit(RLIMIT_FSIZE, &old);
  std::signal(SIGXFSZ, previous);
  ASSERT_FALSE(r);
  EXPECT_NE(r.error().message.find("cannot write"), std::string::npos);
  EXPECT_EQ(test::slurp(p), "precious");
  EXPECT_EQ(listing(dir.path()), std::vector<std::string>{"db.sqlite"});
}

TEST(AtomicFile, CommitRenamesAndDroppingRemoves) {
  test::TempDir dir("files");
  const auto p = dir.write("report.png", "old");
  {
    auto f = AtomicFile::create(p);
    ASSERT_TRUE(f);
    test::write_file(f->temporary(), "abandoned");
    EXPECT_EQ(f->temporary().parent_path(), dir.path());
  }
  EXPECT_EQ(test::slurp(p), "old");
  EXPECT_EQ(listing(dir.path()), std::vector<std::string>{"report.png"});
  auto f = AtomicFile::create(p);
  ASSERT_TRUE(f);
  test::write_file(f->temporary(), "new");
  ASSERT_TRUE(f->commit());
  EXPECT_EQ(test::slurp(p), "new");
  EXPECT_FALSE(f->commit());
  EXPECT_EQ(listing(dir.path()), std::vector<std::string>{"report.png"});
}

}  // namespace
}  // namespace manobra::support
