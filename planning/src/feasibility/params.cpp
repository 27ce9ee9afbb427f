#include "feasibility/params.h"

#include <charconv>
#include <cmath>

namespace manobra::planning::feasibility {

const mission::ParamBinding* Params::find(std::string_view name) const {
  for (const auto& p : model_.params_of(action_))
    if (p.name == name) return &p;
  return nullptr;
}

bool Params::written(std::string_view name) const {
  const auto* p = find(name);
  return p != nullptr && !p->defaulted;
}

bool Params::dynamic(std::string_view name) const {
  const auto* p = find(name);
  return p != nullptr && p->variable != mission::kNone;
}

std::optional<std::string_view> Params::text(std::string_view name) const {
  const auto* p = find(name);
  if (p == nullptr || p->variable != mission::kNone) return std::nullopt;
  return p->literal;
}

std::optional<double> Params::number(std::string_view name) const {
  auto t = text(name);
  if (!t) return std::nullopt;
  const char* first = t->data();
  const char* last = first + t->size();
  if (first != last && *first == '+') ++first;
  double v = 0;
  const auto [ptr, ec] = std::from_chars(first, last, v);
  if (ec != std::errc() || ptr != last || !std::isfinite(v)) return std::nullopt;
  return v;
}

}  // namespace manobra::planning::feasibility
