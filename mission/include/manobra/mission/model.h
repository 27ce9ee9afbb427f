// The loaded mission: immutable, built by the loader, run by the engine. Edges are indices.
// Every runtime-relevant registry item is copied in (factories, execute functions, schemas).
#pragma once

#include <cstdint>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "manobra/mission/behaviour.h"
#include "manobra/mission/diagnostics.h"
#include "manobra/mission/registry.h"
#include "manobra/mission/value.h"

namespace manobra::mission {

using Index = std::uint32_t;
constexpr Index kNone = std::numeric_limits<Index>::max();

struct Variable {
  std::string name;
  VarType type = VarType::Int;
  Scalar initial;
  Location where;
};

/// One attribute given to an action or transition, checked against its ParamSpec.
struct ParamBinding {
  std::string name;
  ParamType type = ParamType::Text;
  std::string literal;   ///< the text as written (or the spec's default) when not a variable
  Index variable = kNone;  ///< index into MissionModel::variables for `$var`
  bool defaulted = false;  ///< not written in the file; the spec's default
  Location where;
};

struct ActionNode {
  std::string name;  ///< canonical registry name (an alias resolves to it)
  std::string written_as;
  ActionFactory factory;
  std::vector<ParamBinding> params;
  Index maneuver = kNone;           ///< owner
  std::vector<Index> sub_maneuvers;  ///< in file order; numbered from 0
  Index init = 0;                    ///< position in sub_maneuvers
  Location where;
};

struct Jump {
  enum class Kind { None, Maneuver, End, Abort };
  Kind kind = Kind::None;
  Index maneuver = kNone;  ///< for Kind::Maneuver: the target (same list or an enclosing one)
};

struct TransitionNode {
  std::string name;  ///< canonical registry name
  std::string written_as;
  ConditionFactory factory;
  ExecuteFunction execute;
  ExecMode exec = ExecMode::Never;
  std::optional<Micros> period;  ///< TIME; nullopt: checked at every engine step
  Jump jump;
  std::vector<ParamBinding> params;
  Index maneuver = kNone;
  Location where;
};

struct Maneuver {
  std::string name;
  std::string path;              ///< "survey/leg1": names from the top-level maneuver down
  Index sequence = kNone;
  Index parent_action = kNone;   ///< kNone at top level
  std::uint32_t depth = 0;       ///< 0 at top level
  std::vector<Index> actions;    ///< file order
  std::vector<Index> transitions;  ///< file order: checked in this order
  Location where;
};

struct Sequence {
  std::string name;  ///< "main" for the implicit sequence
  std::vector<Index> maneuvers;  ///< top-level maneuvers of this sequence, file order
  Index init = kNone;            ///< first maneuver to enter
  Location where;
};

struct MissionModel {
  std::string source;  ///< top file
  std::vector<Variable> variables;
  std::vector<Sequence> sequences;
  std::vector<Maneuver> maneuvers;
  std::vector<ActionNode> actions;
  std::vector<TransitionNode> transitions;

  std::optional<Index> find_variable(std::string_view name) const;
};

}  // namespace manobra::mission
