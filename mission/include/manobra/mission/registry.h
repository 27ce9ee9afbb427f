// Registries of actions and transitions: name (and aliases) -> builder plus parameter manifest.
// Objects passed in, never singletons. Lookups return copies; nothing points into a registry.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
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
  /// A Number written as a literal must fit the type of the variable that the VarName parameter
  /// of this name names (set's VAL and VAR): refused at load as the declaration would be.
  std::string fits_variable_of;
};

/// Builds a ParamSpec step by step and converts to one where a ParamSpec is wanted:
///   e.params = {param::number("DURATION", "s", std::nullopt, "how long", 0.0).required(),
///               param::boolean("REPLAN", false, "replan when blocked")};
/// Each step returns a modified copy, so a builder may be kept and reused.
class ParamBuilder {
 public:
  explicit ParamBuilder(ParamSpec spec) : spec_(std::move(spec)) {}
  /// The mission file must give it.
  ParamBuilder required() const;
  /// The default in its text form, exactly as `list-actions` shows it and the model keeps it.
  ParamBuilder with_default(std::string text) const;
  ParamBuilder with_range(std::optional<double> min, std::optional<double> max) const;
  /// A literal must fit the type of the variable named by the VarName parameter `var_param`.
  ParamBuilder fits_variable_of(std::string var_param) const;

  const ParamSpec& spec() const { return spec_; }
  operator ParamSpec() const& { return spec_; }         // NOLINT(google-explicit-constructor)
  operator ParamSpec() && { return std::move(spec_); }  // NOLINT(google-explicit-constructor)

 private:
  ParamSpec spec_;
};

/// Parameter-spec builders, one per ParamType (after BehaviorTree.CPP's InputPort). A numeric
/// default is kept as its shortest round-trip text ("1", "0.5"); a bool default as "0" or "1".
namespace param {

ParamBuilder number(std::string name, std::string unit, std::optional<double> default_value,
                    std::string description, std::optional<double> min = std::nullopt,
                    std::optional<double> max = std::nullopt);
ParamBuilder integer(std::string name, std::string unit, std::optional<std::int64_t> default_value,
                     std::string description, std::optional<double> min = std::nullopt,
                     std::optional<double> max = std::nullopt);
ParamBuilder text(std::string name, std::optional<std::string> default_value,
                  std::string description);
ParamBuilder boolean(std::string name, std::optional<bool> default_value, std::string description);
/// The name of a declared mission variable (written without `$`).
ParamBuilder var_name(std::string name, std::string description);
ParamBuilder choice(std::string name, std::vector<std::string> choices,
                    std::optional<std::string> default_value, std::string description);

}  // namespace param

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
  /// Its test (and execute function) depends on nothing but the status of its maneuver's
  /// actions (done, failed, ended): once they have all ended, its answer never changes. A run in
  /// which no action runs and only such transitions are left ends `failed` instead of waiting.
  bool watches_actions_only = false;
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
/// var. Ok, or the first status other than Ok (a name already taken).
RegisterStatus register_builtins(Registry& registry);

}  // namespace manobra::mission
