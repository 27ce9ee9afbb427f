// Actions, transitions and their parameters, checked against the registered manifests.
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <type_traits>

#include "builder.h"
#include "numbers.h"

namespace manobra::mission::lang {
namespace {

std::size_t edit_distance(std::string_view a, std::string_view b) {
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diag = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t up = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diag + (a[i - 1] == b[j - 1] ? 0 : 1)});
      diag = up;
    }
  }
  return row[b.size()];
}

bool same_ignoring_case(std::string_view a, std::string_view b) {
  return a.size() == b.size() && std::equal(a.begin(), a.end(), b.begin(), [](char x, char y) {
           const auto lo = [](char c) { return c >= 'A' && c <= 'Z' ? char(c - 'A' + 'a') : c; };
           return lo(x) == lo(y);
         });
}

std::string hint(std::string_view name, const std::vector<std::string_view>& candidates) {
  const auto s = suggestion(name, candidates);
  return s.empty() ? std::string() : fmt::format(" (did you mean \"{}\"?)", s);
}

std::string fmt_bound(double v) {
  return fmt::format("{}", v);
}

std::string describe(const ParamSpec& s) {
  std::string d(param_type_name(s.type));
  if (!s.unit.empty()) d += ", " + s.unit;
  return d;
}

}  // namespace

std::string suggestion(std::string_view name, const std::vector<std::string_view>& candidates) {
  std::string_view best;
  std::size_t best_d = name.size() <= 3 ? 1 : 2;
  for (const auto c : candidates) {
    if (same_ignoring_case(name, c)) return std::string(c);
    const std::size_t d = edit_distance(name, c);
    if (d <= best_d && (best.empty() || d < best_d)) best = c, best_d = d;
  }
  return std::string(best);
}

template <class Entry, class Kind>
void Builder::adopt(Looked<Entry>& l, std::vector<Kind>& kinds) {
  l.written_view = texts_->add(l.written);
  if (!l.entry) return;
  const Entry& e = *l.entry;
  // Aliases share one kind and one copy of the names.
  for (Index k = 0; k < kinds.size(); ++k)
    if (kinds[k].name == e.name) l.kind = k;
  if (l.kind == kNone) {
    l.kind = static_cast<Index>(kinds.size());
    if constexpr (std::is_same_v<Entry, TransitionEntry>)
      kinds.push_back({e.name, e.factory, e.execute});
    else
      kinds.push_back({e.name, e.factory});
  }
  l.name_view = l.written == e.name ? l.written_view : texts_->add(e.name);
  for (const ParamSpec& p : e.params) {
    l.param_names.push_back(texts_->add(p.name));
    l.param_defaults.push_back(p.default_value ? texts_->add(*p.default_value)
                                               : std::string_view());
  }
}

const Builder::Looked<ActionEntry>& Builder::find_action(std::string_view name) {
  for (const auto& l : action_cache_)
    if (l->written == name) return *l;
  auto l = std::make_unique<Looked<ActionEntry>>();
  l->written = name;
  if (auto e = registry_.find_action(name)) l->entry = std::make_unique<ActionEntry>(std::move(*e));
  adopt(*l, model_.action_kinds);
  action_cache_.push_back(std::move(l));
  return *action_cache_.back();
}

const Builder::Looked<TransitionEntry>& Builder::find_transition(std::string_view name) {
  for (const auto& l : transition_cache_)
    if (l->written == name) return *l;
  auto l = std::make_unique<Looked<TransitionEntry>>();
  l->written = name;
  if (auto e = registry_.find_transition(name))
    l->entry = std::make_unique<TransitionEntry>(std::move(*e));
  adopt(*l, model_.transition_kinds);
  transition_cache_.push_back(std::move(l));
  return *transition_cache_.back();
}

