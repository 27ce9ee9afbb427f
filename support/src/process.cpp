#include "manobra/support/process.h"

#include <fcntl.h>
#include <fmt/format.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/resource.h>
#include <sys/syscall.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>

namespace manobra::support {

namespace {

#if defined(__SANITIZE_ADDRESS__)
#define MANOBRA_ADDRESS_SANITIZER 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define MANOBRA_ADDRESS_SANITIZER 1
#endif
#endif

#ifdef MANOBRA_ADDRESS_SANITIZER
/// A build with AddressSanitizer reserves terabytes of shadow address space before main, so an
/// address-space limit would stop every child at once: its memory limit is AddressSanitizer's
/// own RSS limit instead (beyond it AddressSanitizer reports and ends the child).
constexpr bool kAddressSpaceLimit = false;
std::vector<std::string> child_environment(std::uint64_t mem_mib) {
  std::vector<std::string> env;
  for (char** e = environ; *e; ++e) {
    if (std::strncmp(*e, "ASAN_OPTIONS=", 13) != 0) env.emplace_back(*e);
  }
  const char* asan = std::getenv("ASAN_OPTIONS");
  std::string options = std::string("ASAN_OPTIONS=") + (asan ? asan : "");
  if (mem_mib > 0) options += fmt::format("{}hard_rss_limit_mb={}", asan ? ":" : "", mem_mib);
  env.push_back(options);
  return env;
}
#else
constexpr bool kAddressSpaceLimit = true;
std::vector<std::string> child_environment(std::uint64_t) {
  std::vector<std::string> env;
  for (char** e = environ; *e; ++e) env.emplace_back(*e);
  return env;
}
#endif

}  // namespace

pid_t spawn(const SpawnOptions& o) {
  const auto& args = o.args;
  const std::uint64_t mem_mib = o.memory_mib;
  std::vector<char*> argv;
  for (const auto& a : args) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  const std::vector<std::string> env = child_environment(mem_mib);
  std::vector<char*> envp;
  for (const auto& e : env) envp.push_back(const_cast<char*>(e.c_str()));
  envp.push_back(nullptr);
  const std::string cwd = o.cwd.string();
  const int in = ::open("/dev/null", O_RDONLY | O_CLOEXEC);
  const int out = ::open(o.output.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (in < 0 || out < 0) {
    if (in >= 0) ::close(in);
    if (out >= 0) ::close(out);
    return -1;
  }
  const pid_t parent = ::getpid();
  const pid_t pid = ::fork();
  if (pid == 0) {
    if (o.die_with_parent) {
      ::prctl(PR_SET_PDEATHSIG, SIGKILL);
      if (::getppid() != parent) ::_exit(125);  // it died before the line above
    }
    ::setpgid(0, 0);
    sigset_t mask;
    sigemptyset(&mask);
    if (o.hold_stop_signals) {
      sigaddset(&mask, SIGINT);
      sigaddset(&mask, SIGTERM);
      sigaddset(&mask, SIGUSR1);
      sigaddset(&mask, SIGUSR2);
    }
    ::sigprocmask(SIG_SETMASK, &mask, nullptr);
    for (const int s : {SIGINT, SIGTERM, SIGPIPE, SIGCHLD}) ::signal(s, SIG_DFL);
    if (::dup2(in, 0) < 0 || ::dup2(out, 1) < 0 || ::dup2(out, 2) < 0) ::_exit(126);
    ::syscall(SYS_close_range, 3u, ~0u, 0u);  // nothing else leaks into the child
    if (!cwd.empty() && ::chdir(cwd.c_str()) != 0) ::_exit(126);
    if (kAddressSpaceLimit) support::set_address_space_limit(mem_mib << 20);
    ::execve(argv[0], argv.data(), envp.data());
    const char msg[] = "manobra: cannot execute the child\n";
    [[maybe_unused]] const auto w = ::write(2, msg, sizeof msg - 1);
    ::_exit(127);
  }
  ::close(in);
  ::close(out);
  if (pid > 0) ::setpgid(pid, pid);  // also here: no race with the first kill
  return pid;
}

std::string signal_name(int signal) {
  if (const char* abbrev = ::sigabbrev_np(signal)) return std::string("SIG") + abbrev;
  return fmt::format("signal {}", signal);
}

bool set_address_space_limit(std::uint64_t bytes) {
  if (bytes == 0) return true;
  const rlimit lim{static_cast<rlim_t>(bytes), static_cast<rlim_t>(bytes)};
  return ::setrlimit(RLIMIT_AS, &lim) == 0;
}

int reap(pid_t pid) {
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0) {
    if (errno != EINTR) return -1;
  }
  return status;
}

}  // namespace manobra::support
