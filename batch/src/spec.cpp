// The spec file: top level, located errors and scalar readers.
#include "manobra/batch/spec.h"

#include <fmt/format.h>

#include <fstream>
#include <set>
#include <sstream>

#include "spec_detail.h"

namespace manobra::batch {

namespace fs = std::filesystem;

std::uint64_t fnv1a(std::string_view bytes) {
  std::uint64_t h = 0xcbf29ce484222325ull;
  for (const unsigned char c : bytes) {
    h ^= c;
    h *= 0x100000001b3ull;
  }
  return h;
}

std::string hex64(std::uint64_t v) {
  return fmt::format("{:016x}", v);
}

std::string format_error(const SpecError& e) {
  if (e.line <= 0) return fmt::format("{}: {}", e.file, e.message);
  return fmt::format("{}:{}:{}: {}", e.file, e.line, e.column, e.message);
}

namespace detail {

void SpecReader::error(const YAML::Mark& at, std::string message) {
  if (at.is_null())
    errors.push_back({file, 0, 0, std::move(message)});
  else
    errors.push_back({file, at.line + 1, at.column + 1, std::move(message)});
}

void SpecReader::error(const YAML::Node& at, std::string message) {
  error(at.Mark(), std::move(message));
}

void SpecReader::check_keys(const YAML::Node& map, const std::vector<std::string>& allowed,
                            const std::string& what) {
  for (const auto& kv : map) {
    const auto key = kv.first.Scalar();
    bool ok = false;
    for (const auto& a : allowed) ok = ok || a == key;
    if (!ok) {
      std::string list;
      for (const auto& a : allowed) list += (list.empty() ? "" : ", ") + a;
      error(kv.first, fmt::format("unknown key \"{}\" in {} (known: {})", key, what, list));
    }
  }
}

std::optional<std::string> SpecReader::text(const YAML::Node& n, const std::string& what) {
  if (!n.IsScalar() || n.Scalar().empty()) {
    error(n, fmt::format("{} must be a non-empty text", what));
    return std::nullopt;
  }
  return n.Scalar();
}

std::optional<double> SpecReader::number(const YAML::Node& n, const std::string& what) {
  double v = 0;
  if (!n.IsScalar() || !YAML::convert<double>::decode(n, v) || !std::isfinite(v)) {
    error(n, fmt::format("{} must be a number", what));
    return std::nullopt;
  }
  return v;
}

std::optional<double> SpecReader::positive(const YAML::Node& n, const std::string& what) {
  const auto v = number(n, what);
  if (v && *v <= 0) {
    error(n, fmt::format("{} must be greater than 0 (got {})", what, n.Scalar()));
    return std::nullopt;
  }
  return v;
}

std::optional<bool> SpecReader::boolean(const YAML::Node& n, const std::string& what) {
  bool v = false;
  if (!n.IsScalar() || !YAML::convert<bool>::decode(n, v)) {
    error(n, fmt::format("{} must be true or false", what));
    return std::nullopt;
  }
  return v;
}

std::optional<std::uint64_t> SpecReader::unsigned_int(const YAML::Node& n,
                                                      const std::string& what) {
  const std::string s = n.IsScalar() ? n.Scalar() : std::string();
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

std::vector<std::string> SpecReader::texts(const YAML::Node& n, const std::string& what) {
  std::vector<std::string> out;
  if (n.IsScalar()) {
    if (auto t = text(n, what)) out.push_back(*t);
    return out;
  }
  if (!n.IsSequence()) {
    error(n, fmt::format("{} must be a text or a list of texts", what));
    return out;
  }
  for (const auto& item : n)
    if (auto t = text(item, what + " entry")) out.push_back(*t);
  return out;
}

std::optional<std::string> SpecReader::existing_file(const YAML::Node& n, const std::string& what) {
  const auto t = text(n, what);
  if (!t) return std::nullopt;
  fs::path p(*t);
  if (p.is_relative()) p = base / p;
  p = p.lexically_normal();
  std::error_code ec;
  if (!fs::is_regular_file(p, ec)) {
    error(n, fmt::format("{} \"{}\": no such file ({})", what, *t, p.string()));
    return std::nullopt;
  }
  return p.string();
}

}  // namespace detail

SpecResult parse_spec(std::string_view text, const std::string& file, const fs::path& base_dir) {
  detail::SpecReader r{file, fs::absolute(base_dir).lexically_normal(), {}};
  YAML::Node root;
  try {
    root = YAML::Load(std::string(text));
  } catch (const YAML::Exception& e) {
    r.error(e.mark, e.msg);
    return tl::unexpected(r.errors);
  }
  if (!root.IsMap()) {
    r.error(root, "a spec is a map with a \"cases\" list (and optional \"defaults\")");
    return tl::unexpected(r.errors);
  }
  r.check_keys(root, {"name", "defaults", "cases"}, "the spec");
  Case defaults;
  if (root["defaults"]) {
    if (!root["defaults"].IsMap())
      r.error(root["defaults"], "\"defaults\" must be a map of case settings");
    else
      defaults = detail::parse_case(r, root["defaults"], defaults, true);
  }
  Spec spec;
  spec.file = file;
  spec.hash = fnv1a(text);
  const auto cases = root["cases"];
  if (!cases) {
    r.error(root, "the spec has no \"cases\" list");
  } else if (!cases.IsSequence() || cases.size() == 0) {
    r.error(cases, "\"cases\" must be a non-empty list of cases");
  } else {
    std::set<std::string> names;
    for (const auto& node : cases) {
      if (!node.IsMap()) {
        r.error(node, "a case must be a map (with at least \"mission\")");
        continue;
      }
      const std::size_t before = r.errors.size();
      Case c = detail::parse_case(r, node, defaults, false);
      if (r.errors.size() != before) continue;
      if (!names.insert(c.name).second) {
        r.error(node["name"] ? node["name"] : node,
                fmt::format("case name \"{}\" is used twice", c.name));
        continue;
      }
      spec.cases.push_back(std::move(c));
    }
  }
  if (!r.errors.empty()) return tl::unexpected(r.errors);
  return spec;
}

SpecResult load_spec(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) return tl::unexpected(std::vector<SpecError>{{file.string(), 0, 0, "cannot read"}});
  std::stringstream ss;
  ss << in.rdbuf();
  return parse_spec(ss.str(), file.string(), file.parent_path().empty() ? "." : file.parent_path());
}

}  // namespace manobra::batch
