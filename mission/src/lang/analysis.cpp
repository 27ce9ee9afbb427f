// Static analysis of the mission graph: unreachable maneuvers, traps, maneuvers without
// transitions, done/failed on maneuvers without actions, shadowed transitions, EXEC every check.
#include "manobra/mission/analysis.h"

#include <fmt/format.h>

#include <algorithm>
#include <deque>
#include <tuple>

#include "manobra/mission/trace.h"
#include "manobra/support/text.h"

namespace manobra::mission {
namespace {

class Analyser {
 public:
  explicit Analyser(const MissionModel& m) : m_(m), n_(static_cast<Index>(m.maneuvers.size())) {}

  Analysis run() {
    Analysis a;
    a.reachable = reachable();
    top_ = top_levels();
    const std::vector<bool> ends = can_end();
    for (Index i = 0; i < n_; ++i) {
      const Maneuver& man = m_.maneuvers[i];
      if (!a.reachable[i]) {
        warn(a, WarningKind::Unreachable, man.where,
             fmt::format("maneuver \"{}\" is never entered: it is not its list's INIT and no "
                         "transition of a maneuver that can be entered jumps to it",
                         man.path));
        continue;  // what follows is about maneuvers that run
      }
      if (man.transitions.empty()) {
        warn(a, WarningKind::NoTransition, man.where,
             man.depth == 0
                 ? fmt::format("maneuver \"{}\" has no transition: once entered, sequence \"{}\" "
                               "stays in it until the time limit",
                               man.path, m_.sequences[man.sequence].name)
                 : fmt::format("maneuver \"{}\" has no transition: once entered, it is left only "
                               "when a maneuver above it is",
                               man.path));
      } else if (man.depth == 0 && !ends[i]) {
        warn(a, WarningKind::Trap, man.where,
             fmt::format("from maneuver \"{}\" neither END nor ABORT can be reached: sequence "
                         "\"{}\" runs on until the time limit (if it is meant to hold there, "
                         "ignore this)",
                         man.path, m_.sequences[man.sequence].name));
      }
      transitions(a, man);
    }
    std::stable_sort(a.warnings.begin(), a.warnings.end(), [](const Warning& x, const Warning& y) {
      return std::tie(x.where.file, x.where.line, x.where.column) <
             std::tie(y.where.file, y.where.line, y.where.column);
    });
    return a;
  }

 private:
  void warn(Analysis& a, WarningKind kind, const SourceRef& where, std::string message) const {
    a.warnings.push_back({kind, m_.location(where), std::move(message)});
  }

  /// Every maneuver that can be entered: the sequences' INITs, the INIT of the sub-maneuver list
  /// of every action of an entered maneuver, and every target of an entered maneuver's jumps.
  std::vector<bool> reachable() const {
    std::vector<bool> seen(n_, false);
    std::deque<Index> todo;
    const auto enter = [&](Index i) {
      if (i < n_ && !seen[i]) {
        seen[i] = true;
        todo.push_back(i);
      }
    };
    for (const auto& s : m_.sequences) enter(s.init);
    while (!todo.empty()) {
      const Maneuver& man = m_.maneuvers[todo.front()];
      todo.pop_front();
      for (const Index ai : m_.actions_of(man)) {
        const auto subs = m_.sub_maneuvers_of(m_.actions[ai]);
        if (!subs.empty()) enter(subs[std::min<std::size_t>(m_.actions[ai].init, subs.size() - 1)]);
      }
      for (const Index ti : m_.transitions_of(man)) {
        const Jump& j = m_.transitions[ti].jump;
        if (j.kind == Jump::Kind::Maneuver) enter(j.maneuver);
      }
    }
    return seen;
  }

  /// The top-level maneuver each maneuver runs under.
  std::vector<Index> top_levels() const {
    std::vector<Index> top(n_);
    for (Index i = 0; i < n_; ++i) {
      Index at = i;
      // Each step goes one level up; depth bounds the walk.
      for (std::uint32_t d = m_.maneuvers[i].depth; d > 0; --d) {
        const Index action = m_.maneuvers[at].parent_action;
        if (action == kNone) break;
        at = m_.actions[action].maneuver;
      }
      top[i] = at;
    }
    return top;
  }

