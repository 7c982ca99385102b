// Zero heap allocations per step in every celldda mode. Global operator new and delete are
// replaced by counting ones (counting_allocator.hpp), then trace() runs each mode, convention
// and precision over the benchmarks' ray sets with a sink that allocates nothing: any
// allocation fails the test.
// A plain main (no test framework) so that nothing else allocates inside the counted windows.
#include <cstdint>
#include <cstdio>
#include <type_traits>
#include <vector>

#include "celldda/celldda.hpp"
#include "counting_allocator.hpp"
#include "ray_sets.hpp"

namespace {

using namespace celldda;

template <class T>
bool check(Mode mode, Convention convention, bench::RaySet set) {
  const std::vector<Ray<T>> rays = bench::make_ray_set<T>(set, bench::default_seed, true);
  std::uint64_t entries = 0;
  std::int64_t checksum = 0;
  const std::uint64_t before = bench::allocations();
  for (const Ray<T>& ray : rays)
    entries += trace(ray, Grid{convention, 0}, mode, bench::max_entries,
                     [&](const Entry<T>& e) { checksum += e.ijk[0] + e.ijk[1] + e.ijk[2]; })
                   .entries;
  const std::uint64_t counted = bench::allocations() - before;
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
