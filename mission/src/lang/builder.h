// Internal: builds a MissionModel from parsed files, expanding LFILE where it stands, resolving
// names against the Registry and reporting every error it finds in one pass. The Builder walks
// the elements and orchestrates its parts: the IncludeExpander (files, LFILE, include chains),
// the ParamBinder (parameters against the registry's ParamSpecs) and the DiagnosticSink.
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <unordered_map>
#include <vector>

#include "diagnostic_sink.h"
#include "include_expander.h"
#include "lexer.h"
#include "manobra/mission/loader.h"
#include "manobra/mission/syntax.h"
#include "param_binder.h"
#include "text_store.h"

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
      : registry_(registry),
        limits_(limits),
        texts_(std::make_shared<TextStore>()),
        diagnostics_(limits.max_diagnostics, limits.max_file_diagnostics),
        includes_(files, limits, model_.files),
        params_(registry, model_, *texts_, variable_index_, diagnostics_) {}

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
  void walk_file(SourceFile& l, const Ctx& ctx);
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
  Origin origin() const { return {ordinal_, includes_.chain_id()}; }
  /// The element being walked, for the ParamBinder.
  BindSite site(const Item& it) const { return {origin(), file_, *file_name_, it.e, it.attrs}; }
  LoadResult finish();

  const Registry& registry_;
  const LoadLimits& limits_;

  MissionModel model_;
  std::shared_ptr<TextStore> texts_;
  DiagnosticSink diagnostics_;
  IncludeExpander includes_;
  std::unordered_map<std::string_view, Index> variable_index_;  ///< keys view file texts
  ParamBinder params_;
  Index file_ = 0;                          ///< model_.files entry of the file being walked
  const std::string* file_name_ = nullptr;  ///< its name in diagnostics
  std::vector<Frame> frames_;               ///< open containers, all files
  std::vector<FileState*> walking_;         ///< files being walked, top first
  std::uint64_t ordinal_ = 0;

  std::size_t total_elements_ = 0;  ///< given by the parsers, all files, every inclusion
  bool elements_capped_ = false;
  std::size_t depth_cuts_ = 0;  ///< elements left out for nesting too deep

  bool maneuver_created_ = false;
  Index implicit_sequence_ = kNone;
  /// Indices of the maneuvers and actions being built, each list above its owner's mark.
  std::vector<Index> open_actions_, open_transitions_, open_subs_;

  FlatVector<Origin> maneuver_origin_;
  std::vector<Origin> sequence_origin_;
  FlatVector<PendingJump> jumps_;
  std::vector<PendingInit> sequence_inits_;
  FlatVector<PendingAction> action_refs_;
};

}  // namespace manobra::mission::lang
