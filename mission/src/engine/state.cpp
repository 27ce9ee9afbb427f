// MissionRun's state: construction, variables, events and notes, jobs, and the requests to stop
// or end a run. The lifecycle (entering and leaving maneuvers, stepping) is in run.cpp.
#include <algorithm>
#include <exception>
#include <utility>

#include "manobra/mission/limits.h"
#include "run_impl.h"

namespace manobra::mission {

using detail::ActState;

std::string detail::current_exception_message() {
  try {
    throw;
  } catch (const std::exception& e) {
    return e.what();
  } catch (...) {
    return "unknown exception";
  }
}

detail::Engine::Engine(const MissionModel& model, RunOptions options)
    : m_(model),
      opt_(std::move(options)),
      clock_(opt_.clock ? opt_.clock : &own_clock_),
      ctx_(*this),
      man_(model.maneuvers.size()),
      act_(model.actions.size()),
      tr_(model.transitions.size()),
      seq_active_(model.sequences.size(), kNone) {
  if (opt_.step <= 0) opt_.step = 10'000;
  vars_.reserve(model.variables.size());
  for (const auto& v : model.variables) vars_.push_back(v.initial);
  std::optional<Micros> limit = opt_.call_limit;
  if (!limit) {
    if (const auto var = find_variable("CALL_LIMIT")) {
      // The loader refuses any other value than 0 (none) or 1 µs to 10^9 s; a model built by
      // hand with one gets the bound nearest, never a guard silently switched off.
      const double seconds = to_double(vars_[*var]);
      limit =
          seconds == 0
              ? 0
              : limits::to_micros(std::clamp(seconds, limits::kMinSeconds, limits::kMaxSeconds));
    } else if (!clock_->simulated()) {
      limit = kDefaultCallLimit;
    }
  }
  if (limit && *limit > 0) {
    guard_ = std::make_unique<CallGuard>(ctx_, *limit, std::min(*limit, kStopGrace));
    exec_abandoned_.assign(model.transitions.size(), 0);
  }
  if (opt_.stop.stop_possible()) outside_stop_.emplace(opt_.stop, OutsideStop{this});
}

detail::Engine::~Engine() {
  for (auto& job : pending_) job->request_stop();
  // own_pool_ joins its threads when destroyed; jobs hold only what they captured.
}

std::optional<Index> detail::Engine::find_variable(std::string_view name) const {
  for (Index i = 0; i < m_.variables.size(); ++i)
    if (m_.variables[i].name == name) return i;
  return std::nullopt;
}

Event detail::Engine::event(std::string_view kind, Index maneuver) const {
  Event e;
  e.t = now_;
  e.event = std::string(kind);
  if (maneuver != kNone) {
    const auto& mm = m_.maneuvers[maneuver];
    if (mm.sequence < m_.sequences.size()) e.sequence = m_.sequences[mm.sequence].name;
    e.maneuver = mm.path;
  }
  return e;
}

void detail::Engine::emit(Event&& e) {
  if (e.event == "error") ++result_.errors;
  for (auto* sink : sinks_) sink->on_event(e);
}

void detail::Engine::error(Index maneuver, std::string message) {
  ++result_.errors;
  if (sinks_.empty()) return;
  auto e = event("error", maneuver);
  if (ctx_.action() != kNone) e.action = m_.actions[ctx_.action()].name;
  if (ctx_.transition() != kNone) e.transition = m_.transitions[ctx_.transition()].name;
  e.message = std::move(message);
  for (auto* sink : sinks_) sink->on_event(e);
}

void detail::Engine::note(std::string_view kind, std::string_view message,
                          std::vector<EventField> fields) {
  if (kind == "error") ++result_.errors;
  if (sinks_.empty()) return;
  auto e = event(kind, ctx_.maneuver());
  if (ctx_.action() != kNone) e.action = m_.actions[ctx_.action()].name;
  if (ctx_.transition() != kNone) e.transition = m_.transitions[ctx_.transition()].name;
  e.message = std::string(message);
  e.fields = std::move(fields);
  for (auto* sink : sinks_) sink->on_event(e);
}

SetStatus detail::Engine::set_variable(std::string_view name, const Scalar& value) {
  const auto index = find_variable(name);
  if (!index) return SetStatus::UnknownVariable;
  const auto& var = m_.variables[*index];
  const auto fitted = fit_to_type(var.type, value);
  if (!fitted) {
    ++result_.errors;
    if (!sinks_.empty()) {
      auto e = event("error", ctx_.maneuver());
      if (ctx_.action() != kNone) e.action = m_.actions[ctx_.action()].name;
      if (ctx_.transition() != kNone) e.transition = m_.transitions[ctx_.transition()].name;
      e.var = var.name;
      e.value = scalar_to_string(value);
      e.message = "<AV> " + scalar_to_string(value) + " is out of the range of " + var.name + " (" +
                  std::string(var_type_name(var.type)) + "); the variable keeps " +
                  format_value(var.type, vars_[*index]);
      for (auto* sink : sinks_) sink->on_event(e);
    }
    return SetStatus::OutOfRange;
  }
  vars_[*index] = *fitted;
  if (!sinks_.empty()) {
    auto e = event("var_set", ctx_.maneuver());
    if (ctx_.action() != kNone) e.action = m_.actions[ctx_.action()].name;
    if (ctx_.transition() != kNone) e.transition = m_.transitions[ctx_.transition()].name;
    e.var = var.name;
    e.value = format_value(var.type, *fitted);
    for (auto* sink : sinks_) sink->on_event(e);
  }
  return SetStatus::Ok;
}

std::shared_ptr<Job> detail::Engine::submit(std::function<void(std::stop_token)> work,
                                            Micros cost_hint) {
  const Micros step = opt_.step;
  const Micros ready_at = now_ + std::max<Micros>(cost_hint, 1);
  const Micros visible_at = (ready_at + step - 1) / step * step;
  auto job = std::make_shared<detail::JobImpl>(visible_at);
  job->follow(jobs_stop_.get_token());
  WorkerPool* pool = opt_.workers;
  if (!pool) {
    if (!own_pool_) own_pool_ = std::make_unique<WorkerPool>(std::max(1u, opt_.worker_threads));
    pool = own_pool_.get();
  }
  WorkerPool::Task task;
  task.run = [job, work = std::move(work)] {
    try {
      work(job->token());
      job->finish(false, {});
    } catch (...) {
      job->finish(true, current_exception_message());
    }
  };
  task.on_drop = [job] { job->finish(true, "the worker pool shut down before the job ran"); };
  pool->post(std::move(task));
  pending_.push_back(job);
  if (ctx_.action() != kNone) act_[ctx_.action()].jobs.push_back(job);
  return job;
}

void detail::Engine::publish_jobs() {
  if (pending_.empty()) return;
  const bool simulated = clock_->simulated();
  std::erase_if(pending_, [&](const std::shared_ptr<detail::JobImpl>& job) {
    if (simulated) return job->visible_at() <= now_ && job->publish(true);
    return job->publish(false);
  });
}

void detail::Engine::stop_jobs(ActState& a) {
  for (auto& job : a.jobs) job->request_stop();
  a.jobs.clear();
}

void detail::Engine::request_stop() {
  request_end(RunOutcome::Aborted, "stop requested");
}

void detail::Engine::request_end(RunOutcome outcome, std::string message) {
  {
    std::lock_guard lock(end_mutex_);
    if (stop_requested_.load()) return;
    end_outcome_ = outcome;
    end_message_ = std::move(message);
    stop_requested_.store(true);
  }
  jobs_stop_.request_stop();
  if (opt_.clock) opt_.clock->interrupt();
  if (guard_) guard_->interrupt();
}

void detail::Engine::finish_requested() {
  RunOutcome outcome;
  std::string message;
  {
    std::lock_guard lock(end_mutex_);
    outcome = end_outcome_;
    message = end_message_;
  }
  finish(outcome, std::move(message));
}

}  // namespace manobra::mission