  /// Per top-level maneuver: whether END or ABORT can be reached from it. While a top-level
  /// maneuver is active, its own transitions and those of every maneuver below it can fire: an
  /// ABORT from any of them ends the mission, END from its own transitions ends the sequence, and
  /// a jump to another top-level maneuver moves on.
  std::vector<bool> can_end() const {
    std::vector<std::vector<Index>> back(n_);  // top-level edges, reversed
    std::vector<bool> ends(n_, false);
    std::deque<Index> todo;
    for (std::size_t ti = 0; ti < m_.transitions.size(); ++ti) {
      const TransitionNode& t = m_.transitions[ti];
      if (t.maneuver >= n_) continue;
      const Index from = top_[t.maneuver];
      if (t.jump.kind == Jump::Kind::Abort ||
          (t.jump.kind == Jump::Kind::End && t.maneuver == from)) {
        if (!ends[from]) todo.push_back(from);
        ends[from] = true;
      } else if (t.jump.kind == Jump::Kind::Maneuver && t.jump.maneuver < n_ &&
                 m_.maneuvers[t.jump.maneuver].depth == 0) {
        back[t.jump.maneuver].push_back(from);
      }
    }
    while (!todo.empty()) {
      const Index i = todo.front();
      todo.pop_front();
      for (const Index from : back[i])
        if (!ends[from]) {
          ends[from] = true;
          todo.push_back(from);
        }
    }
    return ends;
  }

  static bool same_test(const MissionModel& m, const TransitionNode& a, const TransitionNode& b) {
    if (a.name != b.name || a.period != b.period) return false;
    const auto pa = m.params_of(a), pb = m.params_of(b);
    return std::equal(pa.begin(), pa.end(), pb.begin(), pb.end(),
                      [](const ParamBinding& x, const ParamBinding& y) {
                        return x.name == y.name && x.literal == y.literal &&
                               x.variable == y.variable;
                      });
  }

  void transitions(Analysis& a, const Maneuver& man) const {
    const auto list = m_.transitions_of(man);
    for (std::size_t k = 0; k < list.size(); ++k) {
      const TransitionNode& t = m_.transitions[list[k]];
      if (man.actions.empty() && (t.name == "done" || t.name == "ended"))
        warn(a, WarningKind::NoAction, t.where,
             fmt::format("\"{}\" is true as soon as it is checked: maneuver \"{}\" has no action",
                         t.written_as, man.path));
      if (man.actions.empty() && t.name == "failed")
        warn(a, WarningKind::NoAction, t.where,
             fmt::format("\"{}\" can never be true: maneuver \"{}\" has no action", t.written_as,
                         man.path));
      for (std::size_t e = 0; e < k; ++e) {
        const TransitionNode& first = m_.transitions[list[e]];
        if (first.jump.kind != Jump::Kind::None && same_test(m_, first, t)) {
          const Location at = m_.location(first.where);
          warn(a, WarningKind::Shadowed, t.where,
               fmt::format("transition \"{}\" never fires: the same test at line {} is checked "
                           "first and jumps",
                           t.written_as, at.line));
          break;
        }
      }
      // With a TIME the author chose the rate; without one the function may run at every step.
      if (t.exec != ExecMode::Never && t.jump.kind == Jump::Kind::None && !t.period)
        warn(a, WarningKind::ExecEveryCheck, t.where,
             fmt::format("transition \"{}\" has EXEC, no JPM and no TIME: its function runs at "
                         "every engine step its test is {} while maneuver \"{}\" is active (give "
                         "it a TIME to choose the rate)",
                         t.written_as, t.exec == ExecMode::WhenTrue ? "true" : "false", man.path));
    }
  }

  const MissionModel& m_;
  const Index n_;
  std::vector<Index> top_;
};

}  // namespace

Analysis analyse(const MissionModel& model) {
  return Analyser(model).run();
}

std::string format_warning(const Warning& w) {
  return support::escape_non_utf8(
      fmt::format("warning: {}:{}:{}: {}", w.where.file, w.where.line, w.where.column, w.message));
}

}  // namespace manobra::mission
