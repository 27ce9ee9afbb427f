// `manobra list-actions` / `manobra list-transitions` [--json] [--plugin LIB…]
// The registries with their parameter manifests.
#include <fmt/format.h>

#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>

#include "commands.h"
#include "manobra/mission/registry.h"
#include "manobra/support/json.h"
#include "plugins.h"

namespace manobra::cli {
namespace {

using namespace manobra::mission;

struct ListArgs {
  bool json = false;
  std::vector<std::string> plugins;
};

nlohmann::json param_json(const ParamSpec& p) {
  nlohmann::json j = {{"name", p.name},
                      {"type", std::string(param_type_name(p.type))},
                      {"unit", p.unit},
                      {"required", p.required},
                      {"description", p.description}};
  j["default"] = p.default_value ? nlohmann::json(*p.default_value) : nlohmann::json();
  j["min"] = p.min ? nlohmann::json(*p.min) : nlohmann::json();
  j["max"] = p.max ? nlohmann::json(*p.max) : nlohmann::json();
  j["choices"] = p.choices;
  return j;
}

std::string param_line(const ParamSpec& p) {
  std::string s = fmt::format("  {:<12} {}", p.name, param_type_name(p.type));
  if (!p.unit.empty()) s += fmt::format(" [{}]", p.unit);
  s += p.required ? ", required" : ", optional";
  if (p.default_value) s += fmt::format(", default \"{}\"", *p.default_value);
  if (p.min) s += fmt::format(", min {}", *p.min);
  if (p.max) s += fmt::format(", max {}", *p.max);
  if (!p.choices.empty()) s += fmt::format(", one of {}", fmt::join(p.choices, " "));
  if (!p.description.empty()) s += ": " + p.description;
  return s;
}

template <class Entry>
std::string heading(const Entry& e) {
  std::string s = e.name;
  if (!e.aliases.empty()) s += fmt::format(" (alias {})", fmt::join(e.aliases, ", "));
  if (!e.description.empty()) s += ": " + e.description;
  return s;
}

int list_actions(const ListArgs& a) {
  Registry registry;
  if (!make_registry(a.plugins, registry, std::cerr)) return 1;
  if (a.json) {
    nlohmann::json out = nlohmann::json::array();
    for (const auto& e : registry.actions()) {
      nlohmann::json j = {{"name", e.name},
                          {"aliases", e.aliases},
                          {"description", e.description},
                          {"holds_sub_maneuvers", e.holds_sub_maneuvers},
                          {"params", nlohmann::json::array()}};
      for (const auto& p : e.params) j["params"].push_back(param_json(p));
      out.push_back(std::move(j));
    }
    std::cout << support::dump_json(out, 2) << '\n';
    return 0;
  }
  for (const auto& e : registry.actions()) {
    std::cout << heading(e) << '\n';
    if (e.holds_sub_maneuvers) std::cout << "  holds sub-maneuvers <MMAN>…</MMAN> (INIT)\n";
    for (const auto& p : e.params) std::cout << param_line(p) << '\n';
  }
  return 0;
}

int list_transitions(const ListArgs& a) {
  Registry registry;
  if (!make_registry(a.plugins, registry, std::cerr)) return 1;
  if (a.json) {
    nlohmann::json out = nlohmann::json::array();
    for (const auto& e : registry.transitions()) {
      nlohmann::json j = {{"name", e.name},
                          {"aliases", e.aliases},
                          {"description", e.description},
                          {"default_exec", static_cast<int>(e.default_exec)},
                          {"has_execute", static_cast<bool>(e.execute)},
                          {"params", nlohmann::json::array()}};
      for (const auto& p : e.params) j["params"].push_back(param_json(p));
      out.push_back(std::move(j));
    }
    std::cout << support::dump_json(out, 2) << '\n';
    return 0;
  }
  for (const auto& e : registry.transitions()) {
    std::cout << heading(e) << '\n';
    std::cout << fmt::format("  EXEC default {}; execute function: {}\n",
                             static_cast<int>(e.default_exec), e.execute ? "yes" : "none");
    for (const auto& p : e.params) std::cout << param_line(p) << '\n';
  }
  return 0;
}

}  // namespace

Runner setup_list_actions(CLI::App& sub) {
  auto args = std::make_shared<ListArgs>();
  sub.add_flag("--json", args->json, "print as JSON");
  add_plugin_option(&sub, args->plugins);
  return [args] { return list_actions(*args); };
}

Runner setup_list_transitions(CLI::App& sub) {
  auto args = std::make_shared<ListArgs>();
  sub.add_flag("--json", args->json, "print as JSON");
  add_plugin_option(&sub, args->plugins);
  return [args] { return list_transitions(*args); };
}

}  // namespace manobra::cli
