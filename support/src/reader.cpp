#include "manobra/support/reader.h"

#include <fmt/format.h>
#include <yaml-cpp/yaml.h>

#include <cmath>

namespace manobra::support {

namespace fs = std::filesystem;

std::optional<double> decode_number(std::string_view scalar) {
  double v = 0;
  if (!YAML::convert<double>::decode(YAML::Node(std::string(scalar)), v)) return std::nullopt;
  return v;
}

std::optional<bool> decode_boolean(std::string_view scalar) {
  bool v = false;
  if (!YAML::convert<bool>::decode(YAML::Node(std::string(scalar)), v)) return std::nullopt;
  return v;
}

void Reader::error(Mark at, std::string message) {
  errors_.push_back({file_, at.line, at.column, std::move(message)});
}

void Reader::add(LocatedErrors errors) {
  for (auto& e : errors) errors_.push_back(std::move(e));
}

bool Reader::check_keys(const Node& map, const std::vector<std::string_view>& allowed,
                        std::string_view what) {
  bool ok = true;
  for (const auto& kv : map.entries()) {
    const std::string& key = kv.key.scalar();
    bool known = false;
    std::string list;
    for (const auto a : allowed) {
      known = known || a == key;
      list += fmt::format("{}{}", list.empty() ? "" : ", ", a);
    }
    if (!known) {
      error(kv.key, fmt::format("unknown key \"{}\" in {} (known: {})", key, what, list));
      ok = false;
    }
  }
  return ok;
}

std::optional<std::string> Reader::text(const Node& n, std::string_view what) {
  if (!n.is_scalar() || n.scalar().empty()) {
    error(n, fmt::format("{} must be a non-empty text", what));
    return std::nullopt;
  }
  return n.scalar();
}

std::optional<double> Reader::number(const Node& n, std::string_view what) {
  std::optional<double> v = n.is_scalar() ? decode_number(n.scalar()) : std::nullopt;
  if (!v || !std::isfinite(*v)) {
    error(n, fmt::format("{} must be a number", what));
    return std::nullopt;
  }
  return v;
}

std::optional<double> Reader::positive(const Node& n, std::string_view what) {
  const auto v = number(n, what);
  if (v && *v <= 0) {
    error(n, fmt::format("{} must be greater than 0 (got {})", what, n.scalar()));
    return std::nullopt;
  }
  return v;
}

std::optional<bool> Reader::boolean(const Node& n, std::string_view what) {
  std::optional<bool> v = n.is_scalar() ? decode_boolean(n.scalar()) : std::nullopt;
  if (!v) error(n, fmt::format("{} must be true or false", what));
  return v;
}

std::optional<std::uint64_t> Reader::unsigned_int(const Node& n, std::string_view what) {
  const std::string s = n.is_scalar() ? n.scalar() : std::string();
  std::uint64_t v = 0;
  std::size_t used = 0;
  bool ok = !s.empty() && s.find_first_not_of("0123456789") == std::string::npos;
  if (ok) {
    try {
      v = std::stoull(s, &used);
    } catch (const std::exception&) {
      ok = false;
    }
  }
  if (!ok || used != s.size()) {
    error(n, fmt::format("{} must be a whole number ≥ 0 (got \"{}\")", what, s));
    return std::nullopt;
  }
  return v;
}

std::vector<std::string> Reader::texts(const Node& n, std::string_view what) {
  std::vector<std::string> out;
  if (n.is_scalar()) {
    if (auto t = text(n, what)) out.push_back(*t);
    return out;
  }
  if (!n.is_sequence()) {
    error(n, fmt::format("{} must be a text or a list of texts", what));
    return out;
  }
  const std::string entry = fmt::format("{} entry", what);
  for (const auto& item : n.items())
    if (auto t = text(item, entry)) out.push_back(*t);
  return out;
}

std::optional<std::vector<double>> Reader::numbers(const Node& n, std::size_t count,
                                                   std::string_view what, std::string_view form) {
  if (!n.is_sequence() || n.size() != count) {
    error(n, fmt::format("{} must be a list of {} numbers [{}]", what, count, form));
    return std::nullopt;
  }
  std::vector<double> out;
  const std::string each = fmt::format("each number of {}", what);
  for (const auto& item : n.items()) {
    auto v = number(item, each);
    if (!v) return std::nullopt;
    out.push_back(*v);
  }
  return out;
}

std::optional<std::string> Reader::existing_file(const Node& n, std::string_view what) {
  const auto t = text(n, what);
  if (!t) return std::nullopt;
  fs::path p(*t);
  if (p.is_relative()) p = base_ / p;
  p = p.lexically_normal();
  std::error_code ec;
  if (!fs::is_regular_file(p, ec)) {
    error(n, fmt::format("{} \"{}\": no such file ({})", what, *t, p.string()));
    return std::nullopt;
  }
  return p.string();
}

}  // namespace manobra::support
