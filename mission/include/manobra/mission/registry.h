// Registries of actions and transitions: name (and aliases) -> builder plus parameter manifest.
// Objects passed in, never singletons. Lookups return copies; nothing points into a registry.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "manobra/mission/behaviour.h"

namespace manobra::mission {

enum class ParamType : std::uint8_t {
  Integer,  ///< whole number
  Number,   ///< decimal number
  Text,     ///< any string
  Bool,     ///< 0/1, true/false
  VarName,  ///< the name of a declared mission variable (no `$`)
  Choice,   ///< one of ParamSpec::choices
};

std::string_view param_type_name(ParamType t);

struct ParamSpec {
  std::string name;  ///< as written in the mission file, e.g. "DURATION"
  ParamType type = ParamType::Text;
  std::string unit;                          ///< "s", "m", "deg", … or empty
  std::optional<std::string> default_value;  ///< text form
  bool required = false;
  std::optional<double> min;  ///< inclusive, for Integer/Number
  std::optional<double> max;  ///< inclusive
  std::vector<std::string> choices;
  std::string description;
};

struct ActionEntry {
  std::string name;
  std::vector<std::string> aliases;
  std::string description;
  std::vector<ParamSpec> params;
  bool holds_sub_maneuvers = false;  ///< may have <MMAN> children
  ActionFactory factory;
};

struct TransitionEntry {
  std::string name;
  std::vector<std::string> aliases;
  std::string description;
  std::vector<ParamSpec> params;
  ExecMode default_exec = ExecMode::Never;
  ConditionFactory factory;
  ExecuteFunction execute;  ///< empty when the transition has no execute function
};

enum class RegisterStatus { Ok, DuplicateName, InvalidEntry };

class Registry {
 public:
  /// Refuses a name or alias already taken (by any action for actions; transitions likewise).
  RegisterStatus add_action(ActionEntry entry);
  RegisterStatus add_transition(TransitionEntry entry);

  /// By name or alias. A copy: the caller owns it.
  std::optional<ActionEntry> find_action(std::string_view name) const;
  std::optional<TransitionEntry> find_transition(std::string_view name) const;

  /// In registration order.
  const std::vector<ActionEntry>& actions() const { return actions_; }
  const std::vector<TransitionEntry>& transitions() const { return transitions_; }

 private:
  std::vector<ActionEntry> actions_;
  std::vector<TransitionEntry> transitions_;
};

/// mission/'s own built-ins: actions sub, wait, set; transitions done, failed, always, elapsed,
/// var.
void register_builtins(Registry& registry);

}  // namespace manobra::mission
