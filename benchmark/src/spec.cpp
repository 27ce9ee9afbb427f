// The bench spec file: YAML or JSON, located errors (support's reader does the scalars).
#include "manobra/benchmark/spec.h"

#include <fmt/format.h>

#include <algorithm>
#include <set>

#include "manobra/planning/planners.h"
#include "manobra/support/files.h"
#include "manobra/support/limits.h"
#include "manobra/support/reader.h"
#include "manobra/support/text.h"

namespace manobra::benchmark {

namespace fs = std::filesystem;
using planning::find_planner;
using planning::planner_names;
using support::Node;
using support::Reader;

namespace {

support::Mark place(const Node& n) {
  return n.mark();
}

bool good_name(const std::string& s) {
  if (s.empty()) return false;
  for (const char c : s)
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '.' || c == '-'))
      return false;
  return true;
}

std::string join(const std::vector<std::string>& v) {
  return support::join(v, ", ");
}

/// The start as text: "x,y,z[,yaw]" from a list, or a named point / pose text from a scalar.
std::optional<std::string> start_text(Reader& r, const Node& n) {
  if (n.is_sequence()) {
    if (n.size() != 3 && n.size() != 4) {
      r.error(n, "start must be [x, y, z] or [x, y, z, yaw] (yaw in degrees)");
      return std::nullopt;
    }
    std::string s;
    for (const auto& item : n.items()) {
      const auto v = r.number(item, "a start coordinate");
      if (!v) return std::nullopt;
      s += (s.empty() ? "" : ",") + item.scalar();
    }
    return s;
  }
  return r.text(n, "start");
}

std::optional<Problem> parse_problem(Reader& r, const Node& node) {
  const std::size_t before = r.errors().size();
  r.check_keys(node,
               {"name", "map", "if_present", "vehicle", "start", "action", "params", "checker"},
               "a problem");
  Problem p;
  p.where = place(node);
  if (node["name"]) {
    if (auto t = r.text(node["name"], "the problem name")) {
      p.name = *t;
      if (!good_name(p.name))
        r.error(node["name"], fmt::format("problem name \"{}\": use letters, digits, _ . -", *t));
    }
  } else {
    r.error(node, "a problem needs a \"name\"");
  }
  if (node["if_present"])
    if (auto b = r.boolean(node["if_present"], "if_present")) p.if_present = *b;
  if (node["checker"])
    if (auto t = r.text(node["checker"], "checker")) {
      bool known = false;
      for (const Checker k : {Checker::Field, Checker::Fcl, Checker::OmplFcl}) {
        if (*t == to_string(k)) p.checker = k, known = true;
      }
      if (!known)
        r.error(node["checker"],
                fmt::format("checker \"{}\": use field (the default), fcl or ompl-fcl", *t));
    }
  if (!node["map"]) {
    r.error(node, "a problem needs a \"map\" (an OctoMap .bt file)");
  } else if (auto t = r.text(node["map"], "map")) {
    p.map_where = place(node["map"]);
    fs::path m(*t);
    if (m.is_relative()) m = r.base() / m;
    p.map = m.lexically_normal().string();
    std::error_code ec;
    if (!p.if_present && !fs::is_regular_file(p.map, ec))
      r.error(node["map"], fmt::format("map \"{}\": no such file ({})", *t, p.map));
  }
  if (node["vehicle"]) {
    if (auto t = r.text(node["vehicle"], "vehicle")) {
      p.vehicle = *t;
      const bool path_like =
          t->find('/') != std::string::npos || t->find(".yaml") != std::string::npos;
      if (path_like) {
        if (auto f = r.existing_file(node["vehicle"], "vehicle")) p.vehicle = *f;
      }
    }
  }
  if (!node["start"]) {
    r.error(node, "a problem needs a \"start\" ([x, y, z, yaw°] or a named point of the map)");
  } else if (auto s = start_text(r, node["start"])) {
    p.start = *s;
    p.start_where = place(node["start"]);
  }
  const auto actions = bench_actions();
  const std::vector<std::string>* allowed = nullptr;
  if (node["action"]) {
    if (auto t = r.text(node["action"], "action")) {
      p.action = *t;
    }
  }
  std::vector<std::string> names;
  for (const auto& [name, keys] : actions) {
    names.push_back(name);
    if (name == p.action) allowed = &keys;
  }
  if (allowed == nullptr) {
    r.error(node["action"] ? node["action"] : node,
            fmt::format("unknown action \"{}\" (known: {})", p.action, join(names)));
  }
  if (const auto& params = node["params"]) {
    if (!params.is_map()) {
      r.error(params, "params must be a map of action parameters (KEY: value)");
    } else {
      for (const auto& kv : params.entries()) {
        const std::string key = kv.key.scalar();
        if (allowed && std::find(allowed->begin(), allowed->end(), key) == allowed->end()) {
          r.error(kv.key, fmt::format("{} has no parameter \"{}\" (known: {})", p.action, key,
                                      join(*allowed)));
          continue;
        }
        const auto v =
            key == "TARGET" ? r.text(kv.value, key) : [&]() -> std::optional<std::string> {
          if (!r.number(kv.value, key)) return std::nullopt;
          return kv.value.scalar();
        }();
        if (v) p.params.push_back({key, *v, place(kv.value)});
      }
    }
  }
  if (p.action == "straight" && allowed) {
    bool has = false;
    for (const auto& a : p.params) has = has || a.key == "LENGTH";
    if (!has) r.error(node["params"] ? node["params"] : node, "straight needs LENGTH");
  }
  if (r.errors().size() != before) return std::nullopt;
  return p;
}

