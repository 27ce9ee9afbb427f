// Large blocks mapped on their own, 2 MiB-aligned and advised for transparent huge pages.
#include <sys/mman.h>

#include <cstdint>
#include <new>

#include "manobra/mission/flat_vector.h"

namespace manobra::mission::flat_memory {

namespace {

constexpr std::size_t kHuge = std::size_t{2} << 20;

std::size_t rounded(std::size_t bytes) {
  return (bytes + kHuge - 1) & ~(kHuge - 1);
}

}  // namespace

void* allocate(std::size_t bytes) {
  if (bytes < kLargeBlock) return ::operator new(bytes);
  const std::size_t size = rounded(bytes);
  if (size < bytes || size + kHuge < size) throw std::bad_alloc();
  // Map one huge page more than needed and keep the aligned part: the kernel backs a range
  // with huge pages only where it covers whole, aligned 2 MiB pages.
  void* raw =
      mmap(nullptr, size + kHuge, PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS, -1, 0);
  if (raw == MAP_FAILED) throw std::bad_alloc();
  const auto start = reinterpret_cast<std::uintptr_t>(raw);
  const std::uintptr_t aligned = (start + kHuge - 1) & ~std::uintptr_t{kHuge - 1};
  if (aligned > start) munmap(raw, aligned - start);
  if (const std::size_t tail = kHuge - (aligned - start); tail > 0)
    munmap(reinterpret_cast<void*>(aligned + size), tail);
  auto* p = reinterpret_cast<void*>(aligned);
  // Fails where transparent huge pages are not built in or are disabled: then the block is
  // ordinary memory, which is all the advice changes.
  (void)madvise(p, size, MADV_HUGEPAGE);
  return p;
}

void release(void* p, std::size_t bytes) noexcept {
  if (p == nullptr) return;
  if (bytes < kLargeBlock) {
    ::operator delete(p);
    return;
  }
  munmap(p, rounded(bytes));
}

}  // namespace manobra::mission::flat_memory
