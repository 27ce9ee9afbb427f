// Plugins that go wrong in one way each, chosen by BAD_KIND at build time.
#include <manobra/mission/plugin.h>

#include <stdexcept>

#if BAD_KIND == 1  // no entry point at all
extern "C" int manobra_not_a_plugin() {
  return 0;
}
#elif BAD_KIND == 2  // built for another ABI
MANOBRA_PLUGIN_EXPORT int manobra_plugin_abi_version() {
  return 9999;
}
MANOBRA_PLUGIN_EXPORT void manobra_plugin_register(manobra::mission::Registry&) {}
#elif BAD_KIND == 3  // a name that is already taken (the built-in wait), after a new one
MANOBRA_PLUGIN(registry) {
  manobra::mission::ActionEntry fresh;
  fresh.name = "fresh_action";
  fresh.factory = [] { return std::unique_ptr<manobra::mission::Action>(); };
  registry.add_action(fresh);
  manobra::mission::ActionEntry wait;
  wait.name = "wait";
  wait.factory = [] { return std::unique_ptr<manobra::mission::Action>(); };
  registry.add_action(wait);
}
#elif BAD_KIND == 4  // registration throws
MANOBRA_PLUGIN(registry) {
  (void)registry;
  throw std::runtime_error("no licence");
}
#endif
