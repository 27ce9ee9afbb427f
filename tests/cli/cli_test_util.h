// Runs the built `manobra` binary in a scratch directory and captures what it prints.
#pragma once

#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <optional>
#include <fstream>
#include <sstream>
#include <string>

#include "temp_dir.h"

namespace manobra::cli::test {

namespace fs = std::filesystem;

struct Output {
  int exit = -1;
  std::string out;
  std::string err;
};

using manobra::test::slurp;

/// A fresh directory per test, removed afterwards.
class CliTest : public ::testing::Test {
 protected:
  void SetUp() override {
    scratch_.emplace("cli");
    dir_ = scratch_->path();
  }
  void TearDown() override { scratch_.reset(); }

  void write(const std::string& rel, const std::string& text) {
    manobra::test::write_file(dir_ / rel, text);
  }

  /// `manobra ARGS` with the scratch directory (or `cwd`) as working directory.
  Output run(const std::string& args, const fs::path& cwd = {}) {
    const fs::path where = cwd.empty() ? dir_ : cwd;
    const fs::path out = dir_ / ".stdout", err = dir_ / ".stderr";
    const std::string cmd = "cd '" + where.string() + "' && '" MANOBRA_BIN "' " + args + " >'" +
                            out.string() + "' 2>'" + err.string() + "'";
    const int status = std::system(cmd.c_str());
    Output r;
    r.exit = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    r.out = slurp(out);
    r.err = slurp(err);
    fs::remove(out);
    fs::remove(err);
    return r;
  }

  std::optional<manobra::test::TempDir> scratch_;  ///< removed afterwards unless the test failed
  fs::path dir_;
};

constexpr const char* kClean =
    "<MMAN=\"a\">\n<MAC=\"wait\" DURATION=\"1\"></MAC>\n<TTRANS=\"done\" JPM=\"b\" TIME=\"0.5\">\n"
    "</MMAN>\n<MMAN=\"b\"><TTRANS=\"always\" JPM=\"END\"></MMAN>\n";

constexpr const char* kBroken =
    "<MMAN=\"a\">\n<MAC=\"wiat\"></MAC>\n<TTRANS=\"always\" JPM=\"zz\">\n</MMAN>\n";

constexpr const char* kBrokenLog =
    "<R> bad.mis:2:7: unknown action \"wiat\" (did you mean \"wait\"?)\n"
    "<TJPM> bad.mis:3:23: JPM \"zz\": no such maneuver (nor END or ABORT)\n";

}  // namespace manobra::cli::test
