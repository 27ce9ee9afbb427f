// Plugins: shared libraries that add actions and transitions to a Registry at run time.
//
// A plugin defines its one entry point with the macro, linking manobra::mission:
//
//   #include <manobra/mission/plugin.h>
//   MANOBRA_PLUGIN(registry) {
//     manobra::mission::ActionEntry e;  /* name, params, factory … */
//     registry.add_action(std::move(e));
//   }
//
// The host loads it with load_plugin(path, registry). Everything the plugin registers is copied
// into `registry` wrapped so that every factory, execute function and every object they create
// keeps the library loaded: the library handle outlives every object created from it.
//
// Thread-safety contract: load_plugin modifies the registry; call it before the registry is
// shared. Registration runs on the calling thread.
#pragma once

#include <memory>
#include <string>

#include "manobra/mission/registry.h"

namespace manobra::mission {

/// Bumped whenever Registry, the entries or the behaviour interfaces change incompatibly.
constexpr int kPluginAbiVersion = 4;

#define MANOBRA_PLUGIN_EXPORT extern "C" __attribute__((visibility("default")))

/// Defines the plugin's entry point; the body registers into `registry_name`.
#define MANOBRA_PLUGIN(registry_name)                      \
  MANOBRA_PLUGIN_EXPORT int manobra_plugin_abi_version() { \
    return ::manobra::mission::kPluginAbiVersion;          \
  }                                                        \
  MANOBRA_PLUGIN_EXPORT void manobra_plugin_register(::manobra::mission::Registry& registry_name)

/// An open library. Kept alive by shared_ptr by everything created from it.
class PluginLibrary {
 public:
  ~PluginLibrary();
  PluginLibrary(const PluginLibrary&) = delete;
  PluginLibrary& operator=(const PluginLibrary&) = delete;
  const std::string& path() const { return path_; }

 private:
  friend struct PluginLoader;
  PluginLibrary(std::string path, void* handle) : path_(std::move(path)), handle_(handle) {}
  std::string path_;
  void* handle_ = nullptr;
};

enum class PluginStatus {
  Ok,
  CannotOpen,         ///< dlopen failed (missing file, unresolved symbols …)
  NoEntryPoint,       ///< no manobra_plugin_register / manobra_plugin_abi_version
  AbiMismatch,        ///< built against another kPluginAbiVersion
  RegistrationFailed  ///< the entry point threw, or a name is taken (nothing is added then)
};

struct PluginLoad {
  PluginStatus status = PluginStatus::CannotOpen;
  std::string message;                           ///< names the path; empty when Ok
  std::shared_ptr<const PluginLibrary> library;  ///< set when Ok
  std::size_t actions = 0;                       ///< how many were added
  std::size_t transitions = 0;
};

/// Opens `path` and registers its actions and transitions into `registry` (all or nothing).
/// `path` is a file, relative to the working directory when not absolute: it is never looked
/// for on the library search path (a name without a slash is the file in the directory).
PluginLoad load_plugin(const std::string& path, Registry& registry);

}  // namespace manobra::mission