std::optional<PlannerConfig> parse_planner(Reader& r, const Node& node) {
  const std::size_t before = r.errors().size();
  PlannerConfig c;
  c.where = place(node);
  if (node.is_scalar()) {
    if (auto t = r.text(node, "a planner")) c.planner = c.name = *t;
  } else if (!node.is_map()) {
    r.error(node, "a planner is a name or a map {planner: NAME, name: LABEL, settings: {…}}");
  } else {
    r.check_keys(node, {"planner", "name", "settings"}, "a planner");
    if (!node["planner"])
      r.error(node, "a planner entry needs \"planner\" (an OMPL planner name)");
    else if (auto t = r.text(node["planner"], "planner"))
      c.planner = c.name = *t;
    if (node["name"])
      if (auto t = r.text(node["name"], "the planner's name")) {
        c.name = *t;
        if (!good_name(c.name))
          r.error(node["name"], fmt::format("planner name \"{}\": use letters, digits, _ . -", *t));
      }
    if (const auto& s = node["settings"]) {
      if (!s.is_map()) {
        r.error(s, "settings must be a map of OMPL planner parameters (range: 2 …)");
      } else {
        for (const auto& kv : s.entries())
          if (auto v = r.text(kv.value, kv.key.scalar()))
            c.settings.push_back({kv.key.scalar(), *v, place(kv.key)});
      }
    }
  }
  if (r.errors().size() != before) return std::nullopt;
  return c;
}

}  // namespace

std::vector<std::pair<std::string, std::vector<std::string>>> bench_actions() {
  return {{"goto", {"X", "Y", "Z", "YAW", "TARGET"}},
          {"straight", {"LENGTH", "CLIMB", "MAX_DEVIATION"}},
          {"curve", {"ANGLE", "RADIUS"}},
          {"tunnel", {"LENGTH", "X", "Y", "Z", "TARGET", "CLEARANCE_WEIGHT"}}};
}

std::string_view to_string(Checker checker) {
  switch (checker) {
    case Checker::Fcl:
      return "fcl";
    case Checker::OmplFcl:
      return "ompl-fcl";
    case Checker::Field:
      break;
  }
  return "field";
}

std::string seed_name(const Problem& problem) {
  std::string suffix = "_" + std::string(to_string(problem.checker));
  std::replace(suffix.begin(), suffix.end(), '-', '_');
  const std::string& n = problem.name;
  const bool named = n.size() > suffix.size() && n.ends_with(suffix);
  return named ? n.substr(0, n.size() - suffix.size()) : n;
}

std::uint32_t run_seed(std::uint32_t seed, std::string_view problem, std::string_view planner,
                       unsigned run) {
  const std::string key = fmt::format("{}\n{}\n{}\n{}", seed, problem, planner, run);
  const std::uint64_t h = support::fnv1a(key);
  const auto s = static_cast<std::uint32_t>(h ^ (h >> 32));
  return s == 0 ? 1u : s;
}

