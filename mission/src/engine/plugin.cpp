// Loading plugins with dlopen; wrapping their entries so the library outlives what they create.
#include "manobra/mission/plugin.h"

#include <dlfcn.h>

#include <exception>
#include <filesystem>
#include <utility>

namespace manobra::mission {

PluginLibrary::~PluginLibrary() {
  if (handle_) dlclose(handle_);
}

namespace {

using LibPtr = std::shared_ptr<const PluginLibrary>;

// Members are destroyed in reverse order: the plugin's object first, then the library.
class LibAction final : public Action {
 public:
  LibAction(LibPtr lib, std::unique_ptr<Action> inner)
      : lib_(std::move(lib)), inner_(std::move(inner)) {}
  void start(Context& ctx) override { inner_->start(ctx); }
  ActionStatus step(Context& ctx) override { return inner_->step(ctx); }
  void halt(Context& ctx) override { inner_->halt(ctx); }

 private:
  LibPtr lib_;
  std::unique_ptr<Action> inner_;
};

class LibCondition final : public Condition {
 public:
  LibCondition(LibPtr lib, std::unique_ptr<Condition> inner)
      : lib_(std::move(lib)), inner_(std::move(inner)) {}
  bool test(Context& ctx) override { return inner_->test(ctx); }

 private:
  LibPtr lib_;
  std::unique_ptr<Condition> inner_;
};

struct ActionFactoryHolder {
  LibPtr lib;
  ActionFactory inner;
  std::unique_ptr<Action> operator()() const {
    auto a = inner();
    if (!a) return nullptr;
    return std::make_unique<LibAction>(lib, std::move(a));
  }
};

struct ConditionFactoryHolder {
  LibPtr lib;
  ConditionFactory inner;
  std::unique_ptr<Condition> operator()() const {
    auto c = inner();
    if (!c) return nullptr;
    return std::make_unique<LibCondition>(lib, std::move(c));
  }
};

struct ExecuteHolder {
  LibPtr lib;
  ExecuteFunction inner;
  void operator()(Context& ctx) const { inner(ctx); }
};

PluginLoad failure(PluginStatus status, std::string message) {
  PluginLoad r;
  r.status = status;
  r.message = std::move(message);
  return r;
}

}  // namespace

struct PluginLoader {
  static LibPtr open(const std::string& path, std::string& error) {
    dlerror();
    void* handle = dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL);
    if (!handle) {
      const char* why = dlerror();
      error = why ? why : "dlopen failed";
      return nullptr;
    }
    return LibPtr(new PluginLibrary(path, handle));
  }
  static void* symbol(const PluginLibrary& lib, const char* name) {
    return dlsym(lib.handle_, name);
  }
};

PluginLoad load_plugin(const std::string& path, Registry& registry) {
  std::string why;
  // dlopen searches the library path for a name without a slash: the file named is opened
  // instead, so "libx.so" is ./libx.so and "libc.so.6" never the system's C library.
  std::error_code ec;
  const std::filesystem::path file = std::filesystem::absolute(path, ec);
  LibPtr lib = PluginLoader::open(ec ? path : file.string(), why);
  if (!lib) return failure(PluginStatus::CannotOpen, "plugin " + path + ": cannot open: " + why);
  using AbiFn = int (*)();
  using RegisterFn = void (*)(Registry&);
  auto* abi = reinterpret_cast<AbiFn>(PluginLoader::symbol(*lib, "manobra_plugin_abi_version"));
  auto* reg = reinterpret_cast<RegisterFn>(PluginLoader::symbol(*lib, "manobra_plugin_register"));
  if (!abi || !reg)
    return failure(PluginStatus::NoEntryPoint,
                   "plugin " + path + ": no MANOBRA_PLUGIN entry point (manobra_plugin_register)");
  if (const int v = abi(); v != kPluginAbiVersion)
    return failure(PluginStatus::AbiMismatch, "plugin " + path + ": built for plugin ABI " +
                                                  std::to_string(v) + ", this manobra has " +
                                                  std::to_string(kPluginAbiVersion));
  PluginLoad out;
  {
    Registry staged;
    try {
      reg(staged);
    } catch (const std::exception& e) {
      return failure(PluginStatus::RegistrationFailed,
                     "plugin " + path + ": registration threw: " + e.what());
    } catch (...) {
      return failure(PluginStatus::RegistrationFailed, "plugin " + path + ": registration threw");
    }
    // All or nothing: check every name first.
    for (const auto& a : staged.actions()) {
      for (const auto* n : {&a.name}) {
        if (registry.find_action(*n))
          return failure(PluginStatus::RegistrationFailed,
                         "plugin " + path + ": action \"" + *n + "\" is already registered");
      }
      for (const auto& alias : a.aliases)
        if (registry.find_action(alias))
          return failure(PluginStatus::RegistrationFailed,
                         "plugin " + path + ": action \"" + alias + "\" is already registered");
    }
    for (const auto& t : staged.transitions()) {
      if (registry.find_transition(t.name))
        return failure(PluginStatus::RegistrationFailed,
                       "plugin " + path + ": transition \"" + t.name + "\" is already registered");
      for (const auto& alias : t.aliases)
        if (registry.find_transition(alias))
          return failure(PluginStatus::RegistrationFailed,
                         "plugin " + path + ": transition \"" + alias + "\" is already registered");
    }
    for (auto a : staged.actions()) {
      if (a.factory) a.factory = ActionFactoryHolder{lib, std::move(a.factory)};
      if (registry.add_action(std::move(a)) == RegisterStatus::Ok) ++out.actions;
    }
    for (auto t : staged.transitions()) {
      if (t.factory) t.factory = ConditionFactoryHolder{lib, std::move(t.factory)};
      if (t.execute) t.execute = ExecuteHolder{lib, std::move(t.execute)};
      if (registry.add_transition(std::move(t)) == RegisterStatus::Ok) ++out.transitions;
    }
  }  // the staged copies (holding the plugin's code) go before `lib` may
  out.status = PluginStatus::Ok;
  out.library = std::move(lib);
  return out;
}

}  // namespace manobra::mission
