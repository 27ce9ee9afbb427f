// The mission engine: runs an immutable MissionModel.
//
//   MissionRun run(model, {.step = 10'000, .until = 60 * kMicrosPerSecond});
//   JsonlSink file(out);
//   run.add_sink(file);
//   RunResult r = run.run();
//
// Semantics (docs/engine.md): instants are the multiples of `step` plus the due times of timed
// transitions. At an instant t on the step grid, running actions are stepped first (top-down, file
// order); then, at every instant, the transitions due at t are checked, maneuver by maneuver from
// the top, in file order. A maneuver entered at t is first stepped and checked after t.
//
// Thread-safety contract: one thread drives a MissionRun (run() or step_once()); request_stop()
// and calls_still_running() may be called from any thread. Several runs may exist at once; they
// share nothing but what is passed in (the model, a WorkerPool, Services), all of which must
// outlive the run.
//
// Calls that never return (docs/engine.md, "Calls that never return"): with a call limit, every
// call into an action or transition (factory, start, step, halt, test, execute function) runs on
// a call thread while the engine thread waits for it, at most the limit. One that overruns is
// reported (a `call_overrun` event, counted in errors and overruns), its action fails (a test
// counts as false and its transition is not tested again in this entry of its maneuver; an
// execute function is not run again in this run), and the call is abandoned: never waited for,
// never called again, its object never destroyed. The run goes on: due checks, other actions,
// jumps, the time limit and stop requests all work as before. Without a limit (the default in
// simulated time) calls run on the engine thread itself, as fast as before.
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <stop_token>
#include <string>
#include <vector>

#include "manobra/mission/behaviour.h"
#include "manobra/mission/clock.h"
#include "manobra/mission/model.h"
#include "manobra/mission/services.h"
#include "manobra/mission/trace.h"
#include "manobra/mission/workers.h"

namespace manobra::mission {

namespace detail {
class Engine;
}

enum class RunOutcome {
  Completed,              ///< every sequence reached END and no action failed on the way
  CompletedWithFailures,  ///< every sequence reached END, but some action failed on the way
  Aborted,                ///< a transition jumped to ABORT, or request_stop()
  Timeout,                ///< the time limit came first
  Failed,  ///< the mission can make no more progress (no running action, no transition left)
};

/// "completed", "completed with failures", "aborted", "timeout", "failed".
std::string_view outcome_name(RunOutcome r);

struct RunOptions {
  Micros step = 10'000;                        ///< engine step (> 0)
  std::optional<Micros> until = std::nullopt;  ///< time limit; none: until the mission ends
  std::uint64_t seed = 0;                      ///< handed to actions through Context::seed()
  Clock* clock = nullptr;         ///< not owned; nullptr: a SimulatedClock owned by the run
  WorkerPool* workers = nullptr;  ///< not owned; nullptr: the run makes its own when first needed
  unsigned worker_threads = 2;    ///< size of the run's own pool
  const Services* services = nullptr;  ///< not owned; nullptr: none
  /// Wall microseconds a call into an action or transition may take before it is abandoned.
  /// nullopt: the mission's CALL_LIMIT variable (seconds) if it has one, else
  /// kDefaultCallLimit with a real-time clock and no limit in simulated time. 0: no limit.
  std::optional<Micros> call_limit = std::nullopt;
  /// A stop from outside (a signal handler's watcher): when it is requested, as request_stop().
  /// The run's jobs (plans) see it at once through their stop tokens.
  std::stop_token stop = {};
};

/// The call limit of real-time runs that set none.
constexpr Micros kDefaultCallLimit = kMicrosPerSecond;
/// Once a stop is requested, a call gets at most this long (or its limit if shorter).
constexpr Micros kStopGrace = 500'000;

/// An action that ended failed (its action_end event).
struct FailedAction {
  Micros t = 0;          ///< when it failed
  std::string maneuver;  ///< its maneuver's path
  std::string action;    ///< its registry name
};

/// How many failed actions RunResult::failures (and mission_end's message) list.
constexpr std::size_t kListedFailures = 10;

struct RunResult {
  RunOutcome outcome = RunOutcome::Failed;
  Micros mission_time = 0;              ///< t of mission_end
  Micros wall_time = 0;                 ///< wall microseconds from start to end
  std::uint64_t instants = 0;           ///< engine wake-ups processed
  std::uint64_t action_steps = 0;       ///< Action::step calls
  std::uint64_t transition_checks = 0;  ///< Condition::test calls
  std::uint64_t errors = 0;             ///< error events (call_overrun events included)
  std::uint64_t overruns = 0;           ///< calls abandoned for taking longer than the limit
  std::vector<std::string> visited;     ///< maneuver paths in order of first entry
  std::uint64_t failed_actions = 0;     ///< actions that ended failed, in the whole run
  std::vector<FailedAction> failures;   ///< the first kListedFailures of them, in order
  std::string message;                  ///< why it ended, one line
};

/// The listed failures: "goto in approach at 12.5 s, set in pick at 30 s" (and "and N more").
std::string failures_text(const RunResult& r);

enum class StepStatus { Running, Finished };

class MissionRun {
 public:
  /// Validates nothing: the model comes from the loader (or is built with the same invariants).
  MissionRun(const MissionModel& model, RunOptions options = {});
  ~MissionRun();
  MissionRun(const MissionRun&) = delete;
  MissionRun& operator=(const MissionRun&) = delete;

  /// Not owned; must outlive the run. Add before start.
  void add_sink(EventSink& sink);

  /// Runs to the end and returns the result. Equivalent to start() then step_once() until Finished.
  RunResult run();

  /// Enters the first maneuver of every sequence at t = 0.
  void start();
  /// Waits (per the clock) for the next instant and processes it.
  StepStatus step_once();
  bool finished() const;
  /// Mission time of the last instant processed.
  Micros now() const;
  /// Ends the run as aborted at its next instant ("stop requested"). Any thread. Every job the
  /// run's actions submitted is told to stop at once (a plan ends within its next iteration).
  void request_stop();
  /// Ends the run at its next instant as `outcome` with `message` (an output that cannot be
  /// written, standard output closed). Any thread; the first request wins. A request made before
  /// start() ends the run right after mission_start, entering no maneuver.
  void request_end(RunOutcome outcome, std::string message);
  /// Abandoned calls (see call_limit) still running now. Any thread.
  std::uint64_t calls_still_running() const;
  /// The result so far (final once finished()).
  RunResult result() const;

  /// The current value of a mission variable (engine thread).
  std::optional<Scalar> variable(std::string_view name) const;

 private:
  std::unique_ptr<detail::Engine> impl_;
};

}  // namespace manobra::mission
