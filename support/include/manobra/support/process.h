// Child processes as the batch runner, the bench and the graph command use them.
//
// Thread-safety: set_address_space_limit is async-signal-safe (for a child between fork and
// exec); the others may be called from any thread.
#pragma once

#include <sys/types.h>

#include <cstdint>
#include <string>

namespace manobra::support {

/// "SIGSEGV", "SIGKILL", … or "signal N" for a number without a name.
std::string signal_name(int signal);

/// Limits this process's address space (RLIMIT_AS, soft and hard) to `bytes`; 0 leaves it.
/// Async-signal-safe. False when the kernel refused it.
bool set_address_space_limit(std::uint64_t bytes);

/// waitpid(pid, 0) until it returns for a reason other than EINTR: the wait status, or -1 when
/// there is no such child.
int reap(pid_t pid);

}  // namespace manobra::support
