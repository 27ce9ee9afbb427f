// A scratch directory per test, files in it, and the built `manobra` run in it.
#pragma once

#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <optional>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

#include "temp_dir.h"

namespace manobra::batch::test {

namespace fs = std::filesystem;

using manobra::test::slurp;

struct Output {
  int exit = -1;
  std::string out, err;
};

class BatchTest : public ::testing::Test {
 protected:
  void SetUp() override {
    scratch_.emplace("batch");
    dir_ = scratch_->path();
  }
  void TearDown() override { scratch_.reset(); }
  fs::path write(const std::string& rel, const std::string& text) {
    manobra::test::write_file(dir_ / rel, text);
    return dir_ / rel;
  }
  /// `manobra ARGS` in the scratch directory; `env` is prefixed (VAR=… assignments).
  Output manobra(const std::string& args, const std::string& env = "") {
    const fs::path out = dir_ / ".stdout", err = dir_ / ".stderr";
    const std::string cmd = "cd '" + dir_.string() + "' && env -u SLURM_ARRAY_TASK_ID " +
                            "-u JOB_COMPLETION_INDEX -u GTEST_SHARD_INDEX " + env + " '" +
                            MANOBRA_EXE "' " + args + " >'" + out.string() + "' 2>'" +
                            err.string() + "' </dev/null";
    const int status = std::system(cmd.c_str());
    Output r;
    r.exit = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    r.out = slurp(out);
    r.err = slurp(err);
    return r;
  }
  nlohmann::json json_file(const std::string& rel) {
    return nlohmann::json::parse(slurp(dir_ / rel), nullptr, false);
  }
  std::optional<manobra::test::TempDir> scratch_;  ///< removed afterwards unless the test failed
  fs::path dir_;
};

/// Live processes whose command line mentions `text`.
inline int processes_mentioning(const std::string& text) {
  int n = 0;
  for (const auto& e : fs::directory_iterator("/proc")) {
    const std::string name = e.path().filename().string();
    if (name.find_first_not_of("0123456789") != std::string::npos) continue;
    std::string cmd = slurp(e.path() / "cmdline");
    for (auto& c : cmd)
      if (c == '\0') c = ' ';
    if (cmd.find(text) != std::string::npos && cmd.find(" run ") != std::string::npos) ++n;
  }
  return n;
}

/// Missions over the built-ins and the test plugin.
constexpr const char* kOneSecond =
    "<MMAN=\"a\">\n<MAC=\"wait\" DURATION=\"1\"></MAC>\n<TTRANS=\"done\" JPM=\"b\">\n</MMAN>\n"
    "<MMAN=\"b\">\n<MAC=\"wait\" DURATION=\"0.5\"></MAC>\n<TTRANS=\"done\" JPM=\"END\">\n</MMAN>\n";

inline std::string one_action(const std::string& action, const std::string& params = "") {
  return "<MMAN=\"m\">\n<MAC=\"" + action + "\"" + params +
         "></MAC>\n<TTRANS=\"done\" "
         "JPM=\"END\">\n</MMAN>\n";
}

}  // namespace manobra::batch::test
