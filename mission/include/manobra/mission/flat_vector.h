// The allocator of a MissionModel's large flat arrays and of its text store. Loading is bound by
// first-touch page faults: a block of 1 MiB or more is mapped on its own, 2 MiB-aligned, and
// advised for transparent huge pages (one fault per 2 MiB instead of per 4 KiB). Where huge
// pages are unavailable or disabled the advice is ignored and the block is ordinary memory.
// Smaller blocks come from operator new. Stateless: all instances are equal, so copies of a
// FlatVector own their own memory. Thread-safe as operator new is.
#pragma once

#include <cstddef>
#include <limits>
#include <new>
#include <vector>

namespace manobra::mission {

namespace flat_memory {
/// Blocks of at least this many bytes are mapped on their own and advised for huge pages.
/// (Its last huge page is whole: less than 2 MiB more per block than 4 KiB pages would take.)
constexpr std::size_t kLargeBlock = std::size_t{1} << 20;
/// `bytes` of uninitialised memory, aligned for any fundamental type; throws std::bad_alloc.
void* allocate(std::size_t bytes);
/// Frees what allocate(bytes) returned, with the same `bytes`.
void release(void* p, std::size_t bytes) noexcept;
}  // namespace flat_memory

template <class T>
struct FlatAllocator {
  static_assert(alignof(T) <= __STDCPP_DEFAULT_NEW_ALIGNMENT__);
  using value_type = T;

  FlatAllocator() noexcept = default;
  template <class U>
  FlatAllocator(const FlatAllocator<U>&) noexcept {}  // NOLINT: rebinding is implicit

  T* allocate(std::size_t n) {
    if (n > std::numeric_limits<std::size_t>::max() / sizeof(T)) throw std::bad_array_new_length();
    return static_cast<T*>(flat_memory::allocate(n * sizeof(T)));
  }
  void deallocate(T* p, std::size_t n) noexcept { flat_memory::release(p, n * sizeof(T)); }

  friend bool operator==(const FlatAllocator&, const FlatAllocator&) noexcept { return true; }
};

/// A std::vector whose large buffers are advised for huge pages (see above).
template <class T>
using FlatVector = std::vector<T, FlatAllocator<T>>;

}  // namespace manobra::mission
