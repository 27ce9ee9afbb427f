// DOT and Mermaid export of a mission's graph.
#include "manobra/mission/graph.h"

#include <fmt/format.h>

#include <algorithm>

#include "manobra/mission/analysis.h"

namespace manobra::mission {
namespace {

/// Parameters as KEY="value" (a variable as KEY="$var"), defaults left out.
std::string params_text(std::span<const ParamBinding> params, const MissionModel& m) {
  std::string s;
  for (const auto& p : params) {
    if (p.defaulted) continue;
    if (p.variable != kNone)
      s += fmt::format(" {}=\"${}\"", p.name, m.variables[p.variable].name);
    else
      s += fmt::format(" {}=\"{}\"", p.name, p.literal);
  }
  return s;
}

std::string edge_label(const TransitionNode& t, const MissionModel& m, std::string_view nl) {
  std::string s = std::string(t.written_as) + params_text(m.params_of(t), m);
  if (t.period) s += fmt::format("{}every {} s", nl, seconds_text(*t.period));
  if (t.exec != ExecMode::Never) s += fmt::format("{}EXEC {}", nl, static_cast<int>(t.exec));
  return s;
}

/// The lines of a maneuver's node: its name, its actions, its EXEC-only transitions.
std::vector<std::string> node_lines(const Maneuver& man, const MissionModel& m) {
  std::vector<std::string> lines{std::string(man.name)};
  for (const Index a : m.actions_of(man)) {
    const ActionNode& act = m.actions[a];
    lines.push_back(std::string(act.written_as) + params_text(m.params_of(act), m));
  }
  for (const Index t : m.transitions_of(man)) {
    const TransitionNode& tr = m.transitions[t];
    if (tr.jump.kind != Jump::Kind::None) continue;
    lines.push_back(fmt::format("[{}]", edge_label(tr, m, ", ")));
  }
  return lines;
}

class Writer {
 public:
  Writer(const MissionModel& m, GraphFormat f)
      : m_(m), dot_(f == GraphFormat::Dot), reachable_(analyse(m).reachable) {}

  std::string run() {
    if (dot_)
      out_ +=
          "digraph mission {\n  rankdir=TB;\n  compound=true;\n  newrank=true;\n"
          "  node [shape=box, style=rounded, fontname=\"Helvetica\"];\n"
          "  edge [fontname=\"Helvetica\", fontsize=10];\n";
    else
      out_ += "flowchart TB\n";
    for (Index s = 0; s < m_.sequences.size(); ++s) {
      const Sequence& seq = m_.sequences[s];
      const std::string id = fmt::format("s{}", s);
      open_cluster(id, "sequence " + seq.name, 1, "dashed");
      list(seq.maneuvers, seq.init, id, 2);
      close_cluster(1);
    }
    if (abort_used_) {
      if (dot_)
        out_ += "  abort [label=\"ABORT\", shape=octagon, color=red, fontcolor=red];\n";
      else
        out_ += "  abort{{\"ABORT\"}}\n";
    }
    out_ += edges_;
    if (!dot_ && std::find(reachable_.begin(), reachable_.end(), false) != reachable_.end())
      out_ += "  classDef never stroke-dasharray: 5 5, color: #666\n";
    if (dot_) out_ += "}\n";
    return out_;
  }

 private:
  static std::string esc(std::string_view s, bool dot) {
    std::string r;
    for (const char c : s) {
      if (c == '\n') {
        r += dot ? "\\n" : "<br/>";
        continue;
      }
      if (dot && (c == '"' || c == '\\')) r += '\\';
      if (!dot && c == '"') {
        r += "#quot;";
        continue;
      }
      r += c;
    }
    return r;
  }
  std::string label(const std::vector<std::string>& lines) const {
    std::string r;
    for (std::size_t i = 0; i < lines.size(); ++i)
      r += (i ? (dot_ ? "\\n" : "<br/>") : "") + esc(lines[i], dot_);
    return r;
  }
  void indent(int n) { out_.append(static_cast<std::size_t>(2 * n), ' '); }
  void open_cluster(const std::string& id, const std::string& title, int depth,
                    std::string_view style) {
    indent(depth);
    if (!dot_) {
      out_ += fmt::format("subgraph {}[\"{}\"]\n", id, esc(title, false));
      return;
    }
    out_ += fmt::format("subgraph cluster_{} {{\n", id);
    indent(depth + 1);
    out_ += fmt::format("label=\"{}\";\n", esc(title, true));
    indent(depth + 1);
    out_ += fmt::format("style={};\n", style);
  }
  void close_cluster(int depth) {
    indent(depth);
    out_ += dot_ ? "}\n" : "end\n";
  }
  void point(const std::string& id, std::string_view what, int depth) {
    indent(depth);
    if (what == "start")
      out_ += dot_ ? fmt::format("{} [label=\"\", shape=point, width=0.15];\n", id)
                   : fmt::format("{}((start))\n", id);
    else
      out_ += dot_ ? fmt::format("{} [label=\"END\", shape=doublecircle, fontsize=9];\n", id)
                   : fmt::format("{}([END])\n", id);
  }
  void edge(const std::string& from, const std::string& to, const std::string& text,
            std::string_view extra = "") {
    if (dot_)
      edges_ += fmt::format("  {} -> {} [label=\"{}\"{}];\n", from, to, esc(text, true), extra);
    else if (text.empty())
      edges_ += fmt::format("  {} --> {}\n", from, to);
    else
      edges_ += fmt::format("  {} -->|\"{}\"| {}\n", from, esc(text, false), to);
  }

