// Internal: the parameters of actions and transitions, checked and bound against the ParamSpecs
// of their registry entries. Looks each name as written up once per load and keeps what the
// model needs of the entry (its kind, its names and defaults in the text store).
#pragma once

#include <fmt/format.h>

#include <initializer_list>
#include <memory>
#include <span>
#include <string>
#include <string_view>
#include <unordered_map>
#include <vector>

#include "diagnostic_sink.h"
#include "manobra/mission/model.h"
#include "manobra/mission/registry.h"
#include "manobra/mission/syntax.h"
#include "text_store.h"

namespace manobra::mission::lang {

/// `action "wait"` in messages, formatted only when a message is made.
struct Owner {
  std::string_view what;
  std::string_view name;
};

}  // namespace manobra::mission::lang

template <>
struct fmt::formatter<manobra::mission::lang::Owner> : fmt::formatter<std::string_view> {
  auto format(const manobra::mission::lang::Owner& o, fmt::format_context& ctx) const {
    return fmt::format_to(ctx.out(), "{} \"{}\"", o.what, o.name);
  }
};

namespace manobra::mission::lang {

using mission::did_you_mean;  // diagnostics.h
using mission::suggestion;

/// A registry entry looked up by the name as written, with what the model keeps of it: its
/// kind (added once per canonical name) and its names in the model's text store.
template <class Entry>
struct Looked {
  std::string written;
  std::unique_ptr<Entry> entry;  ///< null: not registered
  std::string_view written_view;
  std::string_view name_view;
  Index kind = kNone;
  std::vector<std::string_view> param_names;     ///< in the text store, manifest order
  std::vector<std::string_view> param_defaults;  ///< in the text store; empty when none
};

/// The element being bound: where its findings are reported and its bindings stand.
struct BindSite {
  Origin origin;                 ///< its ordinal and include chain
  Index file;                    ///< the model's files entry of the file being walked
  const std::string& file_name;  ///< its name in diagnostics
  const syntax::Element& element;
  std::span<const syntax::Attribute> attrs;  ///< valid during the call only
};

class ParamBinder {
 public:
  /// `variables`: the declared variables by name, as the walk finds them.
  ParamBinder(const Registry& registry, MissionModel& model, TextStore& texts,
              const std::unordered_map<std::string_view, Index>& variables, DiagnosticSink& sink)
      : registry_(registry), model_(model), texts_(texts), variables_(variables), sink_(sink) {}

  const Looked<ActionEntry>& find_action(std::string_view name);
  const Looked<TransitionEntry>& find_transition(std::string_view name);

  /// Checks the element's attributes (but the `reserved` ones) against the entry's manifest
  /// (none when `looked` is null: an unknown entry, only $variables checked) and appends the
  /// bindings, defaults included, to the model's params in manifest order.
  template <class Entry>
  IndexRange bind(const BindSite& site, const Looked<Entry>* looked, const Owner& owner,
                  std::initializer_list<std::string_view> reserved);

 private:
  template <class Entry, class Kind>
  void adopt(Looked<Entry>& l, std::vector<Kind>& kinds);
  bool check_literal(const BindSite& site, const syntax::Attribute& a, const ParamSpec& spec,
                     const Owner& owner);
  /// The literals of parameters with `fits_variable_of` against the named variable's type.
  void check_fits_variable(const BindSite& site, const std::vector<ParamSpec>& specs,
                           const std::vector<const syntax::Attribute*>& given, const Owner& owner);
  void report(const BindSite& site, Code code, syntax::Pos p, std::string message);

  const Registry& registry_;
  MissionModel& model_;
  TextStore& texts_;
  const std::unordered_map<std::string_view, Index>& variables_;
  DiagnosticSink& sink_;
  /// Registry lookups by name as written; a mission names few kinds, so a flat list suffices.
  std::vector<std::unique_ptr<Looked<ActionEntry>>> action_cache_;
  std::vector<std::unique_ptr<Looked<TransitionEntry>>> transition_cache_;
  std::vector<const syntax::Attribute*> given_;  ///< bind()'s scratch
};

}  // namespace manobra::mission::lang
