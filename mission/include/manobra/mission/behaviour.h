// What a registered action or transition does at run time, and what it may ask of the engine.
//
// Thread-safety contract: the engine calls start/step/halt/test/execute (and the factories) one
// at a time for a given mission run: on the engine thread, or, when the run has a call limit
// (RunOptions::call_limit), on a call thread while the engine thread waits for it. A call that
// outlasts the limit is abandoned: never called again, its object never destroyed, and the
// Context it holds refuses everything from then on (so keep no Context reference, and no pointer
// from Context::service, beyond the call). Work handed to Context::submit runs on a worker thread
// and must touch nothing but what it captured; its result is read back on the engine thread.
#pragma once

#include <array>
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <stop_token>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

#include "manobra/mission/value.h"

namespace manobra::mission {

/// Mission time in integer microseconds: schedules never drift.
using Micros = std::int64_t;
constexpr Micros kMicrosPerSecond = 1'000'000;

enum class ActionStatus { Running, Succeeded, Failed };

/// Outcome of a variable write.
enum class SetStatus { Ok, UnknownVariable, OutOfRange };

/// Points of a polyline (x, y, z), e.g. a planned path: written as a JSON array of [x, y, z].
using EventPoints = std::vector<std::array<double, 3>>;

/// An extra key of a trace event (e.g. a planner's path length). Written as a JSON scalar, or
/// points as an array of [x, y, z].
struct EventField {
  std::string key;
  std::variant<std::int64_t, double, bool, std::string, EventPoints> value;
};

enum class JobState { Pending, Done, Failed };

/// Handle to work running on the engine's worker pool. Read it on the engine thread only.
class Job {
 public:
  virtual ~Job() = default;
  /// True once the work has finished and its effects may be read on the engine thread.
  /// In simulated time this is decided by the virtual clock, so runs are deterministic: the
  /// result becomes visible at the first engine step at or after submit time + cost hint.
  virtual bool ready() const = 0;
  /// Pending until ready(); then Done, or Failed when the work threw.
  virtual JobState state() const = 0;
  /// The exception's message when Failed; empty otherwise.
  virtual std::string error() const = 0;
  /// Asks stoppable work to finish early (its std::stop_token reports it). Never blocks.
  virtual void request_stop() = 0;
};

/// What the engine offers to the actions and transitions of one mission run.
class Context {
 public:
  virtual ~Context() = default;

  virtual Micros now() const = 0;                      ///< mission time
  virtual Micros time_in_maneuver() const = 0;         ///< since the current maneuver was entered
  virtual Micros step_period() const = 0;              ///< the engine's step
  virtual std::uint64_t seed() const = 0;              ///< the run's seed (for deterministic RNGs)
  virtual std::string_view maneuver_path() const = 0;  ///< e.g. "survey/leg1"

  // Parameters of the calling action/transition, resolved now ($var reads the current value).
  virtual bool has_param(std::string_view name) const = 0;
  virtual std::optional<std::string> param_text(std::string_view name) const = 0;
  virtual std::optional<double> param_number(std::string_view name) const = 0;

  // Mission variables.
  virtual std::optional<Scalar> variable(std::string_view name) const = 0;
  /// The declared type of a mission variable (nullopt: no such variable).
  virtual std::optional<VarType> variable_type(std::string_view name) const = 0;
  virtual SetStatus set_variable(std::string_view name, const Scalar& value) = 0;

  // The maneuver the caller belongs to.
  /// Status of the named action of this maneuver (empty name: all actions done).
  virtual std::optional<ActionStatus> action_status(std::string_view action) const = 0;
  virtual bool all_actions_finished() const = 0;
  virtual bool any_action_failed() const = 0;
  /// For an action holding sub-maneuvers: the list has reached END.
  virtual bool sub_maneuvers_ended() const = 0;

  /// Adds an event with a message to the trace (sequence, maneuver, action/transition filled in).
  virtual void note(std::string_view event, std::string_view message) = 0;
  /// Same, with extra keys written after the standard ones.
  virtual void emit(std::string_view event, std::string_view message,
                    std::vector<EventField> fields) = 0;

  /// Runs heavy work on the worker pool; the engine keeps stepping and checking transitions.
  /// `cost_hint` is the virtual duration the job takes in simulated time. The work must touch
  /// only what it captured (own it through shared_ptr): it may outlive the action that submitted
  /// it, and is asked to stop (stoppable form) when its action is halted or the run ends.
  virtual std::shared_ptr<Job> submit(std::function<void()> work, Micros cost_hint) = 0;
  virtual std::shared_ptr<Job> submit_stoppable(std::function<void(std::stop_token)> work,
                                                Micros cost_hint) = 0;

  /// Run-scoped services set up by whoever binds the mission (e.g. planning's world binding).
  /// Returns nullptr when the service was not provided.
  template <class T>
  T* service() const {
    return static_cast<T*>(service_by_name(T::kServiceName));
  }

 protected:
  virtual void* service_by_name(std::string_view name) const = 0;
};

/// A running action. One object per action per entry of its maneuver.
class Action {
 public:
  virtual ~Action() = default;
  virtual void start(Context& ctx) = 0;
  virtual ActionStatus step(Context& ctx) = 0;
  virtual void halt(Context& ctx) = 0;
};

/// A transition's test. One object per transition per entry of its maneuver.
class Condition {
 public:
  virtual ~Condition() = default;
  virtual bool test(Context& ctx) = 0;
};

using ActionFactory = std::function<std::unique_ptr<Action>()>;
using ConditionFactory = std::function<std::unique_ptr<Condition>()>;
using ExecuteFunction = std::function<void(Context&)>;

/// The seed's Execute variable.
enum class ExecMode : std::uint8_t {
  Never = 0,     ///< execute nothing (default)
  WhenTrue = 1,  ///< run the function when the test returns true
  WhenFalse = 2  ///< run the function when the test returns false
};

}  // namespace manobra::mission
