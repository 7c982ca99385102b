// A counting global allocator for the allocation checks: replaces operator new and delete with
// ones that count every allocation in allocations(). Include it from exactly one translation
// unit of a program (it defines the replacements), one that runs no test framework inside the
// windows it counts.
#pragma once

#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <new>

namespace celldda::bench {

/// Allocations made so far by this program.
inline std::uint64_t& allocations() {
  static std::uint64_t count = 0;
  return count;
}

inline void* counted_allocation(std::size_t size, std::size_t alignment) {
  ++allocations();
  const std::size_t rounded = (size + alignment - 1) / alignment * alignment;
  void* p = alignment <= alignof(std::max_align_t) ? std::malloc(size ? size : 1)
                                                   : std::aligned_alloc(alignment, rounded ? rounded : alignment);
  if (p == nullptr) throw std::bad_alloc();
  return p;
}

}  // namespace celldda::bench

void* operator new(std::size_t size) { return celldda::bench::counted_allocation(size, 1); }
void* operator new[](std::size_t size) { return celldda::bench::counted_allocation(size, 1); }
void* operator new(std::size_t size, std::align_val_t a) {
  return celldda::bench::counted_allocation(size, static_cast<std::size_t>(a));
}
void* operator new[](std::size_t size, std::align_val_t a) {
  return celldda::bench::counted_allocation(size, static_cast<std::size_t>(a));
}
void operator delete(void* p) noexcept { std::free(p); }
void operator delete[](void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t) noexcept { std::free(p); }
void operator delete(void* p, std::align_val_t) noexcept { std::free(p); }
void operator delete[](void* p, std::align_val_t) noexcept { std::free(p); }
void operator delete(void* p, std::size_t, std::align_val_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t, std::align_val_t) noexcept { std::free(p); }
