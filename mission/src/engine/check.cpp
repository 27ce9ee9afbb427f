// MissionRun: checking transitions, Execute functions, firing jumps; the public MissionRun API.
#include <exception>
#include <string>

#include "run_impl.h"

namespace manobra::mission {

template <bool kGuarded>
bool detail::Engine::test(Index ti) {
  auto& ts = tr_[ti];
  ++result_.transition_checks;
  if (!ts.obj) return false;
  if constexpr (kGuarded) return guarded_test(ti);
  try {
    return ts.obj->test(ctx_);
  } catch (...) {
    error(ctx_.maneuver(), "transition " + std::string(m_.transitions[ti].name) +
                               " threw (counts as false): " + detail::current_exception_message());
    return false;
  }
}

void detail::Engine::execute(Index ti, bool test_result) {
  const auto& tn = m_.transitions[ti];
  const bool run = (tn.exec == ExecMode::WhenTrue && test_result) ||
                   (tn.exec == ExecMode::WhenFalse && !test_result);
  const ExecuteFunction& fn = m_.execute_of(tn);
  if (!run || !fn || (guard_ && exec_abandoned_[ti])) return;
  if (!sinks_.empty()) {
    auto e = event("exec", tn.maneuver);
    e.transition = tn.name;
    e.status = test_result ? "true" : "false";
    emit(std::move(e));
  }
  if (guard_) return guarded_execute(ti);
  try {
    fn(ctx_);
  } catch (...) {
    ctx_.at_transition(tn.maneuver, ti);
    error(tn.maneuver, "execute function of " + std::string(tn.name) +
                           " threw: " + detail::current_exception_message());
  }
}

template <bool kGuarded>
Index detail::Engine::check_maneuver(Index mi, bool is_step) {
  const auto& mm = m_.maneuvers[mi];
  for (Index ti : m_.transitions_of(mm)) {
    const auto& tn = m_.transitions[ti];
    bool due = is_step;
    if (tn.period) {
      auto& next_due = tr_[ti].next_due;
      due = next_due <= now_;
      if (due)
        while (next_due <= now_) next_due += *tn.period;
      if (next_due < min_due_) min_due_ = next_due;
    }
    if (!due) continue;
    ctx_.at_transition(mi, ti);
    const bool ok = test<kGuarded>(ti);
    if (tn.exec != ExecMode::Never) execute(ti, ok);
    if (ok && tn.jump.kind != Jump::Kind::None) return fire(ti);
  }
  for (Index ai : m_.actions_of(mm)) {
    const Index sub = act_[ai].active_sub;
    if (sub == kNone) continue;
    const Index changed = check_maneuver<kGuarded>(sub, is_step);
    if (changed == kNone || changed == ai) continue;
    return changed;
  }
  return kNone;
}

template Index detail::Engine::check_maneuver<true>(Index, bool);
template Index detail::Engine::check_maneuver<false>(Index, bool);

Index detail::Engine::fire(Index ti) {
  const auto& tn = m_.transitions[ti];
  const Index from = tn.maneuver;
  const auto& fm = m_.maneuvers[from];
  if (!sinks_.empty()) {
    auto e = event("transition", from);
    e.transition = tn.name;
    switch (tn.jump.kind) {
      case Jump::Kind::Maneuver:
        e.target = m_.maneuvers[tn.jump.maneuver].path;
        break;
      case Jump::Kind::End:
        e.target = "END";
        break;
      default:
        e.target = "ABORT";
        break;
    }
    emit(std::move(e));
  }
  if (tn.jump.kind == Jump::Kind::Abort) {
    finish(RunOutcome::Aborted, "ABORT by " + std::string(tn.name) + " in " + std::string(fm.path));
    return detail::kAbortAll;
  }
  // The list the jump acts on: the target's (same or enclosing list), or this one for END.
  const Index list = tn.jump.kind == Jump::Kind::Maneuver
                         ? m_.maneuvers[tn.jump.maneuver].parent_action
                         : fm.parent_action;
  const Index seq = fm.sequence;
  Index& active = list == kNone ? seq_active_[seq] : act_[list].active_sub;
  const Index left = active;
  active = kNone;
  if (left != kNone) leave(left);
  if (tn.jump.kind == Jump::Kind::Maneuver) {
    active = tn.jump.maneuver;
    enter(active);
  } else if (list != kNone) {
    act_[list].sub_ended = true;
    end_action(list, ActionStatus::Succeeded);
  }
  return list == kNone ? detail::kTopList : list;
}

MissionRun::MissionRun(const MissionModel& model, RunOptions options)
    : impl_(std::make_unique<detail::Engine>(model, std::move(options))) {}

MissionRun::~MissionRun() = default;

void MissionRun::add_sink(EventSink& sink) {
  impl_->add_sink(sink);
}

RunResult MissionRun::run() {
  start();
  while (step_once() == StepStatus::Running) {
  }
  return result();
}

void MissionRun::start() {
  impl_->start();
}
StepStatus MissionRun::step_once() {
  return impl_->step_once();
}
bool MissionRun::finished() const {
  return impl_->finished();
}
Micros MissionRun::now() const {
  return impl_->now();
}

void MissionRun::request_stop() {
  impl_->request_stop();
}

void MissionRun::request_end(RunOutcome outcome, std::string message) {
  impl_->request_end(outcome, std::move(message));
}

std::uint64_t MissionRun::calls_still_running() const {
  return impl_->guard() ? impl_->guard()->running() : 0;
}

RunResult MissionRun::result() const {
  return impl_->result();
}

std::optional<Scalar> MissionRun::variable(std::string_view name) const {
  const auto i = impl_->find_variable(name);
  if (!i) return std::nullopt;
  return impl_->value(*i);
}

}  // namespace manobra::mission