  /// One maneuver list: its start, its maneuvers (clusters for those with sub-maneuvers), END.
  void list(std::span<const Index> maneuvers, Index init, const std::string& id, int depth) {
    const std::string start = id + "_start";
    const std::string end = id + "_end";
    point(start, "start", depth);
    if (init != kNone) edge(start, fmt::format("m{}", init), "");
    bool end_used = false;
    for (const Index mi : maneuvers) {
      const Maneuver& man = m_.maneuvers[mi];
      bool nested = false;
      for (const Index a : m_.actions_of(man)) nested |= !m_.actions[a].sub_maneuvers.empty();
      if (nested) open_cluster(fmt::format("c{}", mi), std::string(man.name), depth, "solid");
      const int d = nested ? depth + 1 : depth;
      indent(d);
      // A maneuver that can never be entered is drawn dashed and grey, and says so.
      std::vector<std::string> lines = node_lines(man, m_);
      const bool never = mi < reachable_.size() && !reachable_[mi];
      if (never) lines.push_back("(never entered)");
      if (dot_)
        out_ +=
            fmt::format("m{} [label=\"{}\"{}];\n", mi, label(lines),
                        never ? ", style=\"rounded,dashed\", color=gray50, fontcolor=gray40" : "");
      else
        out_ += fmt::format("m{}[\"{}\"]{}\n", mi, label(lines), never ? ":::never" : "");
      for (const Index a : m_.actions_of(man)) {
        const ActionNode& act = m_.actions[a];
        if (act.sub_maneuvers.empty()) continue;
        const std::string aid = fmt::format("a{}", a);
        open_cluster(aid, std::string(act.written_as), d, "dotted");
        const auto subs = m_.sub_maneuvers_of(act);
        list(subs, subs[act.init], aid, d + 1);
        close_cluster(d);
      }
      if (nested) close_cluster(depth);
      for (const Index ti : m_.transitions_of(man)) {
        const TransitionNode& t = m_.transitions[ti];
        const std::string from = fmt::format("m{}", mi);
        switch (t.jump.kind) {
          case Jump::Kind::Maneuver:
            edge(from, fmt::format("m{}", t.jump.maneuver), edge_label(t, m_, dot_ ? "\n" : ", "));
            break;
          case Jump::Kind::End:
            end_used = true;
            edge(from, end, edge_label(t, m_, dot_ ? "\n" : ", "));
            break;
          case Jump::Kind::Abort:
            abort_used_ = true;
            edge(from, "abort", edge_label(t, m_, dot_ ? "\n" : ", "), ", color=red");
            break;
          case Jump::Kind::None:
            break;
        }
      }
    }
    if (end_used) point(end, "end", depth);
  }

  const MissionModel& m_;
  bool dot_;
  bool abort_used_ = false;
  std::vector<bool> reachable_;
  std::string out_;
  std::string edges_;
};

}  // namespace

std::string seconds_text(Micros micros) {
  std::string s = fmt::format("{}.{:06}", micros / kMicrosPerSecond, micros % kMicrosPerSecond);
  while (s.back() == '0') s.pop_back();
  if (s.back() == '.') s.pop_back();
  return s;
}

std::string mission_graph(const MissionModel& mission, GraphFormat format) {
  return Writer(mission, format).run();
}

}  // namespace manobra::mission
