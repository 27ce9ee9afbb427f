// Guarded calls into actions and transitions: each runs through the CallGuard, and one that
// overruns is reported and abandoned (its object kept alive, never called again).
#include <fmt/format.h>

#include <stdexcept>
#include <utility>

#include "run_impl.h"

namespace manobra::mission::detail {

namespace {

std::string seconds_text(Micros t) {
  return format_seconds(t) + " s";
}

}  // namespace

void Engine::overrun(Index mi, std::string_view call, std::string_view what, std::string_view then,
                     bool stopped) {
  ++result_.errors;
  ++result_.overruns;
  if (sinks_.empty()) return;
  auto e = event("call_overrun", mi);
  if (ctx_.action() != kNone) e.action = m_.actions[ctx_.action()].name;
  if (ctx_.transition() != kNone) e.transition = m_.transitions[ctx_.transition()].name;
  const Micros limit = guard_->limit();
  if (stopped)
    e.message = fmt::format("{} had not returned {} after the stop request: abandoned; {}", what,
                            seconds_text(std::min(limit, kStopGrace)), then);
  else
    e.message = fmt::format("{} has not returned after {} (the call limit): abandoned; {}", what,
                            seconds_text(limit), then);
  e.fields.push_back({"call", std::string(call)});
  e.fields.push_back({"limit", static_cast<double>(limit) / kMicrosPerSecond});
  emit(std::move(e));
}

void Engine::abandon_action(Index ai) {
  auto& as = act_[ai];
  if (as.obj) CallGuard::keep(std::shared_ptr<Action>(std::move(as.obj)));
  // The factory's copy keeps the plugin library that holds the object's code loaded.
  CallGuard::keep(std::make_shared<ActionFactory>(m_.factory_of(m_.actions[ai])));
}

void Engine::create_condition(Index mi, Index ti) {
  const auto& tn = m_.transitions[ti];
  auto& ts = tr_[ti];
  auto made = std::make_shared<std::unique_ptr<Condition>>();
  const CallResult r = guard_->call([made, make = m_.factory_of(tn)](Context&) {
    if (make) *made = make();
    return 0;
  });
  const std::string who = "transition " + std::string(tn.name);
  switch (r.status) {
    case CallStatus::Returned:
      ts.obj = std::move(*made);
      if (!ts.obj) error(mi, who + ": its factory made no test; it counts as false");
      return;
    case CallStatus::Threw:
      ts.obj.reset();
      error(mi, who + " could not be created: " + r.error);
      return;
    case CallStatus::Overran:
    case CallStatus::Stopped:
      ts.obj.reset();
      overrun(mi, "factory", "the factory of " + who, "the transition counts as false",
              r.status == CallStatus::Stopped);
      return;
  }
}

void Engine::guarded_start(Index mi, Index ai) {
  const auto& an = m_.actions[ai];
  auto& as = act_[ai];
  auto made = std::make_shared<std::unique_ptr<Action>>();
  const CallResult r = guard_->call([made, make = m_.factory_of(an)](Context& ctx) {
    *made = make ? make() : nullptr;
    if (!*made) throw std::runtime_error("its factory made no action");
    (*made)->start(ctx);
    return 0;
  });
  const std::string who = "action " + std::string(an.name);
  ctx_.at_action(mi, ai);
  switch (r.status) {
    case CallStatus::Returned:
      as.obj = std::move(*made);
      return;
    case CallStatus::Threw:
      error(mi, who + " failed to start: " + r.error);
      break;
    case CallStatus::Overran:
    case CallStatus::Stopped:
      // `made` stays with the abandoned call: the object is kept as long as its thread runs.
      CallGuard::keep(made);
      overrun(mi, "start", "start of " + who, "the action fails and is never called again",
              r.status == CallStatus::Stopped);
      abandon_action(ai);
      break;
  }
  end_action(ai, ActionStatus::Failed);
}

ActionStatus Engine::guarded_step(Index mi, Index ai) {
  Action* obj = act_[ai].obj.get();
  const CallResult r =
      guard_->call([obj](Context& ctx) { return static_cast<int>(obj->step(ctx)); });
  const std::string who = "action " + std::string(m_.actions[ai].name);
  switch (r.status) {
    case CallStatus::Returned:
      return static_cast<ActionStatus>(r.value);
    case CallStatus::Threw:
      error(mi, who + " threw: " + r.error);
      return ActionStatus::Failed;
    case CallStatus::Overran:
    case CallStatus::Stopped:
      overrun(mi, "step", "step of " + who, "the action fails and is never called again",
              r.status == CallStatus::Stopped);
      abandon_action(ai);
      return ActionStatus::Failed;
  }
  return ActionStatus::Failed;
}

void Engine::guarded_halt(Index mi, Index ai) {
  Action* obj = act_[ai].obj.get();
  if (!obj) return;
  const CallResult r = guard_->call([obj](Context& ctx) {
    obj->halt(ctx);
    return 0;
  });
  const std::string who = "action " + std::string(m_.actions[ai].name);
  switch (r.status) {
    case CallStatus::Returned:
      return;
    case CallStatus::Threw:
      error(mi, who + " threw while halted: " + r.error);
      return;
    case CallStatus::Overran:
    case CallStatus::Stopped:
      overrun(mi, "halt", "halt of " + who, "the action is halted and never called again",
              r.status == CallStatus::Stopped);
      abandon_action(ai);
      return;
  }
}

bool Engine::guarded_test(Index ti) {
  auto& ts = tr_[ti];
  Condition* obj = ts.obj.get();
  const CallResult r = guard_->call([obj](Context& ctx) { return obj->test(ctx) ? 1 : 0; });
  const std::string who = "transition " + std::string(m_.transitions[ti].name);
  switch (r.status) {
    case CallStatus::Returned:
      return r.value != 0;
    case CallStatus::Threw:
      error(ctx_.maneuver(), who + " threw (counts as false): " + r.error);
      return false;
    case CallStatus::Overran:
    case CallStatus::Stopped:
      overrun(ctx_.maneuver(), "test", "test of " + who,
              "it counts as false and is not tested again until its maneuver is entered again",
              r.status == CallStatus::Stopped);
      CallGuard::keep(std::shared_ptr<Condition>(std::move(ts.obj)));
      CallGuard::keep(std::make_shared<ConditionFactory>(m_.factory_of(m_.transitions[ti])));
      return false;
  }
  return false;
}

void Engine::guarded_execute(Index ti) {
  const auto& tn = m_.transitions[ti];
  // A copy: the abandoned call may outlive the model.
  const CallResult r = guard_->call([fn = m_.execute_of(tn)](Context& ctx) {
    fn(ctx);
    return 0;
  });
  ctx_.at_transition(tn.maneuver, ti);
  const std::string who = "transition " + std::string(tn.name);
  switch (r.status) {
    case CallStatus::Returned:
      return;
    case CallStatus::Threw:
      error(tn.maneuver, "execute function of " + std::string(tn.name) + " threw: " + r.error);
      return;
    case CallStatus::Overran:
    case CallStatus::Stopped:
      exec_abandoned_[ti] = 1;
      overrun(tn.maneuver, "execute", "the execute function of " + who,
              "it is not run again in this run", r.status == CallStatus::Stopped);
      return;
  }
}

}  // namespace manobra::mission::detail
