// celldda-bench-instructions: instructions and branch mispredictions per step, counted by
// callgrind (valgrind's instruction-level simulator), for machines without hardware counters
// (a virtual machine's perf_event usually has none). Each measurement traverses one ray set
// once with one implementation, between CALLGRIND_ZERO_STATS and CALLGRIND_DUMP_STATS_AT(name),
// so each dump holds that traversal alone; the program prints, per name, the entries and rays
// it traversed. bench/instructions_report.py divides the dumps' counts by them. Names as
// celldda-bench's: step/<implementation>/<convention>/<precision>/<ray set> and
// setup/<implementation>/<convention>/<precision>/short. Run it under
//   valgrind --tool=callgrind --branch-sim=yes --callgrind-out-file=DIR/callgrind.out
//            celldda-bench-instructions [--seed=N] [--quick]
// (one command line; scripts/bench runs it). Outside valgrind the macros do nothing and only the entries print.
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

#include <valgrind/callgrind.h>

#include "benchmark_names.hpp"
#include "implementations.hpp"
#include "ray_sets.hpp"

namespace celldda::bench {
namespace {

void print_measurement(const std::string& name, std::uint64_t entries, std::size_t rays) {
  std::printf("%s entries %llu rays %zu\n", name.c_str(), static_cast<unsigned long long>(entries), rays);
}

template <class T>
void count_precision(std::uint64_t seed, bool quick) {
  std::vector<std::vector<Ray<T>>> sets;
  for (RaySet set : all_ray_sets) sets.push_back(make_ray_set<T>(set, seed, quick));
  for (const Implementation<T>& implementation : all_implementations<T>()) {
    for (Convention convention : {Convention::cell, Convention::node}) {
      for (std::size_t s = 0; s < all_ray_sets.size(); ++s) {
        const std::string name = step_benchmark_name<T>(implementation.name, convention, all_ray_sets[s]);
        CALLGRIND_ZERO_STATS;
        const std::uint64_t entries = implementation.traverse_all(sets[s], convention, max_entries);
        CALLGRIND_DUMP_STATS_AT(name.c_str());
        print_measurement(name, entries, sets[s].size());
      }
      const std::string name = setup_benchmark_name<T>(implementation.name, convention);
      CALLGRIND_ZERO_STATS;
      const std::uint64_t set_up = implementation.set_up_all(sets[1], convention);
      CALLGRIND_DUMP_STATS_AT(name.c_str());
      print_measurement(name, 0, static_cast<std::size_t>(set_up));
    }
  }
}

}  // namespace
}  // namespace celldda::bench

int main(int argc, char** argv) {
  using namespace celldda::bench;
  std::uint64_t seed = default_seed;
  bool quick = false;
  for (int i = 1; i < argc; ++i) {
    if (!read_ray_set_flag(argv[i], seed, quick)) {
      std::fprintf(stderr, "celldda-bench-instructions: unknown argument %s\n", argv[i]);
      return 2;
    }
  }
  static_assert(all_ray_sets[1] == celldda::bench::RaySet::short_rays, "setup/ counts use the short set");
  std::printf("seed %llu quick %d under-valgrind %d\n", static_cast<unsigned long long>(seed), quick ? 1 : 0,
              static_cast<int>(RUNNING_ON_VALGRIND));
  count_precision<double>(seed, quick);
  count_precision<float>(seed, quick);
  return 0;
}
