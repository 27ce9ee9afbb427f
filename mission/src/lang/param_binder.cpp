// The parameters of actions and transitions, checked against the registered manifests.
#include "param_binder.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <type_traits>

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

std::string fmt_bound(double v) {
  return fmt::format("{}", v);
}

std::string describe(const ParamSpec& s) {
  std::string d(param_type_name(s.type));
  if (!s.unit.empty()) d += ", " + s.unit;
  return d;
}

}  // namespace
}  // namespace manobra::mission::lang

namespace manobra::mission {

std::string suggestion(std::string_view name, const std::vector<std::string_view>& candidates) {
  std::string_view best;
  std::size_t best_d = name.size() <= 3 ? 1 : 2;
  for (const auto c : candidates) {
    if (lang::same_ignoring_case(name, c)) return std::string(c);
    const std::size_t d = lang::edit_distance(name, c);
    if (d <= best_d && (best.empty() || d < best_d)) best = c, best_d = d;
  }
  return std::string(best);
}

std::string did_you_mean(std::string_view name, const std::vector<std::string_view>& candidates) {
  const auto s = suggestion(name, candidates);
  return s.empty() ? std::string() : fmt::format(" (did you mean \"{}\"?)", s);
}

}  // namespace manobra::mission

namespace manobra::mission::lang {

void ParamBinder::report(const BindSite& site, Code code, syntax::Pos p, std::string message) {
  sink_.report(site.origin, code, {site.file_name, p.line, p.column}, std::move(message));
}

template <class Entry, class Kind>
void ParamBinder::adopt(Looked<Entry>& l, std::vector<Kind>& kinds) {
  l.written_view = texts_.add(l.written);
  if (!l.entry) return;
  const Entry& e = *l.entry;
  // Aliases share one kind and one copy of the names.
  for (Index k = 0; k < kinds.size(); ++k)
    if (kinds[k].name == e.name) l.kind = k;
  if (l.kind == kNone) {
    l.kind = static_cast<Index>(kinds.size());
    if constexpr (std::is_same_v<Entry, TransitionEntry>)
      kinds.push_back({e.name, e.factory, e.execute, e.watches_actions_only});
    else
      kinds.push_back({e.name, e.factory});
  }
  l.name_view = l.written == e.name ? l.written_view : texts_.add(e.name);
  for (const ParamSpec& p : e.params) {
    l.param_names.push_back(texts_.add(p.name));
    l.param_defaults.push_back(p.default_value ? texts_.add(*p.default_value) : std::string_view());
  }
}

const Looked<ActionEntry>& ParamBinder::find_action(std::string_view name) {
  for (const auto& l : action_cache_)
    if (l->written == name) return *l;
  auto l = std::make_unique<Looked<ActionEntry>>();
  l->written = name;
  if (auto e = registry_.find_action(name)) l->entry = std::make_unique<ActionEntry>(std::move(*e));
  adopt(*l, model_.action_kinds);
  action_cache_.push_back(std::move(l));
  return *action_cache_.back();
}

const Looked<TransitionEntry>& ParamBinder::find_transition(std::string_view name) {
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

bool ParamBinder::check_literal(const BindSite& site, const syntax::Attribute& a,
                                const ParamSpec& spec, const Owner& owner) {
  const auto bad = [&](std::string why) {
    report(site, Code::AV, a.value_at,
           fmt::format("parameter {} of {}: \"{}\" {}", a.key, owner, a.value, why));
    return false;
  };
  // In the precision the bounds are given in and the run reads the value in (double): a long
  // double "0.01" is below the double 0.01, and a documented minimum must be accepted.
  const auto in_range = [&](double v) {
    if (spec.min && v < *spec.min) return bad(fmt::format("is below {}", fmt_bound(*spec.min)));
    if (spec.max && v > *spec.max) return bad(fmt::format("is above {}", fmt_bound(*spec.max)));
    return true;
  };
  switch (spec.type) {
    case ParamType::Integer: {
      const auto v = parse_integer(a.value);
      if (!v) return bad("is not a whole number");
      return in_range(static_cast<double>(*v));
    }
    case ParamType::Number: {
      const auto v = parse_decimal(a.value);
      if (!v) return bad("is not a number");
      const auto d = static_cast<double>(*v);
      if (!(std::fabs(d) <= std::numeric_limits<double>::max())) return bad("is out of range");
      return in_range(d);
    }
    case ParamType::Bool:
      if (a.value == "0" || a.value == "1" || a.value == "true" || a.value == "false") return true;
      return bad("is not a bool (0, 1, true or false)");
    case ParamType::Choice:
      if (std::find(spec.choices.begin(), spec.choices.end(), a.value) != spec.choices.end())
        return true;
      return bad(fmt::format("is not one of {}", fmt::join(spec.choices, " ")));
    case ParamType::VarName:
      if (variables_.count(a.value)) return true;
      return bad("names no declared variable");
    case ParamType::Text:
      return true;
  }
  return true;
}

void ParamBinder::check_fits_variable(const BindSite& site, const std::vector<ParamSpec>& specs,
                                      const std::vector<const syntax::Attribute*>& given,
                                      const Owner& owner) {
  for (std::size_t k = 0; k < specs.size(); ++k) {
    const ParamSpec& s = specs[k];
    const syntax::Attribute* a = given[k];
    if (s.fits_variable_of.empty() || a == nullptr || a->value.starts_with('$')) continue;
    const auto j = std::find_if(specs.begin(), specs.end(),
                                [&](const ParamSpec& o) { return o.name == s.fits_variable_of; });
    if (j == specs.end()) continue;
    const syntax::Attribute* var_attr = given[static_cast<std::size_t>(j - specs.begin())];
    if (var_attr == nullptr) continue;
    const auto it = variables_.find(var_attr->value);
    const auto value = parse_decimal(a->value);
    if (it == variables_.end() || !value) continue;  // reported with the parameter itself
    // As the run would write it: integral types take integral values only, none wraps.
    const Variable& var = model_.variables[it->second];
    if (fit_to_type(var.type, Scalar(*value))) continue;
    report(site, Code::AV, a->value_at,
           fmt::format("parameter {} of {}: \"{}\" does not fit variable {} ({})", a->key, owner,
                       a->value, var.name, var_type_name(var.type)));
  }
}

template <class Entry>
IndexRange ParamBinder::bind(const BindSite& site, const Looked<Entry>* looked, const Owner& owner,
                             std::initializer_list<std::string_view> reserved) {
  const syntax::Element& e = site.element;
  const std::vector<ParamSpec>* specs = looked ? &looked->entry->params : nullptr;
  FlatVector<ParamBinding>& out = model_.params;
  const std::size_t first = out.size();
  std::vector<const syntax::Attribute*>& given = given_;
  given.assign(specs ? specs->size() : 0, nullptr);
  std::size_t k_given = 0;
  for (const auto& a : site.attrs) {
    if (std::find(reserved.begin(), reserved.end(), a.key) != reserved.end()) continue;
    const ParamSpec* spec = nullptr;
    if (specs) {
      const auto it = std::find_if(specs->begin(), specs->end(),
                                   [&](const ParamSpec& s) { return s.name == a.key; });
      if (it == specs->end()) {
        std::vector<std::string_view> names;
        for (const auto& s : *specs) names.push_back(s.name);
        std::vector<std::string> shown(names.begin(), names.end());
        report(site, Code::R, a.key_at,
               fmt::format("unknown parameter {} of {}{}; it takes {}", a.key, owner,
                           did_you_mean(a.key, names),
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
      const auto it = variables_.find(a.value.substr(1));
      if (it == variables_.end()) {
        report(site, Code::AV, a.value_at,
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
        report(site, Code::AV, a.value_at,
               spec->type == ParamType::VarName
                   ? fmt::format("parameter {} of {} names a variable: write {}=\"{}\" without $",
                                 a.key, owner, a.key, a.value.substr(1))
                   : fmt::format("parameter {} of {} takes {}; {} is {}", a.key, owner,
                                 param_type_name(spec->type), a.value, var_type_name(vt)));
        continue;
      }
    } else if (!check_literal(site, a, *spec, owner)) {
      continue;
    }
    ParamBinding b;
    b.name = looked->param_names[k_given];
    b.type = spec->type;
    if (!is_var) b.literal = texts_.add(a.value);
    b.variable = var;
    if (is_var && (spec->type == ParamType::Number || spec->type == ParamType::Integer)) {
      constexpr double kFinite = std::numeric_limits<double>::max();
      b.range = static_cast<Index>(model_.param_ranges.size());
      model_.param_ranges.push_back({spec->min.value_or(-kFinite), spec->max.value_or(kFinite)});
    }
    b.where = {site.file, a.key_at.line, a.key_at.column};
    out.push_back(b);
  }
  const auto range = [&] {
    return IndexRange{static_cast<Index>(first), static_cast<Index>(out.size() - first)};
  };
  if (!specs) return range();
  check_fits_variable(site, *specs, given, owner);
  // Required parameters, and defaults, in manifest order after the written ones.
  for (std::size_t k = 0; k < specs->size(); ++k) {
    const ParamSpec& s = (*specs)[k];
    if (given[k]) continue;
    if (s.required) {
      report(site, Code::R, e.where,
             fmt::format("{} needs parameter {} ({})", owner, s.name, describe(s)));
    } else if (s.default_value) {
      ParamBinding b;
      b.name = looked->param_names[k];
      b.type = s.type;
      b.literal = looked->param_defaults[k];
      b.defaulted = true;
      b.where = {site.file, e.where.line, e.where.column};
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

template IndexRange ParamBinder::bind(const BindSite&, const Looked<ActionEntry>*, const Owner&,
                                      std::initializer_list<std::string_view>);
template IndexRange ParamBinder::bind(const BindSite&, const Looked<TransitionEntry>*, const Owner&,
                                      std::initializer_list<std::string_view>);

}  // namespace manobra::mission::lang
