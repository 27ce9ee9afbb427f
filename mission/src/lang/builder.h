// Internal: builds a MissionModel from parsed files, expanding LFILE where it stands, resolving
// names against the Registry and reporting every error it finds in one pass.
#pragma once

#include <fmt/format.h>

#include <cstdint>
#include <map>
#include <memory>
#include <string>
#include <unordered_map>
#include <vector>

#include "manobra/mission/loader.h"
#include "manobra/mission/syntax.h"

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

class Builder {
 public:
  Builder(const FileSource& files, const Registry& registry, const LoadLimits& limits)
      : files_(files), registry_(registry), limits_(limits) {}

  LoadResult run(std::string_view top, std::string display_name);

 private:
  enum class Where { Top, Sequence, Maneuver, Action };
  struct Ctx {
    Where where = Where::Top;
    Index sequence = kNone;
    Index maneuver = kNone;
    Index action = kNone;
    std::uint32_t depth = 0;
  };
  /// Where an element stood, for errors found once every maneuver is known.
  struct Origin {
    std::uint64_t ordinal = 0;
    std::uint32_t chain = 0;  ///< index into chains_
  };
  struct PendingJump {
    Index transition;
    std::string_view target;  ///< into a loaded file's text
    Location where;
    Origin origin;
  };
  struct PendingInit {
    Index sequence;
    std::string_view target;  ///< into a loaded file's text
    Location where;
    Origin origin;
  };

  /// ACTION="name" of done/failed: checked once the maneuver's actions are all known.
  struct PendingAction {
    Index transition;
    std::string_view action;  ///< into a loaded file's text
    Location where;
    Origin origin;
  };

  // builder.cpp: the walk.
  const syntax::File* read_file(const std::string& path, const std::string& name,
                                const Location* included_at);
  void walk(const syntax::File& f, syntax::Siblings items, const Ctx& ctx);
  void element(const syntax::File& f, const syntax::Element& e, const Ctx& ctx);
  bool placed(const syntax::File& f, const syntax::Element& e, const Ctx& ctx);
  void var_block(const syntax::File& f, const syntax::Element& e);
  void variable(const syntax::File& f, const syntax::Element& e);
  void maneuver(const syntax::File& f, const syntax::Element& e, const Ctx& ctx);
  void sequence(const syntax::File& f, const syntax::Element& e);
  void include(const syntax::File& f, const syntax::Element& e, const Ctx& ctx);
  void only_head(const syntax::File& f, const syntax::Element& e, std::string_view what);

  // params.cpp: actions, transitions and their parameters.
  void action(const syntax::File& f, const syntax::Element& e, const Ctx& ctx);
  void transition(const syntax::File& f, const syntax::Element& e, const Ctx& ctx);
  std::vector<ParamBinding> bind(const syntax::File& f, const syntax::Element& e,
                                 const std::vector<ParamSpec>* specs, const Owner& owner,
                                 std::initializer_list<std::string_view> reserved);
  bool check_literal(const syntax::File& f, const syntax::Attribute& a, const ParamSpec& spec,
                     const Owner& owner);
  const ActionEntry* find_action(std::string_view name);
  const TransitionEntry* find_transition(std::string_view name);

  // resolve.cpp: names, starts and jumps, once every maneuver is known.
  void resolve();
  void resolve_jump(const PendingJump& p);
  void resolve_action_refs();

  Location at(const syntax::File& f, syntax::Pos p) const { return {f.name, p.line, p.column}; }
  void report(Code code, Location where, std::string message);
  void report_at(Origin origin, Code code, Location where, std::string message);
  Origin origin() const { return {ordinal_, chain_id_}; }
  void adopt_parse_diagnostics(std::size_t from, const Location* included_at);
  LoadResult finish();

  const FileSource& files_;
  const Registry& registry_;
  const LoadLimits& limits_;

  MissionModel model_;
  Diagnostics diags_;
  std::vector<std::uint64_t> diag_order_;
  bool capped_ = false;
  std::uint64_t ordinal_ = 0;

  std::vector<Location> chain_;  ///< LFILE elements being expanded, outermost first
  std::vector<std::vector<Location>> chains_{{}};  ///< included_from lists seen, innermost first
  std::uint32_t chain_id_ = 0;                     ///< chains_ entry of chain_
  std::vector<std::string> open_files_;            ///< root-relative paths being read, top first
  /// A file read and parsed; its elements are views into `text`, kept for the whole load.
  struct Loaded {
    std::string text;
    syntax::File file;
  };
  std::map<std::string, std::unique_ptr<Loaded>, std::less<>> parsed_;
  std::size_t total_bytes_ = 0;
  std::size_t total_elements_ = 0;
  std::size_t depth_cuts_ = 0;  ///< elements left out for nesting too deep

  bool maneuver_created_ = false;
  Index implicit_sequence_ = kNone;
  std::unordered_map<std::string_view, Index> variable_index_;  ///< keys view file texts
  /// Registry lookups by name as written; a mission names few kinds, so a flat list suffices.
  std::vector<std::pair<std::string, std::unique_ptr<ActionEntry>>> action_cache_;
  std::vector<std::pair<std::string, std::unique_ptr<TransitionEntry>>> transition_cache_;

  std::vector<Origin> maneuver_origin_;
  std::vector<Origin> sequence_origin_;
  std::vector<PendingJump> jumps_;
  std::vector<PendingInit> sequence_inits_;
  std::vector<PendingAction> action_refs_;
  std::vector<const syntax::Attribute*> given_;  ///< bind()'s scratch
};

/// Closest of `candidates` to `name` (small edit distance or other case), for "did you mean".
std::string suggestion(std::string_view name, const std::vector<std::string_view>& candidates);

}  // namespace manobra::mission::lang
