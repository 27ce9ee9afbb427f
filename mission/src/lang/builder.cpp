// The builder's walk: each element as the parser hands it over, open containers as frames.
#include "builder.h"

#include <fmt/format.h>

#include <algorithm>

#include "manobra/mission/limits.h"

namespace manobra::mission::lang {
namespace {

using syntax::Kind;

std::string_view element_phrase(Kind k) {
  switch (k) {
    case Kind::Maneuver:
      return "a maneuver begins only at the top level, in a <MSEQ> or inside an action "
             "<MAC>…</MAC>, not inside a maneuver";
    case Kind::Action:
      return "an action stands only inside a maneuver, after <MMAN=…> and before </MMAN>";
    case Kind::Transition:
      return "a transition stands only inside a maneuver, before its </MMAN>";
    case Kind::Sequence:
      return "<MSEQ> stands only at the top level of a mission, outside any other element";
    default:
      return "this element cannot stand here";
  }
}

}  // namespace

void Builder::report(Code code, Location where, std::string message) {
  report_at(origin(), code, std::move(where), std::move(message));
}

void Builder::report_at(Origin origin, Code code, Location where, std::string message) {
  diagnostics_.report(origin, code, std::move(where), std::move(message));
}

void Builder::open(const syntax::Element& e, std::span<const syntax::Attribute> attrs) {
  take_parse_diagnostics();
  const Item it{e, attrs};
  // Each parser stops at its file's share; this bounds all files together (an LFILE is read
  // while the file around it is still being read), a file counted each time it is included.
  if (++total_elements_ > limits_.max_elements) {
    if (!elements_capped_)
      report(Code::CM, at(e.where),
             fmt::format("more than {} elements in the mission's files", limits_.max_elements));
    elements_capped_ = true;
    if (is_container(e.kind)) skip();
    return;
  }
  const Frame::Type parent = frames_.back().type;
  if (parent == Frame::Type::Skip) {
    if (is_container(e.kind)) skip();
    return;
  }
  if (parent == Frame::Type::Var) {  // the parser keeps only entries inside <VAR>
    if (e.kind == Kind::VarEntry) {
      ++ordinal_;
      variable(it);
    } else if (is_container(e.kind)) {
      skip();
    }
    return;
  }
  const Ctx ctx = frames_.back().inner;
  element(it, ctx);
}

void Builder::close() {
  take_parse_diagnostics();
  Frame f = std::move(frames_.back());
  frames_.pop_back();
  if (f.type == Frame::Type::Maneuver) {
    model_.maneuvers[f.node].actions = flush(open_actions_, f.mark);
    model_.maneuvers[f.node].transitions = flush(open_transitions_, f.mark2);
  } else if (f.type == Frame::Type::Action) {
    action_closed(f);
  }
}

void Builder::truncated() {
  frames_.back().truncated = true;
}

bool Builder::placed(const Item& it, const Ctx& ctx) {
  bool ok = true;
  switch (it.e.kind) {
    case Kind::Maneuver:
      ok = ctx.where != Where::Maneuver;
      break;
    case Kind::Action:
    case Kind::Transition:
      ok = ctx.where == Where::Maneuver;
      break;
    case Kind::Sequence:
      ok = ctx.where == Where::Top;
      break;
    default:
      break;
  }
  if (!ok) report(Code::LF, at(it.e.where), std::string(element_phrase(it.e.kind)));
  return ok;
}

void Builder::element(const Item& it, const Ctx& ctx) {
  const syntax::Element& e = it.e;
  // Every container opens a frame, so that its close() has one to end.
  if (e.misplaced) {
    if (is_container(e.kind)) skip();
    return;
  }
  ++ordinal_;
  if (!placed(it, ctx)) {
    if (is_container(e.kind)) skip();
    return;
  }
  switch (e.kind) {
    case Kind::Var: {
      Frame f;
      if (maneuver_created_)
        report(Code::AV, at(e.where),
               "variables cannot be declared once maneuvers are created: <VAR> blocks stand "
               "before the first <MMAN>");
      else if (ctx.where != Where::Top)
        report(Code::LF, at(e.where),
               "<VAR> stands only at the top level of a mission, before the first maneuver");
      else
        f.type = Frame::Type::Var;  // its entries are the variables
      push(f);
      return;
    }
    case Kind::VarEntry:
      return;  // the parser keeps entries inside <VAR> only
    case Kind::Maneuver:
      maneuver(it, ctx);
      return;
    case Kind::Action:
      action(it, ctx);
      return;
    case Kind::Transition:
      transition(it, ctx);
      return;
    case Kind::Include:
      include(it, ctx);
      return;
    case Kind::Sequence:
      sequence(it);
      return;
  }
}

void Builder::variable(const Item& it) {
  const syntax::Element& e = it.e;
  const syntax::Attribute* n = nullptr;
  const syntax::Attribute* type = nullptr;
  const syntax::Attribute* val = nullptr;
  for (const auto& a : it.attrs) {
    if (a.key == "N")
      n = &a;
    else if (a.key == "TYPE")
      type = &a;
    else if (a.key == "VAL")
      val = &a;
    else
      report(Code::LF, at(a.key_at),
             fmt::format("unknown attribute {} of a variable: it takes N, TYPE and VAL", a.key));
  }
  if (!n || !type || !val) {
    std::string missing;
    for (auto [attr, key] : {std::pair{n, "N"}, {type, "TYPE"}, {val, "VAL"}})
      if (!attr) missing += missing.empty() ? key : std::string(", ") + key;
    report(Code::LF, at(e.where),
           fmt::format("variable without {}: {{N=\"x\" TYPE=\"int\" "
                       "VAL=\"0\"}}",
                       missing));
    return;
  }
  const std::string_view name = n->value;
  if (name.empty() || name[0] == '$' || name.find_first_of(" \t") != std::string_view::npos) {
    report(Code::LF, at(n->value_at),
           fmt::format("invalid variable name \"{}\": not empty, no blanks, no leading $", name));
    return;
  }
  const auto vt = parse_var_type(type->value);
  if (!vt) {
    report(Code::AV, at(type->value_at),
           fmt::format("unknown TYPE \"{}\" of variable {} (types as in the table: int, unsigned "
                       "int, long int, float, double, …)",
                       type->value, name));
    return;
  }
  const ParsedValue pv = parse_value(*vt, val->value);
  if (!pv.value) {
    report(Code::AV, at(val->value_at),
           pv.error == ValueError::OutOfRange
               ? fmt::format("VAL \"{}\" of variable {} is out of the range of {}", val->value,
                             name, type->value)
               : fmt::format("VAL \"{}\" of variable {} is not a {} value", val->value, name,
                             is_integral(*vt) ? "whole-number" : "decimal"));
    return;
  }
  if (name == "CALL_LIMIT") {
    // The engine's call limit in seconds: 0 (none) or a time it can keep, never one it would
    // have to ignore.
    const double seconds = to_double(*pv.value);
    if (seconds != 0 && !(seconds >= limits::kMinSeconds && seconds <= limits::kMaxSeconds)) {
      report(Code::AV, at(val->value_at),
             fmt::format("VAL \"{}\" of CALL_LIMIT must be 0 (no limit) or from {} to {} seconds",
                         val->value, limits::kMinSeconds, limits::kMaxSeconds));
      return;
    }
  }
  if (auto it = variable_index_.find(name); it != variable_index_.end()) {
    const Variable& old = model_.variables[it->second];
    if (old.type != *vt || old.initial != *pv.value)
      report(Code::AV, at(n->value_at),
             fmt::format("variable {} redeclared as {} {} (declared {} {} at {}:{}:{})", name,
                         type->value, val->value, var_type_name(old.type),
                         format_value(old.type, old.initial), model_.files[old.where.file],
                         old.where.line, old.where.column));
    return;
  }
  variable_index_.emplace(name, static_cast<Index>(model_.variables.size()));
  model_.variables.push_back({std::string(name), *vt, *pv.value, ref(e.where)});
}

void Builder::only_head(const Item& it, std::string_view what) {
  for (const auto& a : it.attrs)
    report(
        Code::LF, at(a.key_at),
        fmt::format("unknown attribute {} of <{}>: {}", a.key, syntax::kind_tag(it.e.kind), what));
}

void Builder::maneuver(const Item& it, const Ctx& ctx) {
  const syntax::Element& e = it.e;
  only_head(it, "a maneuver takes only its name");
  if (ctx.depth + 1 > limits_.max_depth) {
    report(Code::CM, at(e.where),
           fmt::format("elements nested deeper than {} levels", limits_.max_depth));
    ++depth_cuts_;
    skip();
    return;
  }
  if (e.name.empty() || e.name.find('/') != std::string_view::npos)
    report(Code::LF, at(e.name_at),
           fmt::format("invalid maneuver name \"{}\": not empty and without '/'", e.name));
  else if (e.name == "END" || e.name == "ABORT")
    report(Code::LF, at(e.name_at),
           fmt::format("\"{}\" is a reserved jump target, not a maneuver name", e.name));
  maneuver_created_ = true;
  Index seq = ctx.sequence;
  if (ctx.where == Where::Top) {
    if (implicit_sequence_ == kNone) {
      implicit_sequence_ = static_cast<Index>(model_.sequences.size());
      model_.sequences.push_back({"main", {}, kNone, ref(e.where)});
      sequence_origin_.push_back(origin());
    }
    seq = implicit_sequence_;
  }
  const auto m = static_cast<Index>(model_.maneuvers.size());
  Maneuver man;
  man.name = texts_->add(e.name);
  man.sequence = seq;
  man.where = ref(e.where);
  if (ctx.where == Where::Action) {
    man.parent_action = ctx.action;
    const Maneuver& owner = model_.maneuvers[model_.actions[ctx.action].maneuver];
    man.depth = owner.depth + 1;
    man.path = texts_->join(owner.path, '/', e.name);
    open_subs_.push_back(m);
  } else {
    man.path = man.name;
    model_.sequences[seq].maneuvers.push_back(m);
  }
  model_.maneuvers.push_back(man);
  maneuver_origin_.push_back(origin());
  Frame f;
  f.type = Frame::Type::Maneuver;
  f.inner = {Where::Maneuver, seq, m, kNone, ctx.depth + 1};
  f.node = m;
  f.mark = open_actions_.size();
  f.mark2 = open_transitions_.size();
  push(std::move(f));
}

IndexRange Builder::flush(std::vector<Index>& stack, std::size_t mark) {
  const IndexRange r{static_cast<Index>(model_.lists.size()),
                     static_cast<Index>(stack.size() - mark)};
  model_.lists.insert(model_.lists.end(), stack.begin() + static_cast<std::ptrdiff_t>(mark),
                      stack.end());
  stack.resize(mark);
  return r;
}

void Builder::sequence(const Item& it) {
  const syntax::Element& e = it.e;
  const auto s = static_cast<Index>(model_.sequences.size());
  model_.sequences.push_back({std::string(e.name), {}, kNone, ref(e.where)});
  sequence_origin_.push_back(origin());
  if (e.name.empty()) report(Code::LF, at(e.name_at), "a sequence needs a name: <MSEQ=\"…\">");
  for (const auto& a : it.attrs) {
    if (a.key == "INIT")
      sequence_inits_.push_back({s, a.value, ref(a.value_at), origin()});
    else
      report(
          Code::LF, at(a.key_at),
          fmt::format("unknown attribute {} of <MSEQ>: a sequence takes its name and INIT", a.key));
  }
  Frame f;
  f.type = Frame::Type::Sequence;
  f.inner = {Where::Sequence, s, kNone, kNone, 1};
  push(std::move(f));
}

}  // namespace manobra::mission::lang
