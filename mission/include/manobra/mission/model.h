// The loaded mission: immutable, built by the loader, run by the engine. Edges are indices.
// Every runtime-relevant registry item is copied in (factories, execute functions), once per
// distinct item; locations are compact references into a per-model file table.
#pragma once

#include <cstdint>
#include <limits>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "manobra/mission/behaviour.h"
#include "manobra/mission/diagnostics.h"
#include "manobra/mission/flat_vector.h"
#include "manobra/mission/registry.h"
#include "manobra/mission/value.h"

namespace manobra::mission {

using Index = std::uint32_t;
constexpr Index kNone = std::numeric_limits<Index>::max();

/// A compact place in a mission file: MissionModel::files[file], line and column (both from 1,
/// columns in UTF-8 code points). MissionModel::location() makes the full Location.
struct SourceRef {
  std::uint32_t file = 0;
  std::uint32_t line = 0;
  std::uint32_t column = 0;
  friend bool operator==(const SourceRef&, const SourceRef&) = default;
};

/// `count` consecutive entries of one of the model's flat arrays, from `first`.
struct IndexRange {
  Index first = 0;
  Index count = 0;
  bool empty() const { return count == 0; }
  Index size() const { return count; }
};

/// The bytes every std::string_view of a model points into: immutable once loaded, shared by
/// copies of the model (so a copy's views stay valid whatever happens to the original).
struct TextStore;

struct Variable {
  std::string name;
  VarType type = VarType::Int;
  Scalar initial;
  SourceRef where;
};

/// One attribute given to an action or transition, checked against its ParamSpec.
struct ParamBinding {
  std::string_view name;
  std::string_view literal;  ///< the text as written (or the spec's default) when not a variable
  Index variable = kNone;    ///< index into MissionModel::variables for `$var`
  SourceRef where;
  ParamType type = ParamType::Text;
  bool defaulted = false;  ///< not written in the file; the spec's default
  /// MissionModel::param_ranges: what a numeric `$var` must hold when its action starts or its
  /// transition is created (kNone: no check).
  Index range = kNone;
};

/// The inclusive bounds of a numeric parameter given as a `$var` (its spec's min and max, or
/// the whole finite range): a value outside, or not finite, is refused at run time.
struct ParamRange {
  double min = 0.0;
  double max = 0.0;
};

/// A registry action as the model holds it: copied in once per distinct action used.
struct ActionKind {
  std::string name;  ///< canonical registry name
  ActionFactory factory;
};

/// A registry transition as the model holds it: copied in once per distinct transition used.
struct TransitionKind {
  std::string name;  ///< canonical registry name
  ConditionFactory factory;
  ExecuteFunction execute;            ///< empty when the transition has no execute function
  bool watches_actions_only = false;  ///< TransitionEntry::watches_actions_only
};

struct ActionNode {
  std::string_view name;  ///< canonical registry name (an alias resolves to it)
  std::string_view written_as;
  Index kind = kNone;        ///< MissionModel::action_kinds
  IndexRange params;         ///< MissionModel::params; see MissionModel::params_of
  Index maneuver = kNone;    ///< owner
  IndexRange sub_maneuvers;  ///< MissionModel::lists, file order, numbered from 0
  Index init = 0;            ///< position in sub_maneuvers
  SourceRef where;
};

struct Jump {
  enum class Kind : std::uint8_t { None, Maneuver, End, Abort };
  Kind kind = Kind::None;
  Index maneuver = kNone;  ///< for Kind::Maneuver: the target (same list or an enclosing one)
};

struct TransitionNode {
  std::string_view name;  ///< canonical registry name
  std::string_view written_as;
  std::optional<Micros> period;  ///< TIME; nullopt: checked at every engine step
  Index kind = kNone;            ///< MissionModel::transition_kinds
  ExecMode exec = ExecMode::Never;
  Jump jump;
  IndexRange params;  ///< MissionModel::params; see MissionModel::params_of
  Index maneuver = kNone;
  SourceRef where;
};

struct Maneuver {
  std::string_view name;
  std::string_view path;  ///< "survey/leg1": names from the top-level maneuver down
  Index sequence = kNone;
  Index parent_action = kNone;  ///< kNone at top level
  std::uint32_t depth = 0;      ///< 0 at top level
  IndexRange actions;           ///< MissionModel::lists, file order; see actions_of
  IndexRange transitions;       ///< MissionModel::lists, file order: checked in this order
  SourceRef where;
};

struct Sequence {
  std::string name;              ///< "main" for the implicit sequence
  std::vector<Index> maneuvers;  ///< top-level maneuvers of this sequence, file order
  Index init = kNone;            ///< first maneuver to enter
  SourceRef where;
};

/// Nodes link by index; their parameters and index lists live in flat arrays (FlatVector: large
/// ones on huge pages where the system has them), and their
/// factories and execute functions in one entry per distinct registry item (nothing points into
/// a registry).
struct MissionModel {
  std::string source;              ///< top file
  std::vector<std::string> files;  ///< file names as diagnostics name them; SourceRef::file
  std::vector<Variable> variables;
  std::vector<Sequence> sequences;
  FlatVector<Maneuver> maneuvers;
  FlatVector<ActionNode> actions;
  FlatVector<TransitionNode> transitions;
  FlatVector<ParamBinding> params;       ///< of every action and transition, each in one range
  FlatVector<Index> lists;               ///< actions, transitions and sub-maneuvers of each node
  std::vector<ParamRange> param_ranges;  ///< of numeric `$var` parameters; ParamBinding::range
  std::vector<ActionKind> action_kinds;
  std::vector<TransitionKind> transition_kinds;
  std::shared_ptr<const TextStore> texts;  ///< what names, paths and literals view

  std::optional<Index> find_variable(std::string_view name) const;

  Location location(const SourceRef& r) const;
  std::span<const ParamBinding> params_of(const ActionNode& a) const {
    return range(params, a.params);
  }
  std::span<const ParamBinding> params_of(const TransitionNode& t) const {
    return range(params, t.params);
  }
  std::span<const Index> actions_of(const Maneuver& m) const { return range(lists, m.actions); }
  std::span<const Index> transitions_of(const Maneuver& m) const {
    return range(lists, m.transitions);
  }
  std::span<const Index> sub_maneuvers_of(const ActionNode& a) const {
    return range(lists, a.sub_maneuvers);
  }
  /// Empty functions when the node's kind is not set (a model built by hand).
  const ActionFactory& factory_of(const ActionNode& a) const;
  const ConditionFactory& factory_of(const TransitionNode& t) const;
  const ExecuteFunction& execute_of(const TransitionNode& t) const;

 private:
  template <class T>
  static std::span<const T> range(const FlatVector<T>& v, IndexRange r) {
    return r.count == 0 ? std::span<const T>() : std::span<const T>(v.data() + r.first, r.count);
  }
};

}  // namespace manobra::mission
