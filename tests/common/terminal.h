// Shared test helper: runs a program on a pseudo-terminal (standard input, output and error all
// on it), as a user at a terminal would, and captures what it wrote there.
#pragma once

#include <poll.h>
#include <pty.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <utility>
#include <vector>

namespace manobra::test {

struct TerminalOutput {
  int exit = -1;  ///< exit code; -1 when killed by a signal or timed out
  bool timed_out = false;
  std::string text;  ///< everything written to the terminal, "\r\n" as the terminal has it
};

/// Runs `argv` in `cwd` on a new pseudo-terminal with `env` added to the environment; kills it
/// after `timeout_s` seconds.
inline TerminalOutput run_on_terminal(const std::vector<std::string>& argv,
                                      const std::filesystem::path& cwd,
                                      const std::vector<std::pair<std::string, std::string>>& env,
                                      double timeout_s = 120) {
  TerminalOutput r;
  int master = -1;
  const pid_t pid = ::forkpty(&master, nullptr, nullptr, nullptr);
  if (pid < 0) return r;
  if (pid == 0) {
    if (::chdir(cwd.c_str()) != 0) ::_exit(126);
    for (const auto& [k, v] : env) ::setenv(k.c_str(), v.c_str(), 1);
    std::vector<char*> args;
    for (const auto& a : argv) args.push_back(const_cast<char*>(a.c_str()));
    args.push_back(nullptr);
    ::execv(args[0], args.data());
    ::_exit(127);
  }
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_s);
  char buf[4096];
  for (;;) {
    const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(
        deadline - std::chrono::steady_clock::now());
    if (left.count() <= 0) {
      r.timed_out = true;
      ::kill(pid, SIGKILL);
      break;
    }
    pollfd p{master, POLLIN, 0};
    if (::poll(&p, 1, static_cast<int>(left.count())) < 0 && errno != EINTR) break;
    const ssize_t n = ::read(master, buf, sizeof buf);
    if (n > 0) {
      r.text.append(buf, static_cast<std::size_t>(n));
    } else if (n == 0 || (n < 0 && errno != EINTR && errno != EAGAIN)) {
      break;  // EIO: the program closed the terminal's last writer
    }
  }
  ::close(master);
  int status = 0;
  ::waitpid(pid, &status, 0);
  if (!r.timed_out && WIFEXITED(status)) r.exit = WEXITSTATUS(status);
  return r;
}

}  // namespace manobra::test