bool Builder::check_literal(const syntax::Attribute& a, const ParamSpec& spec, const Owner& owner) {
  const auto bad = [&](std::string why) {
    report(Code::AV, at(a.value_at),
           fmt::format("parameter {} of {}: \"{}\" {}", a.key, owner, a.value, why));
    return false;
  };
  const auto in_range = [&](long double v) {
    if (spec.min && v < *spec.min) return bad(fmt::format("is below {}", fmt_bound(*spec.min)));
    if (spec.max && v > *spec.max) return bad(fmt::format("is above {}", fmt_bound(*spec.max)));
    return true;
  };
  switch (spec.type) {
    case ParamType::Integer: {
      const auto v = parse_integer(a.value);
      if (!v) return bad("is not a whole number");
      return in_range(static_cast<long double>(*v));
    }
    case ParamType::Number: {
      const auto v = parse_decimal(a.value);
      if (!v) return bad("is not a number");
      if (!(std::fabs(*v) <= std::numeric_limits<double>::max())) return bad("is out of range");
      return in_range(*v);
    }
    case ParamType::Bool:
      if (a.value == "0" || a.value == "1" || a.value == "true" || a.value == "false") return true;
      return bad("is not a bool (0, 1, true or false)");
    case ParamType::Choice:
      if (std::find(spec.choices.begin(), spec.choices.end(), a.value) != spec.choices.end())
        return true;
      return bad(fmt::format("is not one of {}", fmt::join(spec.choices, " ")));
    case ParamType::VarName:
      if (variable_index_.count(a.value)) return true;
      return bad("names no declared variable");
    case ParamType::Text:
      return true;
  }
  return true;
}

template <class Entry>
IndexRange Builder::bind(const Item& it, const Looked<Entry>* looked, const Owner& owner,
                         std::initializer_list<std::string_view> reserved) {
  const syntax::Element& e = it.e;
  const std::vector<ParamSpec>* specs = looked ? &looked->entry->params : nullptr;
  FlatVector<ParamBinding>& out = model_.params;
  const std::size_t first = out.size();
  std::vector<const syntax::Attribute*>& given = given_;
  given.assign(specs ? specs->size() : 0, nullptr);
  std::size_t k_given = 0;
  for (const auto& a : it.attrs) {
    if (std::find(reserved.begin(), reserved.end(), a.key) != reserved.end()) continue;
    const ParamSpec* spec = nullptr;
    if (specs) {
      const auto it = std::find_if(specs->begin(), specs->end(),
                                   [&](const ParamSpec& s) { return s.name == a.key; });
      if (it == specs->end()) {
        std::vector<std::string_view> names;
        for (const auto& s : *specs) names.push_back(s.name);
        std::vector<std::string> shown(names.begin(), names.end());
        report(Code::R, at(a.key_at),
               fmt::format("unknown parameter {} of {}{}; it takes {}", a.key, owner,
                           hint(a.key, names),
                           shown.empty() ? "none" : fmt::format("{}", fmt::join(shown, ", "))));
        continue;
      }
      spec = &*it;
      k_given = static_cast<std::size_t>(it - specs->begin());
      given[k_given] = &a;
    }
    const bool is_var = !a.value.empty() && a.value[0] == '$';
    Index var = kNone;
    if (is_var) {
      const auto it = variable_index_.find(a.value.substr(1));
      if (it == variable_index_.end()) {
        report(Code::AV, at(a.value_at),
               fmt::format("parameter {} of {}: undeclared variable {}", a.key, owner, a.value));
        continue;
      }
      var = it->second;
    }
    if (!spec) continue;  // unknown action or transition: already reported
    if (is_var) {
      const VarType vt = model_.variables[var].type;
      const bool fits =
          spec->type == ParamType::Text || spec->type == ParamType::Number ||
          ((spec->type == ParamType::Integer || spec->type == ParamType::Bool) && is_integral(vt));
      if (!fits) {
        report(Code::AV, at(a.value_at),
               spec->type == ParamType::VarName
                   ? fmt::format("parameter {} of {} names a variable: write {}=\"{}\" without $",
                                 a.key, owner, a.key, a.value.substr(1))
                   : fmt::format("parameter {} of {} takes {}; {} is {}", a.key, owner,
                                 param_type_name(spec->type), a.value, var_type_name(vt)));
        continue;
      }
    } else if (!check_literal(a, *spec, owner)) {
      continue;
    }
    ParamBinding b;
    b.name = looked->param_names[k_given];
    b.type = spec->type;
    if (!is_var) b.literal = texts_->add(a.value);
    b.variable = var;
    b.where = ref(a.key_at);
    out.push_back(b);
  }
  const auto range = [&] {
    return IndexRange{static_cast<Index>(first), static_cast<Index>(out.size() - first)};
  };
  if (!specs) return range();
  // Required parameters, and defaults, in manifest order after the written ones.
  for (std::size_t k = 0; k < specs->size(); ++k) {
    const ParamSpec& s = (*specs)[k];
    if (given[k]) continue;
    if (s.required) {
      report(Code::R, at(e.where),
             fmt::format("{} needs parameter {} ({})", owner, s.name, describe(s)));
    } else if (s.default_value) {
      ParamBinding b;
      b.name = looked->param_names[k];
      b.type = s.type;
      b.literal = looked->param_defaults[k];
      b.defaulted = true;
      b.where = ref(e.where);
      out.push_back(b);
    }
  }
  // Bindings in manifest order: the engine and the graph see them the same way every time.
  // Names are the manifest's own views, so a binding's position is found by identity.
  const auto pos = [&](const ParamBinding& b) {
    return std::find_if(looked->param_names.begin(), looked->param_names.end(),
                        [&](std::string_view n) { return n.data() == b.name.data(); }) -
           looked->param_names.begin();
  };
  std::stable_sort(out.begin() + static_cast<std::ptrdiff_t>(first), out.end(),
                   [&](const ParamBinding& x, const ParamBinding& y) { return pos(x) < pos(y); });
  return range();
}

