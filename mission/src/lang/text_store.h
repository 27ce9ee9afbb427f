// Internal: the bytes a MissionModel's names, paths and literals view. Filled while loading,
// immutable afterwards; chunks never move, so a view stays valid as long as the store lives.
// Chunks come from flat_memory, uninitialised (only written bytes are ever read).
#pragma once

#include <cstddef>
#include <string_view>
#include <vector>

#include "manobra/mission/model.h"

namespace manobra::mission {

struct TextStore {
  TextStore() = default;
  TextStore(const TextStore&) = delete;
  TextStore& operator=(const TextStore&) = delete;
  ~TextStore();

  /// A copy of `s` in the store.
  std::string_view add(std::string_view s);
  /// `a` + `sep` + `b` in the store, without a temporary.
  std::string_view join(std::string_view a, char sep, std::string_view b);

 private:
  struct Chunk {
    char* bytes;
    std::size_t size;
  };
  char* room(std::size_t n);
  /// Chunks double from the first to the last size, so a large mission's texts land in blocks
  /// that flat_memory puts on huge pages, and a small one's stay small.
  static constexpr std::size_t kFirstChunk = 64 * 1024;
  static constexpr std::size_t kLastChunk = 8 * 1024 * 1024;
  std::vector<Chunk> chunks_;
  std::size_t next_size_ = kFirstChunk;
  char* next_ = nullptr;
  std::size_t left_ = 0;
};

}  // namespace manobra::mission
