// Shared test fixtures: a scratch directory per test, whole-file reads and writes.
#pragma once

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <string_view>

namespace manobra::test {

namespace fs = std::filesystem;

/// The whole file ("" when it cannot be read).
inline std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

/// Writes `text` to `p`, creating its directories; returns `p`.
inline fs::path write_file(const fs::path& p, std::string_view text) {
  if (p.has_parent_path()) fs::create_directories(p.parent_path());
  std::ofstream(p, std::ios::binary) << text;
  return p;
}

/// A fresh directory under the system's temporary directory, named by `tag`, the process and
/// the running test; removed when destroyed unless the test failed (kept for a look).
class TempDir {
 public:
  explicit TempDir(std::string_view tag) {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    std::string name = "manobra_" + std::string(tag) + "_" + std::to_string(::getpid());
    if (info != nullptr) name += std::string("_") + info->test_suite_name() + "_" + info->name();
    for (char& c : name)
      if (c == '/') c = '_';
    path_ = fs::temp_directory_path() / name;
    fs::remove_all(path_);
    fs::create_directories(path_);
  }
  ~TempDir() {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    if (info == nullptr || !info->result()->Failed()) {
      std::error_code ec;
      fs::remove_all(path_, ec);
    }
  }
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;

  const fs::path& path() const { return path_; }
  fs::path operator/(const fs::path& rel) const { return path_ / rel; }
  /// Writes `text` to `rel` under the directory; returns the full path.
  fs::path write(const fs::path& rel, std::string_view text) const {
    return write_file(path_ / rel, text);
  }

 private:
  fs::path path_;
};

}  // namespace manobra::test
