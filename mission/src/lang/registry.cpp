// Registries of actions and transitions, looked up by name or alias.
#include "manobra/mission/registry.h"

#include <algorithm>
#include <unordered_set>

namespace manobra::mission {
namespace {

template <class Entry>
bool answers_to(const Entry& e, std::string_view name) {
  return e.name == name || std::find(e.aliases.begin(), e.aliases.end(), name) != e.aliases.end();
}

template <class Entry>
bool name_taken(const std::vector<Entry>& entries, const Entry& added) {
  for (const auto& e : entries) {
    if (answers_to(e, added.name)) return true;
    for (const auto& alias : added.aliases)
      if (answers_to(e, alias)) return true;
  }
  return false;
}

bool valid_params(const std::vector<ParamSpec>& params) {
  std::unordered_set<std::string_view> seen;
  for (const auto& p : params) {
    if (p.name.empty() || !seen.insert(p.name).second) return false;
    if (p.type == ParamType::Choice && p.choices.empty()) return false;
    if (p.min && p.max && *p.min > *p.max) return false;
  }
  return true;
}

template <class Entry>
bool valid_names(const Entry& e) {
  if (e.name.empty()) return false;
  std::unordered_set<std::string_view> seen{e.name};
  for (const auto& alias : e.aliases)
    if (alias.empty() || !seen.insert(alias).second) return false;
  return true;
}

}  // namespace

std::string_view param_type_name(ParamType t) {
  switch (t) {
    case ParamType::Integer:
      return "integer";
    case ParamType::Number:
      return "number";
    case ParamType::Text:
      return "text";
    case ParamType::Bool:
      return "bool";
    case ParamType::VarName:
      return "variable";
    case ParamType::Choice:
      return "choice";
  }
  return "?";
}

RegisterStatus Registry::add_action(ActionEntry entry) {
  if (!valid_names(entry) || !valid_params(entry.params) || !entry.factory)
    return RegisterStatus::InvalidEntry;
  if (name_taken(actions_, entry)) return RegisterStatus::DuplicateName;
  actions_.push_back(std::move(entry));
  return RegisterStatus::Ok;
}

RegisterStatus Registry::add_transition(TransitionEntry entry) {
  if (!valid_names(entry) || !valid_params(entry.params) || !entry.factory)
    return RegisterStatus::InvalidEntry;
  // A default Execute mode of 1 or 2 needs the function it would run.
  if (entry.default_exec != ExecMode::Never && !entry.execute) return RegisterStatus::InvalidEntry;
  if (name_taken(transitions_, entry)) return RegisterStatus::DuplicateName;
  transitions_.push_back(std::move(entry));
  return RegisterStatus::Ok;
}

std::optional<ActionEntry> Registry::find_action(std::string_view name) const {
  for (const auto& e : actions_)
    if (answers_to(e, name)) return e;
  return std::nullopt;
}

std::optional<TransitionEntry> Registry::find_transition(std::string_view name) const {
  for (const auto& e : transitions_)
    if (answers_to(e, name)) return e;
  return std::nullopt;
}

}  // namespace manobra::mission