void Builder::action(const Item& it, const Ctx& ctx) {
  const syntax::Element& e = it.e;
  if (ctx.depth + 1 > limits_.max_depth) {
    report(Code::CM, at(e.where),
           fmt::format("elements nested deeper than {} levels", limits_.max_depth));
    ++depth_cuts_;
    skip();
    return;
  }
  const Looked<ActionEntry>& looked = find_action(e.name);
  const ActionEntry* entry = looked.entry.get();
  const Owner owner{"action", e.name};
  if (!entry) {
    std::vector<std::string_view> names;
    for (const auto& a : registry_.actions()) {
      names.push_back(a.name);
      for (const auto& al : a.aliases) names.push_back(al);
    }
    report(Code::R, at(e.name_at),
           fmt::format("unknown action \"{}\"{}", e.name, hint(e.name, names)));
  }
  const Origin here = origin();
  const auto ai = static_cast<Index>(model_.actions.size());
  {
    ActionNode a;
    a.name = entry ? looked.name_view : looked.written_view;
    a.written_as = looked.written_view;
    a.kind = looked.kind;
    a.maneuver = ctx.maneuver;
    a.where = ref(e.where);
    a.params = bind(it, entry ? &looked : nullptr, owner, {"INIT"});
    model_.actions.push_back(a);
  }
  open_actions_.push_back(ai);

  Frame f;
  f.type = Frame::Type::Action;
  f.inner = {Where::Action, ctx.sequence, ctx.maneuver, ai, ctx.depth + 1};
  f.node = ai;
  f.mark = open_subs_.size();
  f.cuts = depth_cuts_;
  f.entry = entry;
  f.name = e.name;
  f.where = e.where;
  f.origin = here;
  for (const auto& a : it.attrs)
    if (a.key == "INIT") f.init = a;
  if (const auto& init = f.init) {
    const auto v = parse_integer(init->value);
    f.init_ok = v && *v >= 0 && init->value[0] != '+' && init->value[0] != '-';
    if (f.init_ok)
      f.init_value = *v;
    else
      report(Code::AV, at(init->value_at),
             fmt::format("INIT \"{}\" of {} is not a non-negative integer (sub-maneuvers count "
                         "from 0)",
                         init->value, owner));
  }
  push(std::move(f));  // its sub-maneuvers follow; action_closed() ends it
}

void Builder::action_closed(Frame& f) {
  const Owner owner{"action", f.name};
  const ActionEntry* entry = f.entry;
  const Origin here = f.origin;
  const auto& init = f.init;
  const std::int64_t init_value = f.init_value;
  model_.actions[f.node].sub_maneuvers = flush(open_subs_, f.mark);
  if (f.truncated || f.cuts != depth_cuts_) return;  // its sub-maneuvers were left out: reported

  ActionNode& a = model_.actions[f.node];
  const std::size_t n = a.sub_maneuvers.size();
  if (entry && !entry->holds_sub_maneuvers && n > 0) {
    report_at(here, Code::LF,
              model_.location(model_.maneuvers[model_.lists[a.sub_maneuvers.first]].where),
              fmt::format("{} holds no sub-maneuvers", owner));
    return;
  }
  const bool wants_init = init || (entry && entry->holds_sub_maneuvers);
  if (f.init_ok && wants_init && static_cast<std::size_t>(init_value) >= n) {
    report_at(here, Code::TJPM, init ? at(init->value_at) : at(f.where),
              n == 0 ? fmt::format("INIT {}: {} holds no sub-maneuver to start", init_value, owner)
                     : fmt::format("INIT {}: {} has {} sub-maneuver{} (0 to {})", init_value, owner,
                                   n, n == 1 ? "" : "s", n - 1));
    return;
  }
  a.init = static_cast<Index>(init_value);
}

