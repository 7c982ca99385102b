// Zero heap allocations per step in every celldda mode. Global operator new and delete are
// replaced by counting ones, then trace() runs each mode, convention and precision over the
// benchmarks' ray sets with a sink that allocates nothing: any allocation fails the test.
// A plain main (no test framework) so that nothing else allocates inside the counted windows.
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <new>
#include <type_traits>
#include <vector>

#include "celldda/celldda.hpp"
#include "ray_sets.hpp"

namespace {
std::uint64_t allocations = 0;

void* counted_allocation(std::size_t size, std::size_t alignment) {
  ++allocations;
  const std::size_t rounded = (size + alignment - 1) / alignment * alignment;
  void* p = alignment <= alignof(std::max_align_t) ? std::malloc(size ? size : 1)
                                                   : std::aligned_alloc(alignment, rounded ? rounded : alignment);
  if (p == nullptr) throw std::bad_alloc();
  return p;
}
}  // namespace

void* operator new(std::size_t size) { return counted_allocation(size, 1); }
void* operator new[](std::size_t size) { return counted_allocation(size, 1); }
void* operator new(std::size_t size, std::align_val_t a) {
  return counted_allocation(size, static_cast<std::size_t>(a));
}
void* operator new[](std::size_t size, std::align_val_t a) {
  return counted_allocation(size, static_cast<std::size_t>(a));
}
void operator delete(void* p) noexcept { std::free(p); }
void operator delete[](void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t) noexcept { std::free(p); }
void operator delete(void* p, std::align_val_t) noexcept { std::free(p); }
void operator delete[](void* p, std::align_val_t) noexcept { std::free(p); }
void operator delete(void* p, std::size_t, std::align_val_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t, std::align_val_t) noexcept { std::free(p); }

namespace {

using namespace celldda;

template <class T>
bool check(Mode mode, Convention convention, bench::RaySet set) {
  const std::vector<Ray<T>> rays = bench::make_ray_set<T>(set, bench::default_seed, true);
  std::uint64_t entries = 0;
  std::int64_t checksum = 0;
  const std::uint64_t before = allocations;
  for (const Ray<T>& ray : rays)
    entries += trace(ray, Grid{convention, 0}, mode, bench::max_entries,
                     [&](const Entry<T>& e) { checksum += e.ijk[0] + e.ijk[1] + e.ijk[2]; })
                   .entries;
  const std::uint64_t counted = allocations - before;
  const bool ok = counted == 0 && entries > 0;
  std::printf("%s %s %s %-5s: %9llu entries, %llu allocations (checksum %lld)%s\n",
              mode_name(mode), convention == Convention::cell ? "cell" : "node",
              std::is_same_v<T, float> ? "float " : "double", bench::ray_set_name(set),
              static_cast<unsigned long long>(entries), static_cast<unsigned long long>(counted),
              static_cast<long long>(checksum), ok ? "" : "  FAILED");
  return ok;
}

}  // namespace

int main() {
  bool ok = true;
  for (Mode mode : {Mode::exact, Mode::seed, Mode::fast})
    for (Convention convention : {Convention::cell, Convention::node})
      for (bench::RaySet set : bench::all_ray_sets) {
        ok = check<double>(mode, convention, set) && ok;
        ok = check<float>(mode, convention, set) && ok;
      }
  std::puts(ok ? "allocation test: no heap allocation in any traversal"
               : "allocation test: FAILED");
  return ok ? 0 : 1;
}
