#include "plugins.h"

#include "manobra/mission/plugin.h"
#include "manobra/planning/register.h"

namespace manobra::cli {

void add_plugin_option(CLI::App* sub, std::vector<std::string>& paths) {
  sub->add_option("--plugin", paths, "shared library adding actions and transitions (repeatable)")
      ->type_name("LIB")
      ->check(CLI::ExistingFile);
}

bool make_registry(const std::vector<std::string>& paths, mission::Registry& registry,
                   std::ostream& err) {
  if (mission::register_builtins(registry) != mission::RegisterStatus::Ok ||
      planning::register_planning(registry) != mission::RegisterStatus::Ok) {
    err << "manobra: the built-in actions and transitions did not register\n";
    return false;
  }
  bool ok = true;
  for (const auto& path : paths) {
    const auto loaded = mission::load_plugin(path, registry);
    if (loaded.status != mission::PluginStatus::Ok) {
      err << "manobra: " << loaded.message << '\n';
      ok = false;
    }
  }
  return ok;
}

}  // namespace manobra::cli