SpecResult parse_bench_spec(std::string_view text, const std::string& file,
                            const fs::path& base_dir) {
  Reader r(file, fs::absolute(base_dir).lexically_normal());
  auto tree = support::parse_tree(text, file);
  if (!tree) return tl::unexpected(tree.error());
  const Node& root = *tree;
  if (!root.is_map()) {
    r.error(root, "a bench spec is a map with \"problems\" and \"planners\" lists");
    return tl::unexpected(r.take_errors());
  }
  r.check_keys(root,
               {"name", "seed", "runs", "time_limit", "memory_limit", "budget", "simplify",
                "plugins", "problems", "planners"},
               "the bench spec");
  Spec spec;
  spec.file = file;
  spec.name = fs::path(file).stem().string();
  if (root["name"])
    if (auto t = r.text(root["name"], "name")) {
      spec.name = *t;
      if (!good_name(*t))
        r.error(root["name"], fmt::format("name \"{}\": use letters, digits, _ . -", *t));
    }
  if (root["seed"])
    if (auto v = r.unsigned_int(root["seed"], "seed")) {
      if (*v == 0 || *v > 0xffffffffu)
        r.error(root["seed"],
                "seed must be between 1 and 4294967295 (OMPL's seeds are 32-bit, not 0)");
      else
        spec.seed = static_cast<std::uint32_t>(*v);
    }
  if (root["runs"])
    if (auto v = r.unsigned_int(root["runs"], "runs")) {
      if (*v == 0 || *v > 100000)
        r.error(root["runs"], "runs must be between 1 and 100000");
      else
        spec.runs = static_cast<unsigned>(*v);
    }
  // Beyond the upper bounds the budgets (time_limit × 100 000 checks), the wall limit or the
  // address-space bytes would overflow.
  if (root["time_limit"])
    if (auto v = r.positive(root["time_limit"], "time_limit")) {
      if (*v > support::kMaxSeconds)
        r.error(root["time_limit"], "time_limit must be at most 1e9 s");
      else
        spec.time_limit = *v;
    }
  if (root["memory_limit"])
    if (auto v = r.positive(root["memory_limit"], "memory_limit")) {
      if (*v < 64 || *v > static_cast<double>(support::kMaxMemoryMib))
        r.error(root["memory_limit"], "memory_limit is in MiB and must be from 64 to 1073741824");
      else
        spec.memory_limit_mib = *v;
    }
  if (root["simplify"])
    if (auto b = r.boolean(root["simplify"], "simplify")) spec.simplify = *b;
  if (const auto& b = root["budget"]) {
    if (!b.is_map()) {
      r.error(b, "budget must be a map {checks: N, iterations: N}");
    } else {
      r.check_keys(b, {"checks", "iterations"}, "budget");
      if (b["checks"])
        if (auto v = r.unsigned_int(b["checks"], "budget.checks")) spec.max_checks = *v;
      if (b["iterations"])
        if (auto v = r.unsigned_int(b["iterations"], "budget.iterations")) spec.max_iterations = *v;
    }
  }
  if (const auto& p = root["plugins"]) {
    if (!p.is_sequence())
      r.error(p, "plugins must be a list of planner plugin files");
    else
      for (const auto& item : p.items())
        if (auto f = r.existing_file(item, "plugin")) spec.plugins.push_back(*f);
  }
  const Node& problems = root["problems"];
  if (!problems) {
    r.error(root, "the spec has no \"problems\" list");
  } else if (!problems.is_sequence() || problems.size() == 0) {
    r.error(problems, "\"problems\" must be a non-empty list");
  } else {
    std::set<std::string> names;
    for (const auto& node : problems.items()) {
      if (!node.is_map()) {
        r.error(node, "a problem must be a map (name, map, start, action, params)");
        continue;
      }
      auto p = parse_problem(r, node);
      if (!p) continue;
      if (!names.insert(p->name).second) {
        r.error(node["name"], fmt::format("problem name \"{}\" is used twice", p->name));
        continue;
      }
      spec.problems.push_back(std::move(*p));
    }
  }
  const Node& planners = root["planners"];
  if (!planners) {
    r.error(root, "the spec has no \"planners\" list");
  } else if (!planners.is_sequence() || planners.size() == 0) {
    r.error(planners, "\"planners\" must be a non-empty list");
  } else {
    std::set<std::string> names;
    for (const auto& node : planners.items()) {
      auto c = parse_planner(r, node);
      if (!c) continue;
      if (spec.plugins.empty() && find_planner(c->planner) == nullptr) {
        r.error(
            node.is_map() ? node["planner"] : node,
            fmt::format("unknown planner \"{}\" (known: {})", c->planner, join(planner_names())));
        continue;
      }
      if (!names.insert(c->name).second) {
        r.error(node,
                fmt::format("planner name \"{}\" is used twice (give each a \"name\")", c->name));
        continue;
      }
      spec.planners.push_back(std::move(*c));
    }
  }
  if (!r.ok()) return tl::unexpected(r.take_errors());
  return spec;
}

SpecResult load_bench_spec(const fs::path& file) {
  auto text = support::read_file(file);
  if (!text)
    return tl::unexpected(support::LocatedErrors{{file.string(), 0, 0, text.error().message}});
  return parse_bench_spec(*text, file.string(),
                          file.parent_path().empty() ? "." : file.parent_path());
}

}  // namespace manobra::benchmark
