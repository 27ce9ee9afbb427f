// Once every maneuver is known: unique names per scope, sequence starts, jump targets.
#include <fmt/format.h>
#include <fmt/ranges.h>

#include <unordered_map>

#include "builder.h"

namespace manobra::mission::lang {
namespace {

/// A maneuver list: the mission's top level (all sequences share one name scope) or the
/// sub-maneuvers of an action.
constexpr Index kTopLevel = kNone;

/// Maneuvers by (list, name): open addressing over indices into the maneuvers, no allocation
/// per maneuver.
class ScopeTable {
 public:
  explicit ScopeTable(const FlatVector<Maneuver>& maneuvers) : m_(maneuvers) {
    std::size_t size = 16;
    while (size < 2 * maneuvers.size()) size <<= 1;
    slots_.assign(size, kNone);
    mask_ = size - 1;
  }

  /// Adds maneuver `i`; returns the one of the same list and name already there, if any.
  Index insert(Index i) {
    const Maneuver& man = m_[i];
    for (std::size_t s = hash(man.parent_action, man.name);; s = (s + 1) & mask_) {
      if (slots_[s] == kNone) {
        slots_[s] = i;
        return kNone;
      }
      const Maneuver& other = m_[slots_[s]];
      if (other.parent_action == man.parent_action && other.name == man.name) return slots_[s];
    }
  }

  Index find(Index list, std::string_view name) const {
    for (std::size_t s = hash(list, name);; s = (s + 1) & mask_) {
      if (slots_[s] == kNone) return kNone;
      const Maneuver& man = m_[slots_[s]];
      if (man.parent_action == list && man.name == name) return slots_[s];
    }
  }

 private:
  std::size_t hash(Index list, std::string_view name) const {
    return (std::hash<std::string_view>{}(name)*31u + list) & mask_;
  }

  const FlatVector<Maneuver>& m_;
  std::vector<Index> slots_;
  std::size_t mask_ = 0;
};

std::string place(const MissionModel& m, const SourceRef& r) {
  return fmt::format("{}:{}:{}", m.files[r.file], r.line, r.column);
}

}  // namespace

void Builder::resolve_action_refs() {
  for (const PendingAction& p : action_refs_) {
    const TransitionNode& t = model_.transitions[p.transition];
    const Maneuver& man = model_.maneuvers[t.maneuver];
    std::vector<std::string_view> names;
    bool found = false;
    for (const Index a : model_.actions_of(man)) {
      const ActionNode& act = model_.actions[a];
      found = found || act.name == p.action || act.written_as == p.action;
      names.push_back(act.written_as);
    }
    if (found) continue;
    const std::string close = suggestion(p.action, names);
    const std::string hint = close.empty() ? "" : fmt::format(" (did you mean \"{}\"?)", close);
    report_at(p.origin, Code::R, model_.location(p.where),
              names.empty() ? fmt::format("no action \"{}\" in maneuver \"{}\": it has no actions",
                                          p.action, man.path)
                            : fmt::format("no action \"{}\" in maneuver \"{}\"{}; it has {}",
                                          p.action, man.path, hint, fmt::join(names, ", ")));
  }
}

void Builder::resolve() {
  resolve_action_refs();
  ScopeTable scope(model_.maneuvers);
  std::unordered_map<std::string_view, Index> anywhere;
  for (Index m = 0; m < model_.maneuvers.size(); ++m) {
    const Maneuver& man = model_.maneuvers[m];
    if (const Index first = scope.insert(m); first != kNone)
      report_at(maneuver_origin_[m], Code::CM, model_.location(man.where),
                fmt::format("duplicate maneuver name \"{}\" in this scope (first at {})", man.name,
                            place(model_, model_.maneuvers[first].where)));
  }

  std::unordered_map<std::string_view, Index> sequence_names;
  for (Index s = 0; s < model_.sequences.size(); ++s) {
    const Sequence& seq = model_.sequences[s];
    const auto [it, fresh] = sequence_names.emplace(seq.name, s);
    if (!fresh)
      report_at(sequence_origin_[s], Code::CM, model_.location(seq.where),
                fmt::format("duplicate sequence name \"{}\" (first at {})", seq.name,
                            place(model_, model_.sequences[it->second].where)));
  }
  for (const PendingInit& p : sequence_inits_) {
    Sequence& seq = model_.sequences[p.sequence];
    for (const Index m : seq.maneuvers)
      if (model_.maneuvers[m].name == p.target) seq.init = m;
    if (seq.init == kNone)
      report_at(
          p.origin, Code::TJPM, model_.location(p.where),
          fmt::format("INIT \"{}\" names no maneuver of sequence \"{}\"", p.target, seq.name));
  }
  for (Index s = 0; s < model_.sequences.size(); ++s) {
    Sequence& seq = model_.sequences[s];
    if (seq.maneuvers.empty())
      report_at(sequence_origin_[s], Code::TJPM, model_.location(seq.where),
                fmt::format("sequence \"{}\" has no maneuver to start at", seq.name));
    else if (seq.init == kNone)
      seq.init = seq.maneuvers.front();
  }
  // Alone, an empty mission is an error of its own; beside others it is their consequence.
  if (model_.sequences.empty() && diagnostics_.empty())
    report(Code::TJPM, Location{model_.source, 1, 1}, "the mission has no maneuver to start at");

  for (const PendingJump& p : jumps_) {
    Jump& jump = model_.transitions[p.transition].jump;  // END and ABORT are set already
    const Index from = model_.transitions[p.transition].maneuver;
    // Innermost list first (siblings), then each enclosing list outward.
    Index cur = from;
    Index found = kNone;
    while (found == kNone) {
      const Maneuver& man = model_.maneuvers[cur];
      if (const Index it = scope.find(man.parent_action, p.target); it != kNone)
        found = it;
      else if (man.parent_action == kTopLevel)
        break;
      else
        cur = model_.actions[man.parent_action].maneuver;
    }
    const Maneuver& src = model_.maneuvers[from];
    if (found != kNone && model_.maneuvers[found].sequence != src.sequence) {
      report_at(
          p.origin, Code::TJPM, model_.location(p.where),
          fmt::format("JPM \"{}\" crosses sequences: \"{}\" belongs to sequence \"{}\", "
                      "this transition to \"{}\"",
                      p.target, p.target, model_.sequences[model_.maneuvers[found].sequence].name,
                      model_.sequences[src.sequence].name));
      continue;
    }
    if (found == kNone) {
      if (anywhere.empty())  // only for messages: built at the first unresolved jump
        for (Index k = 0; k < model_.maneuvers.size(); ++k)
          anywhere.emplace(model_.maneuvers[k].name, k);
      const auto any = anywhere.find(p.target);
      report_at(p.origin, Code::TJPM, model_.location(p.where),
                any == anywhere.end()
                    ? fmt::format("JPM \"{}\": no such maneuver (nor END or ABORT)", p.target)
                    : fmt::format("JPM \"{}\" is not in scope here: \"{}\" is a sub-maneuver "
                                  "inside another action",
                                  p.target, model_.maneuvers[any->second].path));
      continue;
    }
    jump.kind = Jump::Kind::Maneuver;
    jump.maneuver = found;
  }
}

}  // namespace manobra::mission::lang
