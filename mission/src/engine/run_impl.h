// MissionRun's implementation: runtime state indexed like the model (each maneuver, action and
// transition of the model is active at most once at a time, so its state lives in a flat array).
#pragma once

#include <atomic>
#include <memory>
#include <mutex>
#include <optional>
#include <stop_token>
#include <string>
#include <vector>

#include "guard.h"
#include "jobs.h"
#include "manobra/mission/engine.h"

namespace manobra::mission {

namespace detail {

/// The message of the exception being handled (call inside a catch block).
std::string current_exception_message();

class Engine;

constexpr Index kTopList = kNone - 1;   ///< check result: a top-level list changed
constexpr Index kAbortAll = kNone - 2;  ///< check result: the mission aborted
constexpr Micros kNoStall = -1;

/// The one Context of a run; the engine points it at the caller before each call.
class RunContext final : public Context {
 public:
  explicit RunContext(Engine& run) : run_(run) {}
  void at_action(Index maneuver, Index action) {
    maneuver_ = maneuver;
    action_ = action;
    transition_ = kNone;
  }
  void at_transition(Index maneuver, Index transition) {
    maneuver_ = maneuver;
    action_ = kNone;
    transition_ = transition;
  }
  Index maneuver() const { return maneuver_; }
  Index action() const { return action_; }
  Index transition() const { return transition_; }
  /// The run's service of that name (for the Context of guarded calls).
  void* find_service(std::string_view name) const { return service_by_name(name); }
  /// Why the current action's or transition's parameters cannot be used (a `$var` outside its
  /// parameter's range, or not finite), or nullopt when they can.
  std::optional<std::string> refused_param() const;

  Micros now() const override;
  Micros time_in_maneuver() const override;
  Micros step_period() const override;
  std::uint64_t seed() const override;
  std::string_view maneuver_path() const override;
  bool has_param(std::string_view name) const override;
  std::optional<std::string> param_text(std::string_view name) const override;
  std::optional<double> param_number(std::string_view name) const override;
  std::optional<Scalar> variable(std::string_view name) const override;
  std::optional<VarType> variable_type(std::string_view name) const override;
  SetStatus set_variable(std::string_view name, const Scalar& value) override;
  std::optional<ActionStatus> action_status(std::string_view action) const override;
  bool all_actions_finished() const override;
  bool any_action_failed() const override;
  bool sub_maneuvers_ended() const override;
  void note(std::string_view event, std::string_view message) override;
  void emit(std::string_view event, std::string_view message,
            std::vector<EventField> fields) override;
  std::shared_ptr<Job> submit(std::function<void()> work, Micros cost_hint) override;
  std::shared_ptr<Job> submit_stoppable(std::function<void(std::stop_token)> work,
                                        Micros cost_hint) override;

 protected:
  void* service_by_name(std::string_view name) const override;

 private:
  const ParamBinding* binding(std::string_view name) const;
  Engine& run_;
  Index maneuver_ = kNone;
  Index action_ = kNone;
  Index transition_ = kNone;
};

struct ManState {
  Micros entered_at = 0;
  bool active = false;
  bool visited = false;
};

struct ActState {
  std::unique_ptr<Action> obj;
  ActionStatus status = ActionStatus::Running;
  bool running = false;
  bool sub_ended = false;
  Index active_sub = kNone;  ///< the active maneuver of its sub-maneuver list
  std::vector<std::shared_ptr<JobImpl>> jobs;
};

struct TrState {
  std::unique_ptr<Condition> obj;
  Micros next_due = 0;
};

class Engine {
 public:
  Engine(const MissionModel& model, RunOptions options);
  ~Engine();

  void start();
  StepStatus step_once();
  void finish(RunOutcome outcome, std::string message);

  // Used by RunContext.
  const MissionModel& model() const { return m_; }
  const RunOptions& options() const { return opt_; }
  Micros now() const { return now_; }
  Micros entered_at(Index maneuver) const { return man_[maneuver].entered_at; }
  const ActState& action_state(Index a) const { return act_[a]; }
  const Scalar& value(Index variable) const { return vars_[variable]; }
  std::optional<Index> find_variable(std::string_view name) const;
  SetStatus set_variable(std::string_view name, const Scalar& value);
  void note(std::string_view event, std::string_view message, std::vector<EventField> fields);
  std::shared_ptr<Job> submit(std::function<void(std::stop_token)> work, Micros cost_hint);

