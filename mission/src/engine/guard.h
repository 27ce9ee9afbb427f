// Calls into actions and transitions with a wall-time limit (engine-private).
//
// A guarded call runs on a call thread while the engine thread waits for it, at most the limit.
// A call that overruns is abandoned: the engine stops waiting, the call thread is left to it (it
// is detached and never joined), and the next call gets a fresh call thread. The Context an
// abandoned call holds is closed: whatever it asks of the engine afterwards is refused (neutral
// answers, nothing recorded), so the engine's state is only ever touched by one thread at a time.
// What the abandoned call uses (its object, a copy of its factory, which keeps a plugin library
// loaded) is kept in a process-wide list and never destroyed: its thread may still be running
// it, and once it returns its destructor could reach what the run has since released.
//
// Thread-safety contract: call() and keep() are used by the engine thread only, one call at a
// time; interrupt() may be called from any thread; running() from any thread.
#pragma once

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <functional>
#include <memory>
#include <mutex>
#include <string>

#include "manobra/mission/behaviour.h"

namespace manobra::mission::detail {

class RunContext;

/// How a guarded call ended.
enum class CallStatus {
  Returned,  ///< the call returned a value
  Threw,     ///< the call threw (message in CallResult::error)
  Overran,   ///< the limit passed first: the call is abandoned
  Stopped,   ///< a stop was requested and the call did not return within the grace
};

struct CallResult {
  CallStatus status = CallStatus::Returned;
  int value = 0;      ///< what the task returned (Returned only)
  std::string error;  ///< the exception's message (Threw only)
};

/// The work of one call: runs on a call thread with the Context it must hand to user code.
using CallTask = std::function<int(Context&)>;

struct GuardShared;
struct CallThread;

class CallGuard {
 public:
  /// `limit` > 0: wall microseconds a call may take. `grace`: what a call gets once a stop was
  /// requested (the call running then, and each one after).
  CallGuard(RunContext& ctx, Micros limit, Micros grace);
  ~CallGuard();
  CallGuard(const CallGuard&) = delete;
  CallGuard& operator=(const CallGuard&) = delete;

  Micros limit() const { return limit_; }

  /// Runs `task` on the call thread and waits for it (at most the limit).
  CallResult call(CallTask task);
  /// After an overrun: keeps `what` alive for the rest of the process (never destroyed).
  static void keep(std::shared_ptr<void> what);
  /// Shortens waits to the grace from now on. Any thread.
  void interrupt();
  /// Abandoned calls of this guard that have not returned yet. Any thread.
  std::uint64_t running() const;

 private:
  RunContext& ctx_;
  Micros limit_;
  Micros grace_;
  std::shared_ptr<GuardShared> shared_;
  std::shared_ptr<CallThread> thread_;  ///< the current call thread (idle between calls)
};

}  // namespace manobra::mission::detail
