// Shared test helper: runs a shell command and captures what it prints.
#pragma once

#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <string>

#include "temp_dir.h"

namespace manobra::test {

struct CommandOutput {
  int exit = -1;    ///< exit code; -1 when killed by a signal
  int signal = 0;   ///< the signal that ended it, or 0
  std::string out;  ///< standard output
  std::string err;  ///< standard error
};

/// Runs `command` with /bin/sh in `cwd` (the current directory when empty); its output is
/// captured through files in `scratch`.
inline CommandOutput run_command(const std::string& command, const fs::path& scratch,
                                 const fs::path& cwd = {}) {
  const fs::path out = scratch / ".stdout", err = scratch / ".stderr";
  std::string cmd;
  if (!cwd.empty()) cmd = "cd '" + cwd.string() + "' && ";
  cmd += "(" + command + ") >'" + out.string() + "' 2>'" + err.string() + "' </dev/null";
  const int status = std::system(cmd.c_str());
  CommandOutput r;
  if (WIFEXITED(status)) r.exit = WEXITSTATUS(status);
  if (WIFSIGNALED(status)) r.signal = WTERMSIG(status);
  r.out = slurp(out);
  r.err = slurp(err);
  std::error_code ec;
  fs::remove(out, ec);
  fs::remove(err, ec);
  return r;
}

}  // namespace manobra::test
