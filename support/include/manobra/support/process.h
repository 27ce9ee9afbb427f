// Child processes as the batch runner, the bench and the graph command use them.
//
// Thread-safety: set_address_space_limit is async-signal-safe (for a child between fork and
// exec); the others may be called from any thread.
#pragma once

#include <sys/types.h>

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

namespace manobra::support {

/// "SIGSEGV", "SIGKILL", … or "signal N" for a number without a name.
std::string signal_name(int signal);

/// Limits this process's address space (RLIMIT_AS, soft and hard) to `bytes`; 0 leaves it.
/// Async-signal-safe. False when the kernel refused it.
bool set_address_space_limit(std::uint64_t bytes);

/// A child as the batch runner and the service start them: argv[0] is the executable (no search
/// of PATH), stdin /dev/null, stdout and stderr into `output` (truncated), nothing else
/// inherited, default signal dispositions and mask, its own process group (so that a signal to
/// -pid reaches what it starts too), its address space limited to `memory_mib` MiB (0: none;
/// under AddressSanitizer, whose shadow memory an address-space limit would starve, its RSS
/// limit instead), run in `cwd` when given. With `die_with_parent` the child is killed
/// (SIGKILL) when the thread that started it ends, the whole process killed too. With
/// `hold_stop_signals` it starts with SIGINT, SIGTERM, SIGUSR1 and SIGUSR2 (pause, resume)
/// blocked: one sent before it is ready stays pending until it takes them (as `manobra run`'s
/// watcher does), never kills it early.
struct SpawnOptions {
  std::vector<std::string> args;
  std::filesystem::path output;
  std::uint64_t memory_mib = 0;
  std::filesystem::path cwd;
  bool die_with_parent = false;
  bool hold_stop_signals = false;
};

/// fork + exec (only async-signal-safe calls in the child): its pid, or -1 (errno set) when the
/// output cannot be opened or fork fails. The caller reaps it.
pid_t spawn(const SpawnOptions& options);

/// waitpid(pid, 0) until it returns for a reason other than EINTR: the wait status, or -1 when
/// there is no such child.
int reap(pid_t pid);

}  // namespace manobra::support
