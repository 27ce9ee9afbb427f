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
// may be called from any thread. Several runs may exist at once; they share nothing but what is
// passed in (the model, a WorkerPool, Services), all of which must outlive the run.
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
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
  Completed,  ///< every sequence reached END
  Aborted,    ///< a transition jumped to ABORT, or request_stop()
  Timeout,    ///< the time limit came first
  Failed,     ///< the mission can make no more progress (no running action, no transition left)
};

std::string_view outcome_name(RunOutcome r);  ///< "completed", "aborted", "timeout", "failed"

struct RunOptions {
  Micros step = 10'000;                        ///< engine step (> 0)
  std::optional<Micros> until = std::nullopt;  ///< time limit; none: until the mission ends
  std::uint64_t seed = 0;                      ///< handed to actions through Context::seed()
  Clock* clock = nullptr;         ///< not owned; nullptr: a SimulatedClock owned by the run
  WorkerPool* workers = nullptr;  ///< not owned; nullptr: the run makes its own when first needed
  unsigned worker_threads = 2;    ///< size of the run's own pool
  const Services* services = nullptr;  ///< not owned; nullptr: none
};

struct RunResult {
  RunOutcome outcome = RunOutcome::Failed;
  Micros mission_time = 0;              ///< t of mission_end
  Micros wall_time = 0;                 ///< wall microseconds from start to end
  std::uint64_t instants = 0;           ///< engine wake-ups processed
  std::uint64_t action_steps = 0;       ///< Action::step calls
  std::uint64_t transition_checks = 0;  ///< Condition::test calls
  std::uint64_t errors = 0;             ///< error events
  std::vector<std::string> visited;     ///< maneuver paths in order of first entry
  std::string message;                  ///< why it ended, one line
};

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
  /// Ends the run as aborted at its next instant ("stop requested"). Any thread.
  void request_stop();
  /// The result so far (final once finished()).
  RunResult result() const;

  /// The current value of a mission variable (engine thread).
  std::optional<Scalar> variable(std::string_view name) const;

 private:
  std::unique_ptr<detail::Engine> impl_;
};

}  // namespace manobra::mission