  // Used by MissionRun.
  void add_sink(EventSink& sink) { sinks_.push_back(&sink); }
  /// Ends the run as aborted at its next instant; any thread.
  void request_stop();
  /// Ends the run as `outcome` at its next instant; any thread; the first request wins.
  void request_end(RunOutcome outcome, std::string message);
  bool finished() const { return finished_; }
  const RunResult& result() const { return result_; }
  CallGuard* guard() const { return guard_.get(); }

 private:
  Event event(std::string_view kind, Index maneuver) const;
  void emit(Event&& e);
  void error(Index maneuver, std::string message);

  void enter(Index maneuver);
  void leave(Index maneuver);
  void start_action(Index maneuver, Index action);
  void end_action(Index action, ActionStatus status);
  void halt_action(Index action);
  // Instantiated for runs with a call limit (kGuarded) and without: the check is made once per
  // instant, the unguarded loops are the direct calls alone.
  template <bool kGuarded>
  void step_maneuver(Index maneuver);
  template <bool kGuarded>
  Index check_maneuver(Index maneuver, bool is_step);
  template <bool kGuarded>
  bool test(Index transition);
  [[gnu::noinline]] void process_guarded_instant(bool is_step);  ///< steps, then due checks
  void execute(Index transition, bool test_result);
  Index fire(Index transition);
  void publish_jobs();
  void stop_jobs(ActState& a);
  Micros next_instant() const;
  /// Waits for mission time `t` through any pause (traced as `paused`, `resumed`): false when
  /// interrupted.
  bool wait_for(Micros t);
  /// Finishes the run as the first request_end asked.
  void finish_requested();
  /// Ends the run `failed` once nothing can fire any more (see stall_deadline_).
  void check_stall();

  // Guarded calls (calls.cpp): the same effects as the direct calls, through guard_.
  void create_condition(Index maneuver, Index transition);
  void guarded_start(Index maneuver, Index action);
  ActionStatus guarded_step(Index maneuver, Index action);
  void guarded_halt(Index maneuver, Index action);
  bool guarded_test(Index transition);
  void guarded_execute(Index transition);
  /// Reports an abandoned call of the caller ctx_ points at.
  void overrun(Index maneuver, std::string_view call, std::string_view what, std::string_view then,
               bool stopped);
  void abandon_action(Index action);

  // First, where they stood when MissionRun reached them directly.
  std::vector<EventSink*> sinks_;
  std::atomic<bool> stop_requested_{false};
  std::mutex end_mutex_;  ///< guards end_outcome_ and end_message_
  RunOutcome end_outcome_ = RunOutcome::Aborted;
  std::string end_message_;
  std::stop_source jobs_stop_;  ///< every job follows it (request_end stops them at once)
  RunResult result_;
  bool started_ = false;
  bool finished_ = false;

  const MissionModel& m_;
  RunOptions opt_;
  SimulatedClock own_clock_;
  Clock* clock_ = nullptr;
  std::unique_ptr<WorkerPool> own_pool_;
  RunContext ctx_;

  std::vector<ManState> man_;
  std::vector<ActState> act_;
  std::vector<TrState> tr_;
  std::vector<Index> seq_active_;  ///< active top-level maneuver per sequence, kNone once ended
  std::vector<Scalar> vars_;
  std::vector<std::shared_ptr<JobImpl>> pending_;

  Micros now_ = 0;
  Micros min_due_ = 0;  ///< earliest due time of a timed transition (may be stale-early)
  std::int64_t running_actions_ = 0;
  std::int64_t active_transitions_ = 0;
  /// Active transitions that watch more than their maneuver's actions (time, variables, world).
  std::int64_t active_open_transitions_ = 0;
  /// While no action runs and only transitions watching ended actions are left: the instant by
  /// which each has been checked again (nothing can fire after it); kNoStall otherwise.
  Micros stall_deadline_ = kNoStall;

  // Last, away from the state the instants use, and destroyed first (before ctx_).
  std::unique_ptr<CallGuard> guard_;  ///< set when calls have a limit
  std::vector<char> exec_abandoned_;  ///< with guard_: per transition, its execute overran
  /// Links RunOptions::stop to request_stop(); destroyed before anything it reaches.
  struct OutsideStop {
    Engine* engine;
    void operator()() const { engine->request_stop(); }
  };
  std::optional<std::stop_callback<OutsideStop>> outside_stop_;
};

}  // namespace detail
}  // namespace manobra::mission
