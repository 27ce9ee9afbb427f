// Internal: the bytes a MissionModel's names, paths and literals view. Filled while loading,
// immutable afterwards; chunks never move, so a view stays valid as long as the store lives.
#pragma once

#include <cstddef>
#include <memory>
#include <string_view>
#include <vector>

#include "manobra/mission/model.h"

namespace manobra::mission {

struct TextStore {
  /// A copy of `s` in the store.
  std::string_view add(std::string_view s);
  /// `a` + `sep` + `b` in the store, without a temporary.
  std::string_view join(std::string_view a, char sep, std::string_view b);

 private:
  char* room(std::size_t n);
  static constexpr std::size_t kChunk = 64 * 1024;
  std::vector<std::unique_ptr<char[]>> chunks_;
  char* next_ = nullptr;
  std::size_t left_ = 0;
};

}  // namespace manobra::mission
