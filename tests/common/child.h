// Shared test helper: a command run as a child process that the test can signal, limit and wait
// for (run_command in command.h waits for the end; this one does not).
#pragma once

#include <fcntl.h>
#include <signal.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <string>
#include <thread>
#include <vector>

#include "slowdown.h"

namespace manobra::test {

struct ChildOptions {
  std::filesystem::path output;    ///< stdout and stderr go here
  std::filesystem::path cwd;       ///< working directory (empty: the test's)
  long long file_size_limit = -1;  ///< RLIMIT_FSIZE in bytes, SIGXFSZ ignored (< 0: none)
  int stdout_fd = -1;              ///< >= 0: stdout goes here instead (a pipe's end)
};

struct ChildExit {
  int code = -1;         ///< exit status, or -1 when ended by a signal
  int signal = 0;        ///< the signal that ended it, or 0
  double seconds = 0;    ///< from the call (or its signal) to the exit
  bool in_time = false;  ///< it exited within the bound (otherwise it was killed)
};

class Child {
 public:
  Child(std::vector<std::string> argv, const ChildOptions& options) {
    std::vector<char*> raw;  // made before fork: the child only calls async-signal-safe functions
    for (auto& a : argv) raw.push_back(a.data());
    raw.push_back(nullptr);
    const std::string out = options.output.string(), cwd = options.cwd.string();
    pid_ = ::fork();
    if (pid_ != 0) return;
    const int fd = ::open(out.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    ::dup2(options.stdout_fd >= 0 ? options.stdout_fd : fd, 1);
    ::dup2(fd, 2);
    if (options.stdout_fd >= 0) ::close(options.stdout_fd);
    if (!cwd.empty() && ::chdir(cwd.c_str()) != 0) ::_exit(126);
    if (options.file_size_limit >= 0) {
      struct sigaction ignore {};
      ignore.sa_handler = SIG_IGN;
      ::sigaction(SIGXFSZ, &ignore, nullptr);
      const auto limit = static_cast<rlim_t>(options.file_size_limit);
      const struct rlimit rl { limit, limit };
      ::setrlimit(RLIMIT_FSIZE, &rl);
    }
    ::execv(raw[0], raw.data());
    ::_exit(127);
  }
  ~Child() {
    if (pid_ > 0 && !reaped_) {
      ::kill(pid_, SIGKILL);
      int status = 0;
      ::waitpid(pid_, &status, 0);
    }
  }
  Child(const Child&) = delete;
  Child& operator=(const Child&) = delete;

  bool started() const { return pid_ > 0; }
  pid_t pid() const { return pid_; }
  /// Sends `sig` (0: none) and waits for the exit, at most `bound` seconds; then SIGKILL.
  ChildExit finish(int sig, double bound) {
    ChildExit e;
    const auto from = std::chrono::steady_clock::now();
    if (sig != 0 && !reaped_) ::kill(pid_, sig);
    for (;;) {
      const double waited =
          std::chrono::duration<double>(std::chrono::steady_clock::now() - from).count();
      if (reaped_ || ::waitpid(pid_, &status_, WNOHANG) == pid_) {
        e.in_time = true;
        e.seconds = waited;
        break;
      }
      if (waited > bound) {
        ::kill(pid_, SIGKILL);
        ::waitpid(pid_, &status_, 0);
        e.seconds = waited;
        break;
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(5));
    }
    reaped_ = true;
    if (WIFEXITED(status_)) e.code = WEXITSTATUS(status_);
    if (WIFSIGNALED(status_)) e.signal = WTERMSIG(status_);
    return e;
  }

 private:
  pid_t pid_ = -1;
  int status_ = 0;
  bool reaped_ = false;
};

/// The last event (line) of a JSON Lines trace, without its newline ("" when there is none).
inline std::string last_event(const std::string& trace) {
  std::string body = trace;
  if (!body.empty() && body.back() == '\n') body.pop_back();
  return body.substr(body.rfind('\n') + 1);
}

/// Whether the trace's last event is its mission_end with `result` and `message`.
inline bool ends_with_mission_end(const std::string& trace, const std::string& result,
                                  const std::string& message) {
  const std::string end =
      "\"event\":\"mission_end\",\"result\":\"" + result + "\",\"message\":\"" + message + "\"}";
  const std::string last = last_event(trace);
  return last.size() >= end.size() && last.compare(last.size() - end.size(), end.size(), end) == 0;
}

/// Polls `ready` every 10 ms for at most `seconds`; whether it became true.
template <class Ready>
bool wait_until(Ready ready, double seconds) {
  const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
  while (!ready()) {
    if (std::chrono::steady_clock::now() > end) return false;
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  return true;
}

}  // namespace manobra::test
