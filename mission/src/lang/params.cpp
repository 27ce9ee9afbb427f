// Actions, transitions and their parameters, checked against the registered manifests.
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>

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

const ActionEntry* Builder::find_action(std::string_view name) {
  for (const auto& [written, entry] : action_cache_)
    if (written == name) return entry.get();
  auto e = registry_.find_action(name);
  action_cache_.emplace_back(std::string(name),
                             e ? std::make_unique<ActionEntry>(std::move(*e)) : nullptr);
  return action_cache_.back().second.get();
}

const TransitionEntry* Builder::find_transition(std::string_view name) {
  for (const auto& [written, entry] : transition_cache_)
    if (written == name) return entry.get();
  auto e = registry_.find_transition(name);
  transition_cache_.emplace_back(std::string(name),
                                 e ? std::make_unique<TransitionEntry>(std::move(*e)) : nullptr);
  return transition_cache_.back().second.get();
}

bool Builder::check_literal(const syntax::File& f, const syntax::Attribute& a,
                            const ParamSpec& spec, const Owner& owner) {
  const auto bad = [&](std::string why) {
    report(Code::AV, at(f, a.value_at),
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

std::vector<ParamBinding> Builder::bind(const syntax::File& f, const syntax::Element& e,
                                        const std::vector<ParamSpec>* specs, const Owner& owner,
                                        std::initializer_list<std::string_view> reserved) {
  std::vector<ParamBinding> out;
  std::vector<const syntax::Attribute*>& given = given_;
  given.assign(specs ? specs->size() : 0, nullptr);
  if (specs) {
    // Exactly the room bindings can take: written parameters plus defaults (often none at all).
    std::size_t room = 0;
    for (const auto& a : f.attributes_of(e))
      room += std::find(reserved.begin(), reserved.end(), a.key) == reserved.end();
    for (const auto& s : *specs) room += s.default_value.has_value();
    if (room > 0) out.reserve(std::min(room, specs->size()));
  }
  for (const auto& a : f.attributes_of(e)) {
    if (std::find(reserved.begin(), reserved.end(), a.key) != reserved.end()) continue;
    const ParamSpec* spec = nullptr;
    if (specs) {
      const auto it = std::find_if(specs->begin(), specs->end(),
                                   [&](const ParamSpec& s) { return s.name == a.key; });
      if (it == specs->end()) {
        std::vector<std::string_view> names;
        for (const auto& s : *specs) names.push_back(s.name);
        std::vector<std::string> shown(names.begin(), names.end());
        report(Code::R, at(f, a.key_at),
               fmt::format("unknown parameter {} of {}{}; it takes {}", a.key, owner,
                           hint(a.key, names),
                           shown.empty() ? "none" : fmt::format("{}", fmt::join(shown, ", "))));
        continue;
      }
      spec = &*it;
      given[static_cast<std::size_t>(it - specs->begin())] = &a;
    }
    const bool is_var = !a.value.empty() && a.value[0] == '$';
    Index var = kNone;
    if (is_var) {
      const auto it = variable_index_.find(a.value.substr(1));
      if (it == variable_index_.end()) {
        report(Code::AV, at(f, a.value_at),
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
        report(Code::AV, at(f, a.value_at),
               spec->type == ParamType::VarName
                   ? fmt::format("parameter {} of {} names a variable: write {}=\"{}\" without $",
                                 a.key, owner, a.key, a.value.substr(1))
                   : fmt::format("parameter {} of {} takes {}; {} is {}", a.key, owner,
                                 param_type_name(spec->type), a.value, var_type_name(vt)));
        continue;
      }
    } else if (!check_literal(f, a, *spec, owner)) {
      continue;
    }
    ParamBinding b;
    b.name = spec->name;
    b.type = spec->type;
    if (!is_var) b.literal = a.value;
    b.variable = var;
    b.where = at(f, a.key_at);
    out.push_back(std::move(b));
  }
  if (!specs) return out;
  // Required parameters, and defaults, in manifest order after the written ones.
  for (std::size_t k = 0; k < specs->size(); ++k) {
    const ParamSpec& s = (*specs)[k];
    if (given[k]) continue;
    if (s.required) {
      report(Code::R, at(f, e.where),
             fmt::format("{} needs parameter {} ({})", owner, s.name, describe(s)));
    } else if (s.default_value) {
      ParamBinding b;
      b.name = s.name;
      b.type = s.type;
      b.literal = *s.default_value;
      b.defaulted = true;
      b.where = at(f, e.where);
      out.push_back(std::move(b));
    }
  }
  // Bindings in manifest order: the engine and the graph see them the same way every time.
  std::stable_sort(out.begin(), out.end(), [&](const ParamBinding& x, const ParamBinding& y) {
    const auto pos = [&](const std::string& n) {
      return std::find_if(specs->begin(), specs->end(),
                          [&](const ParamSpec& s) { return s.name == n; }) -
             specs->begin();
    };
    return pos(x.name) < pos(y.name);
  });
  return out;
}

void Builder::action(const syntax::File& f, const syntax::Element& e, const Ctx& ctx) {
  if (ctx.depth + 1 > limits_.max_depth) {
    report(Code::CM, at(f, e.where),
           fmt::format("elements nested deeper than {} levels", limits_.max_depth));
    ++depth_cuts_;
    return;
  }
  const ActionEntry* entry = find_action(e.name);
  const Owner owner{"action", e.name};
  if (!entry) {
    std::vector<std::string_view> names;
    for (const auto& a : registry_.actions()) {
      names.push_back(a.name);
      for (const auto& al : a.aliases) names.push_back(al);
    }
    report(Code::R, at(f, e.name_at),
           fmt::format("unknown action \"{}\"{}", e.name, hint(e.name, names)));
  }
  const Origin here = origin();
  const auto ai = static_cast<Index>(model_.actions.size());
  {
    ActionNode a;
    a.name = entry ? entry->name : std::string(e.name);
    a.written_as = e.name;
    if (entry) a.factory = entry->factory;
    a.maneuver = ctx.maneuver;
    a.where = at(f, e.where);
    a.params = bind(f, e, entry ? &entry->params : nullptr, owner, {"INIT"});
    model_.actions.push_back(std::move(a));
  }
  model_.maneuvers[ctx.maneuver].actions.push_back(ai);

  const syntax::Attribute* init = nullptr;
  for (const auto& a : f.attributes_of(e))
    if (a.key == "INIT") init = &a;
  bool init_ok = true;
  std::int64_t init_value = 0;
  if (init) {
    const auto v = parse_integer(init->value);
    init_ok = v && *v >= 0 && init->value[0] != '+' && init->value[0] != '-';
    if (init_ok)
      init_value = *v;
    else
      report(Code::AV, at(f, init->value_at),
             fmt::format("INIT \"{}\" of {} is not a non-negative integer (sub-maneuvers count "
                         "from 0)",
                         init->value, owner));
  }
  const std::size_t cuts = depth_cuts_;
  walk(f, f.children(e), {Where::Action, ctx.sequence, ctx.maneuver, ai, ctx.depth + 1});
  if (e.truncated || cuts != depth_cuts_) return;  // its sub-maneuvers were left out: reported

  ActionNode& a = model_.actions[ai];
  const std::size_t n = a.sub_maneuvers.size();
  if (entry && !entry->holds_sub_maneuvers && n > 0) {
    report_at(here, Code::LF, model_.maneuvers[a.sub_maneuvers[0]].where,
              fmt::format("{} holds no sub-maneuvers", owner));
    return;
  }
  const bool wants_init = init || (entry && entry->holds_sub_maneuvers);
  if (init_ok && wants_init && static_cast<std::size_t>(init_value) >= n) {
    report_at(here, Code::TJPM, init ? at(f, init->value_at) : at(f, e.where),
              n == 0 ? fmt::format("INIT {}: {} holds no sub-maneuver to start", init_value, owner)
                     : fmt::format("INIT {}: {} has {} sub-maneuver{} (0 to {})", init_value, owner,
                                   n, n == 1 ? "" : "s", n - 1));
    return;
  }
  a.init = static_cast<Index>(init_value);
}

void Builder::transition(const syntax::File& f, const syntax::Element& e, const Ctx& ctx) {
  const TransitionEntry* entry = find_transition(e.name);
  const Owner owner{"transition", e.name};
  if (!entry) {
    std::vector<std::string_view> names;
    for (const auto& t : registry_.transitions()) {
      names.push_back(t.name);
      for (const auto& al : t.aliases) names.push_back(al);
    }
    report(Code::R, at(f, e.name_at),
           fmt::format("unknown transition \"{}\"{}", e.name, hint(e.name, names)));
  }
  TransitionNode t;
  t.name = entry ? entry->name : std::string(e.name);
  t.written_as = e.name;
  if (entry) {
    t.factory = entry->factory;
    t.execute = entry->execute;
    t.exec = entry->default_exec;
  }
  t.maneuver = ctx.maneuver;
  t.where = at(f, e.where);
  t.params = bind(f, e, entry ? &entry->params : nullptr, owner, {"JPM", "TIME", "EXEC"});
  const syntax::Attribute* jpm = nullptr;
  const syntax::Attribute* exec = nullptr;
  for (const auto& a : f.attributes_of(e)) {
    if (a.key == "JPM") jpm = &a;
    if (a.key == "EXEC") exec = &a;
    if (a.key != "TIME") continue;
    std::int64_t micros = 0;
    switch (parse_seconds(a.value, micros)) {
      case SecondsError::None:
        t.period = micros;
        break;
      case SecondsError::TooFine:
        report(Code::AV, at(f, a.value_at),
               fmt::format("TIME \"{}\" has more than 6 decimals: mission time counts "
                           "microseconds",
                           a.value));
        break;
      case SecondsError::TooLarge:
        report(Code::AV, at(f, a.value_at),
               fmt::format("TIME \"{}\" is too large (at most {} s)", a.value, kMaxSeconds));
        break;
      case SecondsError::Malformed:
      case SecondsError::NotPositive:
        report(Code::AV, at(f, a.value_at),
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
        report(Code::R, at(f, exec->value_at),
               fmt::format("EXEC {}: {} has no registered execute function", exec->value, owner));
    } else {
      exec_known = false;
      report(Code::AV, at(f, exec->value_at),
             fmt::format("EXEC \"{}\" is not 0, 1 or 2", exec->value));
    }
  }
  const auto ti = static_cast<Index>(model_.transitions.size());
  // done/failed name one action of their maneuver: known once the maneuver is complete.
  if (entry && (entry->name == "done" || entry->name == "failed"))
    for (const auto& a : f.attributes_of(e))
      if (a.key == "ACTION" && !a.value.empty() && a.value[0] != '$')
        action_refs_.push_back({ti, a.value, at(f, a.value_at), origin()});
  if (jpm)
    jumps_.push_back({ti, jpm->value, at(f, jpm->value_at), origin()});
  else if (exec_known && t.exec == ExecMode::Never)
    report(Code::TJPM, at(f, e.where),
           fmt::format("{} has no JPM and executes nothing (EXEC 0): give JPM=\"maneuver\", END "
                       "or ABORT",
                       owner));
  model_.transitions.push_back(std::move(t));
  model_.maneuvers[ctx.maneuver].transitions.push_back(ti);
}

}  // namespace manobra::mission::lang