void Builder::transition(const Item& it, const Ctx& ctx) {
  const syntax::Element& e = it.e;
  const Looked<TransitionEntry>& looked = find_transition(e.name);
  const TransitionEntry* entry = looked.entry.get();
  const Owner owner{"transition", e.name};
  if (!entry) {
    std::vector<std::string_view> names;
    for (const auto& t : registry_.transitions()) {
      names.push_back(t.name);
      for (const auto& al : t.aliases) names.push_back(al);
    }
    report(Code::R, at(e.name_at),
           fmt::format("unknown transition \"{}\"{}", e.name, hint(e.name, names)));
  }
  TransitionNode t;
  t.name = entry ? looked.name_view : looked.written_view;
  t.written_as = looked.written_view;
  t.kind = looked.kind;
  if (entry) t.exec = entry->default_exec;
  t.maneuver = ctx.maneuver;
  t.where = ref(e.where);
  t.params = bind(it, entry ? &looked : nullptr, owner, {"JPM", "TIME", "EXEC"});
  const syntax::Attribute* jpm = nullptr;
  const syntax::Attribute* exec = nullptr;
  for (const auto& a : it.attrs) {
    if (a.key == "JPM") jpm = &a;
    if (a.key == "EXEC") exec = &a;
    if (a.key != "TIME") continue;
    std::int64_t micros = 0;
    switch (parse_seconds(a.value, micros)) {
      case SecondsError::None:
        t.period = micros;
        break;
      case SecondsError::TooFine:
        report(Code::AV, at(a.value_at),
               fmt::format("TIME \"{}\" has more than 6 decimals: mission time counts "
                           "microseconds",
                           a.value));
        break;
      case SecondsError::TooLarge:
        report(Code::AV, at(a.value_at),
               fmt::format("TIME \"{}\" is too large (at most {} s)", a.value, kMaxSeconds));
        break;
      case SecondsError::Malformed:
      case SecondsError::NotPositive:
        report(Code::AV, at(a.value_at),
               fmt::format("TIME \"{}\" is not a positive number of seconds (e.g. TIME=\"0.5\")",
                           a.value));
        break;
    }
  }
  bool exec_known = entry != nullptr;
  if (exec) {
    exec_known = true;
    if (exec->value == "0" || exec->value == "1" || exec->value == "2") {
      t.exec = static_cast<ExecMode>(exec->value[0] - '0');
      if (t.exec != ExecMode::Never && entry && !entry->execute)
        report(Code::R, at(exec->value_at),
               fmt::format("EXEC {}: {} has no registered execute function", exec->value, owner));
    } else {
      exec_known = false;
      report(Code::AV, at(exec->value_at),
             fmt::format("EXEC \"{}\" is not 0, 1 or 2", exec->value));
    }
  }
  const auto ti = static_cast<Index>(model_.transitions.size());
  // done/failed name one action of their maneuver: known once the maneuver is complete.
  if (entry && (entry->name == "done" || entry->name == "failed"))
    for (const auto& a : it.attrs)
      if (a.key == "ACTION" && !a.value.empty() && a.value[0] != '$')
        action_refs_.push_back({ti, a.value, ref(a.value_at), origin()});
  if (jpm && (jpm->value == "END" || jpm->value == "ABORT"))  // reserved: nothing to resolve
    t.jump.kind = jpm->value == "END" ? Jump::Kind::End : Jump::Kind::Abort;
  else if (jpm)
    jumps_.push_back({ti, jpm->value, ref(jpm->value_at), origin()});
  else if (exec_known && t.exec == ExecMode::Never)
    report(Code::TJPM, at(e.where),
           fmt::format("{} has no JPM and executes nothing (EXEC 0): give JPM=\"maneuver\", END "
                       "or ABORT",
                       owner));
  model_.transitions.push_back(t);
  open_transitions_.push_back(ti);
}

}  // namespace manobra::mission::lang
