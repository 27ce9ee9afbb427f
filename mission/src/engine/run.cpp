// MissionRun: lifecycle, entering and leaving maneuvers, stepping actions, finishing (its state,
// events and stop requests are in state.cpp).
#include <algorithm>
#include <exception>
#include <limits>
#include <utility>

#include "run_impl.h"

namespace manobra::mission {

using detail::ActState;

namespace {

constexpr Micros kNever = std::numeric_limits<Micros>::max();

/// The maneuver's transitions that watch more than its actions.
std::int64_t open_transitions(const MissionModel& m, const Maneuver& mm) {
  std::int64_t n = 0;
  for (Index ti : m.transitions_of(mm)) {
    const Index kind = m.transitions[ti].kind;
    n += kind < m.transition_kinds.size() && m.transition_kinds[kind].watches_actions_only ? 0 : 1;
  }
  return n;
}

std::string_view status_name(ActionStatus s) {
  switch (s) {
    case ActionStatus::Running:
      return "running";
    case ActionStatus::Succeeded:
      return "succeeded";
    case ActionStatus::Failed:
      return "failed";
  }
  return "failed";
}

}  // namespace

void detail::Engine::start() {
  if (started_) return;
  started_ = true;
  clock_->start();
  now_ = 0;
  min_due_ = kNever;
  if (!sinks_.empty()) {
    auto e = event("mission_start", kNone);
    e.message = m_.source;
    e.fields.push_back({"step", static_cast<double>(opt_.step) / kMicrosPerSecond});
    e.fields.push_back({"seed", static_cast<std::int64_t>(opt_.seed)});
    e.fields.push_back({"sequences", static_cast<std::int64_t>(m_.sequences.size())});
    emit(std::move(e));
  }
  if (stop_requested_.load()) {  // stopped before it started (while its world was loading)
    finish_requested();
    return;
  }
  for (Index s = 0; s < m_.sequences.size(); ++s) {
    const Index init = m_.sequences[s].init;
    if (init >= m_.maneuvers.size()) continue;
    seq_active_[s] = init;
    enter(init);
  }
  if (std::all_of(seq_active_.begin(), seq_active_.end(), [](Index i) { return i == kNone; }))
    finish(RunOutcome::Completed, "every sequence reached END");
}

void detail::Engine::enter(Index mi) {
  const auto& mm = m_.maneuvers[mi];
  auto& ms = man_[mi];
  ms.active = true;
  ms.entered_at = now_;
  if (!ms.visited) {
    ms.visited = true;
    result_.visited.emplace_back(mm.path);
  }
  if (!sinks_.empty()) emit(event("maneuver_enter", mi));
  for (Index ti : m_.transitions_of(mm)) {
    const auto& tn = m_.transitions[ti];
    auto& ts = tr_[ti];
    ctx_.at_transition(mi, ti);
    if (auto why = ctx_.refused_param()) {
      ts.obj.reset();
      error(mi, *why + "; the transition counts as false");
    } else if (guard_) {
      create_condition(mi, ti);
    } else {
      try {
        const ConditionFactory& make = m_.factory_of(tn);
        ts.obj = make ? make() : nullptr;
        if (!ts.obj)
          error(mi, "transition " + std::string(tn.name) +
                        ": its factory made no test; it counts as false");
      } catch (...) {
        ts.obj.reset();
        error(mi, "transition " + std::string(tn.name) +
                      " could not be created: " + current_exception_message());
      }
    }
    if (tn.period) {
      ts.next_due = now_ + *tn.period;
      min_due_ = std::min(min_due_, ts.next_due);
    }
  }
  active_transitions_ += static_cast<std::int64_t>(mm.transitions.size());
  active_open_transitions_ += open_transitions(m_, mm);
  stall_deadline_ = kNoStall;
  for (Index ai : m_.actions_of(mm)) start_action(mi, ai);
}

void detail::Engine::start_action(Index mi, Index ai) {
  const auto& an = m_.actions[ai];
  auto& as = act_[ai];
  as.status = ActionStatus::Running;
  as.running = true;
  as.sub_ended = false;
  as.active_sub = kNone;
  ++running_actions_;
  if (!sinks_.empty()) {
    auto e = event("action_start", mi);
    e.action = an.name;
    emit(std::move(e));
  }
  ctx_.at_action(mi, ai);
  if (auto why = ctx_.refused_param()) {
    error(mi, *why + "; the action fails");
    end_action(ai, ActionStatus::Failed);
    return;
  }
  if (guard_) {
    guarded_start(mi, ai);
    if (!as.running) return;
  } else {
    try {
      const ActionFactory& make = m_.factory_of(an);
      as.obj = make ? make() : nullptr;
      if (!as.obj) throw std::runtime_error("its factory made no action");
      as.obj->start(ctx_);
    } catch (...) {
      ctx_.at_action(mi, ai);
      error(mi,
            "action " + std::string(an.name) + " failed to start: " + current_exception_message());
      end_action(ai, ActionStatus::Failed);
      return;
    }
  }
  if (an.sub_maneuvers.empty()) {
    as.sub_ended = true;  // no list: nothing to wait for
    return;
  }
  const Index pos = an.init < an.sub_maneuvers.size() ? an.init : 0;
  as.active_sub = m_.sub_maneuvers_of(an)[pos];
  enter(as.active_sub);
}

void detail::Engine::end_action(Index ai, ActionStatus status) {
  auto& as = act_[ai];
  if (!as.running) return;
  if (as.active_sub != kNone) {
    const Index sub = as.active_sub;
    as.active_sub = kNone;
    leave(sub);
  }
  as.running = false;
  as.status = status;
  --running_actions_;
  stall_deadline_ = kNoStall;
  stop_jobs(as);
  if (status == ActionStatus::Failed) {
    ++result_.failed_actions;
    if (result_.failures.size() < kListedFailures)
      result_.failures.push_back({now_, std::string(m_.maneuvers[m_.actions[ai].maneuver].path),
                                  std::string(m_.actions[ai].name)});
  }
  if (!sinks_.empty()) {
    auto e = event("action_end", m_.actions[ai].maneuver);
    e.action = m_.actions[ai].name;
    e.status = std::string(status_name(status));
    emit(std::move(e));
  }
}

void detail::Engine::halt_action(Index ai) {
  auto& as = act_[ai];
  const Index mi = m_.actions[ai].maneuver;
  ctx_.at_action(mi, ai);
  if (guard_) {
    guarded_halt(mi, ai);
  } else {
    try {
      if (as.obj) as.obj->halt(ctx_);
    } catch (...) {
      error(mi, "action " + std::string(m_.actions[ai].name) +
                    " threw while halted: " + current_exception_message());
    }
  }
  as.running = false;
  --running_actions_;
  stop_jobs(as);
  if (!sinks_.empty()) {
    auto e = event("action_halt", mi);
    e.action = m_.actions[ai].name;
    emit(std::move(e));
  }
}

void detail::Engine::leave(Index mi) {
  const auto& mm = m_.maneuvers[mi];
  for (Index ai : m_.actions_of(mm)) {
    auto& as = act_[ai];
    if (as.active_sub != kNone) {
      const Index sub = as.active_sub;
      as.active_sub = kNone;
      leave(sub);
    }
  }
  for (Index ai : m_.actions_of(mm))
    if (act_[ai].running) halt_action(ai);
  if (!sinks_.empty()) emit(event("maneuver_exit", mi));
  man_[mi].active = false;
  active_transitions_ -= static_cast<std::int64_t>(mm.transitions.size());
  active_open_transitions_ -= open_transitions(m_, mm);
  for (Index ai : m_.actions_of(mm)) act_[ai].obj.reset();
  for (Index ti : m_.transitions_of(mm)) tr_[ti].obj.reset();
}

template <bool kGuarded>
void detail::Engine::step_maneuver(Index mi) {
  for (Index ai : m_.actions_of(m_.maneuvers[mi])) {
    auto& as = act_[ai];
    if (as.running) {
      ctx_.at_action(mi, ai);
      ActionStatus st;
      ++result_.action_steps;
      if constexpr (kGuarded) {
        st = guarded_step(mi, ai);
      } else {
        try {
          st = as.obj->step(ctx_);
        } catch (...) {
          error(mi, "action " + std::string(m_.actions[ai].name) +
                        " threw: " + current_exception_message());
          st = ActionStatus::Failed;
        }
      }
      if (st != ActionStatus::Running) end_action(ai, st);
    }
    if (as.active_sub != kNone) step_maneuver<kGuarded>(as.active_sub);
  }
}

void detail::Engine::process_guarded_instant(bool is_step) {
  if (is_step)
    for (Index s = 0; s < seq_active_.size(); ++s)
      if (seq_active_[s] != kNone) step_maneuver<true>(seq_active_[s]);
  min_due_ = kNever;
  for (Index s = 0; s < seq_active_.size() && !finished_; ++s)
    if (seq_active_[s] != kNone) check_maneuver<true>(seq_active_[s], is_step);
}

Micros detail::Engine::next_instant() const {
  const Micros grid = (now_ / opt_.step + 1) * opt_.step;
  return std::min(grid, min_due_);
}

bool detail::Engine::wait_for(Micros t) {
  while (!clock_->wait_until(t)) {
    if (stop_requested_.load() || !clock_->paused()) return false;
    if (!sinks_.empty()) emit(event("paused", kNone));
    if (!clock_->wait_while_paused()) return false;  // stopped while paused: mission_end follows
    if (!sinks_.empty()) emit(event("resumed", kNone));
  }
  return true;
}

StepStatus detail::Engine::step_once() {
  if (!started_) start();
  if (finished_) return StepStatus::Finished;
  const Micros next = next_instant();
  if (opt_.until && next > *opt_.until) {
    if (wait_for(*opt_.until)) {
      now_ = std::max(now_, *opt_.until);
      finish(RunOutcome::Timeout, "the time limit came first");
      return StepStatus::Finished;
    }
  }
  if (!wait_for(next) || stop_requested_.load()) {
    if (stop_requested_.load())
      finish_requested();
    else
      finish(RunOutcome::Aborted, "stop requested");
    return StepStatus::Finished;
  }
  now_ = next;
  ++result_.instants;
  publish_jobs();
  if (stop_requested_.load()) [[unlikely]] {  // it came while a job was waited for
    finish_requested();
    return StepStatus::Finished;
  }
  const bool is_step = now_ % opt_.step == 0;
  if (guard_) [[unlikely]] {
    process_guarded_instant(is_step);
  } else {
    if (is_step)
      for (Index s = 0; s < seq_active_.size(); ++s)
        if (seq_active_[s] != kNone) step_maneuver<false>(seq_active_[s]);
    min_due_ = kNever;
    for (Index s = 0; s < seq_active_.size() && !finished_; ++s)
      if (seq_active_[s] != kNone) check_maneuver<false>(seq_active_[s], is_step);
  }
  if (finished_) return StepStatus::Finished;
  if (std::all_of(seq_active_.begin(), seq_active_.end(), [](Index i) { return i == kNone; })) {
    finish(RunOutcome::Completed, "every sequence reached END");
  } else if (running_actions_ == 0 && active_transitions_ == 0) {
    finish(RunOutcome::Failed, "no action is running and no transition can leave the maneuvers");
  } else if (running_actions_ == 0 && active_open_transitions_ == 0) {
    check_stall();
  }
  return finished_ ? StepStatus::Finished : StepStatus::Running;
}

void detail::Engine::check_stall() {
  if (stall_deadline_ == kNoStall) {
    // Every transition left is checked once more: untimed ones at the next step, timed ones at
    // their next due time. Nothing they watch changes until then, so if none fires, none will.
    stall_deadline_ = (now_ / opt_.step + 1) * opt_.step;
    for (Index ti = 0; ti < m_.transitions.size(); ++ti)
      if (m_.transitions[ti].period && man_[m_.transitions[ti].maneuver].active)
        stall_deadline_ = std::max(stall_deadline_, tr_[ti].next_due);
  } else if (now_ >= stall_deadline_) {
    finish(RunOutcome::Failed,
           "no action is running and the transitions left watch only actions that have ended");
  }
}

void detail::Engine::finish(RunOutcome outcome, std::string message) {
  if (finished_) return;
  for (Index s = 0; s < seq_active_.size(); ++s) {
    if (seq_active_[s] == kNone) continue;
    const Index top = seq_active_[s];
    seq_active_[s] = kNone;
    leave(top);
  }
  for (auto& job : pending_) job->request_stop();
  // END reached is success only when nothing failed on the way; what failed is listed.
  if (result_.failed_actions > 0) {
    if (outcome == RunOutcome::Completed) outcome = RunOutcome::CompletedWithFailures;
    message += "; " + std::to_string(result_.failed_actions) +
               (result_.failed_actions == 1 ? " action failed: " : " actions failed: ") +
               failures_text(result_);
  }
  finished_ = true;
  result_.outcome = outcome;
  result_.mission_time = now_;
  result_.wall_time = clock_->elapsed_wall();
  result_.message = message;
  if (!sinks_.empty()) {
    auto e = event("mission_end", kNone);
    e.result = std::string(outcome_name(outcome));
    e.message = std::move(message);
    if (result_.failed_actions > 0)
      e.fields.push_back({"failed_actions", static_cast<std::int64_t>(result_.failed_actions)});
    emit(std::move(e));
  }
}

}  // namespace manobra::mission
