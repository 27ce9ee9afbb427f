// Internal: builds a MissionModel from parsed files, expanding LFILE where it stands, resolving
// names against the Registry and reporting every error it finds in one pass.
#pragma once

#include <fmt/format.h>

#include <cstdint>
#include <map>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <unordered_map>
#include <vector>

#include "lexer.h"
#include "manobra/mission/loader.h"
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

/// One element as the parser hands it over.
struct Item {
  const syntax::Element& e;
  std::span<const syntax::Attribute> attrs;  ///< valid during the call only
};

/// Walks each file as the parser reads it (no tree is kept): an ElementSink.
class Builder final : public ElementSink {
 public:
  Builder(const FileSource& files, const Registry& registry, const LoadLimits& limits)
      : files_(files), registry_(registry), limits_(limits) {}

  LoadResult run(std::string_view top, std::string display_name);

  void open(const syntax::Element& e, std::span<const syntax::Attribute> attrs) override;
  void close() override;
  void truncated() override;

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
    SourceRef where;
    Origin origin;
  };
  struct PendingInit {
    Index sequence;
    std::string_view target;  ///< into a loaded file's text
    SourceRef where;
    Origin origin;
  };

  /// ACTION="name" of done/failed: checked once the maneuver's actions are all known.
  struct PendingAction {
    Index transition;
    std::string_view action;  ///< into a loaded file's text
    SourceRef where;
    Origin origin;
  };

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

  /// An open container: what its children see, and what is checked when it closes.
  struct Frame {
    enum class Type : std::uint8_t { File, Skip, Var, Maneuver, Action, Sequence };
    Type type = Type::Skip;
    bool truncated = false;           ///< the parser left children out (and reported it)
    Ctx inner;                        ///< the context of its children
    Index node = kNone;               ///< the maneuver or action
    std::size_t mark = 0, mark2 = 0;  ///< open_* list sizes when it opened
    std::size_t cuts = 0;             ///< depth_cuts_ when it opened
    // Actions: checked once their sub-maneuvers are known.
    const ActionEntry* entry = nullptr;
    std::string_view name;  ///< as written, into the file's text
    syntax::Pos where;
    std::optional<syntax::Attribute> init;
    bool init_ok = true;
    std::int64_t init_value = 0;
    Origin origin;
  };
  /// A file being walked; its parse diagnostics are taken over as the parser makes them.
  struct FileState {
    Diagnostics parse;
    std::size_t taken = 0;
    Origin origin;       ///< ordinal and include chain of its parse diagnostics
    bool quiet = false;  ///< walked before: its parse diagnostics were reported then
  };

  // builder.cpp: the walk.
  struct Loaded;
  Loaded* read_file(const std::string& path, const std::string& name, const Location* included_at);
  void walk_file(Loaded& l, const Ctx& ctx);
  void take_parse_diagnostics();
  void element(const Item& it, const Ctx& ctx);
  void push(Frame f) { frames_.push_back(std::move(f)); }
  void skip() { frames_.push_back({}); }
  bool placed(const Item& it, const Ctx& ctx);
  void variable(const Item& it);
  void maneuver(const Item& it, const Ctx& ctx);
  void sequence(const Item& it);
  void include(const Item& it, const Ctx& ctx);
  void only_head(const Item& it, std::string_view what);

  // params.cpp: actions, transitions and their parameters.
  void action(const Item& it, const Ctx& ctx);
  void action_closed(Frame& f);
  void transition(const Item& it, const Ctx& ctx);
  /// Appends the bindings to model_.params, in manifest order.
  template <class Entry>
  IndexRange bind(const Item& it, const Looked<Entry>* looked, const Owner& owner,
                  std::initializer_list<std::string_view> reserved);
  bool check_literal(const syntax::Attribute& a, const ParamSpec& spec, const Owner& owner);
  const Looked<ActionEntry>& find_action(std::string_view name);
  const Looked<TransitionEntry>& find_transition(std::string_view name);
  template <class Entry, class Kind>
  void adopt(Looked<Entry>& l, std::vector<Kind>& kinds);
  /// Moves the indices pushed on `stack` since `mark` to model_.lists.
  IndexRange flush(std::vector<Index>& stack, std::size_t mark);

  // resolve.cpp: names, starts and jumps, once every maneuver is known.
  void resolve();
  void resolve_jump(const PendingJump& p);
  void resolve_action_refs();

  Location at(syntax::Pos p) const { return {*file_name_, p.line, p.column}; }
  /// A place in the file being walked, as the model keeps it.
  SourceRef ref(syntax::Pos p) const { return {file_, p.line, p.column}; }
  void report(Code code, Location where, std::string message);
  void report_at(Origin origin, Code code, Location where, std::string message);
  Origin origin() const { return {ordinal_, chain_id_}; }
  LoadResult finish();

  const FileSource& files_;
  const Registry& registry_;
  const LoadLimits& limits_;

  MissionModel model_;
  std::shared_ptr<TextStore> texts_;
  Index file_ = 0;                          ///< model_.files entry of the file being walked
  const std::string* file_name_ = nullptr;  ///< its name in diagnostics
  std::vector<Frame> frames_;               ///< open containers, all files
  std::vector<FileState*> walking_;         ///< files being walked, top first
  Diagnostics diags_;
  std::vector<std::uint64_t> diag_order_;
  bool capped_ = false;
  std::uint64_t ordinal_ = 0;

  std::vector<Location> chain_;  ///< LFILE elements being expanded, outermost first
  std::vector<std::vector<Location>> chains_{{}};  ///< included_from lists seen, innermost first
  std::uint32_t chain_id_ = 0;                     ///< chains_ entry of chain_
  std::vector<std::string> open_files_;            ///< root-relative paths being read, top first
  /// A file read; names of the walk view its bytes, kept (or lent) for the whole load.
  struct Loaded {
    std::string text;
    std::string_view view;  ///< `text`, or the source's own bytes when it lends them
    std::string name;       ///< as diagnostics name it
    Index index = 0;        ///< model_.files entry
    bool walked = false;
    syntax::ParseLimits limits;  ///< of its first walk, kept for the next ones
  };
  std::map<std::string, std::unique_ptr<Loaded>, std::less<>> parsed_;
  std::size_t total_bytes_ = 0;
  std::size_t total_elements_ = 0;  ///< given by the parsers, all files, every inclusion
  bool elements_capped_ = false;
  std::size_t depth_cuts_ = 0;  ///< elements left out for nesting too deep

  bool maneuver_created_ = false;
  Index implicit_sequence_ = kNone;
  std::unordered_map<std::string_view, Index> variable_index_;  ///< keys view file texts
  /// Registry lookups by name as written; a mission names few kinds, so a flat list suffices.
  std::vector<std::unique_ptr<Looked<ActionEntry>>> action_cache_;
  std::vector<std::unique_ptr<Looked<TransitionEntry>>> transition_cache_;
  /// Indices of the maneuvers and actions being built, each list above its owner's mark.
  std::vector<Index> open_actions_, open_transitions_, open_subs_;

  FlatVector<Origin> maneuver_origin_;
  std::vector<Origin> sequence_origin_;
  FlatVector<PendingJump> jumps_;
  std::vector<PendingInit> sequence_inits_;
  FlatVector<PendingAction> action_refs_;
  std::vector<const syntax::Attribute*> given_;  ///< bind()'s scratch
};

/// Closest of `candidates` to `name` (small edit distance or other case), for "did you mean".
std::string suggestion(std::string_view name, const std::vector<std::string_view>& candidates);

}  // namespace manobra::mission::lang
