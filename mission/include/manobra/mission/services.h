// Run-scoped services: objects that whoever binds a mission (e.g. planning binding it to a world)
// hands to the actions of one run, found by Context::service<T>() through T::kServiceName.
//
// Thread-safety contract: fill it before the run starts; the run only reads it (engine thread).
// The services are not owned: they must outlive every run using them.
#pragma once

#include <map>
#include <string>
#include <string_view>

namespace manobra::mission {

class Services {
 public:
  /// Makes `service` available as T (T::kServiceName names it). Replaces an earlier one.
  template <class T>
  void provide(T& service) {
    by_name_[std::string(T::kServiceName)] = static_cast<void*>(&service);
  }
  void* find(std::string_view name) const {
    const auto it = by_name_.find(name);
    return it == by_name_.end() ? nullptr : it->second;
  }

 private:
  std::map<std::string, void*, std::less<>> by_name_;
};

}  // namespace manobra::mission
