// The Context a run hands to its actions and transitions.
#include <fmt/format.h>

#include <charconv>
#include <cmath>
#include <string>

#include "run_impl.h"

namespace manobra::mission::detail {

Micros RunContext::now() const {
  return run_.now();
}

Micros RunContext::time_in_maneuver() const {
  return maneuver_ == kNone ? 0 : run_.now() - run_.entered_at(maneuver_);
}

Micros RunContext::step_period() const {
  return run_.options().step;
}
std::uint64_t RunContext::seed() const {
  return run_.options().seed;
}

std::string_view RunContext::maneuver_path() const {
  return maneuver_ == kNone ? std::string_view() : run_.model().maneuvers[maneuver_].path;
}

const ParamBinding* RunContext::binding(std::string_view name) const {
  const auto& m = run_.model();
  std::span<const ParamBinding> params;
  if (action_ != kNone)
    params = m.params_of(m.actions[action_]);
  else if (transition_ != kNone)
    params = m.params_of(m.transitions[transition_]);
  for (const auto& p : params)
    if (p.name == name) return &p;
  return nullptr;
}

std::optional<std::string> RunContext::refused_param() const {
  const auto& m = run_.model();
  std::span<const ParamBinding> params;
  std::string_view owner;
  if (action_ != kNone) {
    params = m.params_of(m.actions[action_]);
    owner = m.actions[action_].name;
  } else if (transition_ != kNone) {
    params = m.params_of(m.transitions[transition_]);
    owner = m.transitions[transition_].name;
  }
  for (const auto& p : params) {
    if (p.range >= m.param_ranges.size() || p.variable >= m.variables.size()) continue;
    const ParamRange& r = m.param_ranges[p.range];
    const Scalar& value = run_.value(p.variable);
    const double v = to_double(value);
    if (v >= r.min && v <= r.max) continue;
    const std::string why = !std::isfinite(v) ? "is not a finite number"
                            : v < r.min       ? fmt::format("is below {}", r.min)
                                              : fmt::format("is above {}", r.max);
    return fmt::format("<AV> parameter {} of {}: ${} = {} {}", p.name, owner,
                       m.variables[p.variable].name,
                       format_value(m.variables[p.variable].type, value), why);
  }
  return std::nullopt;
}

bool RunContext::has_param(std::string_view name) const {
  return binding(name) != nullptr;
}

std::optional<std::string> RunContext::param_text(std::string_view name) const {
  const auto* b = binding(name);
  if (!b) return std::nullopt;
  if (b->variable != kNone && b->variable < run_.model().variables.size())
    return format_value(run_.model().variables[b->variable].type, run_.value(b->variable));
  return std::string(b->literal);
}

std::optional<double> RunContext::param_number(std::string_view name) const {
  const auto* b = binding(name);
  if (!b) return std::nullopt;
  if (b->variable != kNone && b->variable < run_.model().variables.size())
    return to_double(run_.value(b->variable));
  const std::string_view text = b->literal;
  double v = 0;
  const char* first = text.data();
  const char* last = first + text.size();
  if (first != last && *first == '+') ++first;
  const auto [ptr, ec] = std::from_chars(first, last, v);
  if (ec != std::errc() || ptr != last || !std::isfinite(v)) return std::nullopt;
  return v;
}

std::optional<Scalar> RunContext::variable(std::string_view name) const {
  const auto i = run_.find_variable(name);
  if (!i) return std::nullopt;
  return run_.value(*i);
}

std::optional<VarType> RunContext::variable_type(std::string_view name) const {
  const auto i = run_.find_variable(name);
  if (!i) return std::nullopt;
  return run_.model().variables[*i].type;
}

SetStatus RunContext::set_variable(std::string_view name, const Scalar& value) {
  return run_.set_variable(name, value);
}

std::optional<ActionStatus> RunContext::action_status(std::string_view action) const {
  if (maneuver_ == kNone) return std::nullopt;
  const auto& m = run_.model();
  for (Index ai : m.actions_of(m.maneuvers[maneuver_])) {
    const auto& an = m.actions[ai];
    if (an.name != action && an.written_as != action) continue;
    const auto& as = run_.action_state(ai);
    return as.running ? ActionStatus::Running : as.status;
  }
  return std::nullopt;
}

bool RunContext::all_actions_finished() const {
  if (maneuver_ == kNone) return true;
  for (Index ai : run_.model().actions_of(run_.model().maneuvers[maneuver_]))
    if (run_.action_state(ai).running) return false;
  return true;
}

bool RunContext::any_action_failed() const {
  if (maneuver_ == kNone) return false;
  for (Index ai : run_.model().actions_of(run_.model().maneuvers[maneuver_])) {
    const auto& as = run_.action_state(ai);
    if (!as.running && as.status == ActionStatus::Failed) return true;
  }
  return false;
}

bool RunContext::sub_maneuvers_ended() const {
  return action_ != kNone && run_.action_state(action_).sub_ended;
}

void RunContext::note(std::string_view event, std::string_view message) {
  run_.note(event, message, {});
}

void RunContext::emit(std::string_view event, std::string_view message,
                      std::vector<EventField> fields) {
  run_.note(event, message, std::move(fields));
}

std::shared_ptr<Job> RunContext::submit(std::function<void()> work, Micros cost_hint) {
  return run_.submit([w = std::move(work)](std::stop_token) { w(); }, cost_hint);
}

std::shared_ptr<Job> RunContext::submit_stoppable(std::function<void(std::stop_token)> work,
                                                  Micros cost_hint) {
  return run_.submit(std::move(work), cost_hint);
}

void* RunContext::service_by_name(std::string_view name) const {
  const auto* services = run_.options().services;
  return services ? services->find(name) : nullptr;
}

}  // namespace manobra::mission::detail
