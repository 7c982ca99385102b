// celldda-bench: the timed benchmarks, one per implementation, convention, precision and ray
// set, named so that a script can read them:
//   step/<implementation>/<convention>/<precision>/<ray set>   counters ns_per_step, ns_per_ray;
//                                                             items processed = entries (steps)
//   setup/<implementation>/<convention>/<precision>/short     counter ns_per_ray: the set-up
//                                                             alone, before the first step
//   first|spans/<implementation>/node/float/<scene>           the tree queries on the generated
//                                                             scenes (tree_benchmarks.hpp)
// Every pass traverses the whole ray set; rates use CPU time. Flags besides Google Benchmark's:
//   --seed=N   the ray sets' seed (printed in the context as celldda_seed)
//   --quick    the smaller ray sets
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <type_traits>
#include <vector>

#include <benchmark/benchmark.h>

#include "benchmark_names.hpp"
#include "implementations.hpp"
#include "ray_sets.hpp"
#include "tree_benchmarks.hpp"

namespace celldda::bench {
namespace {

// Per unit of `count`, in nanoseconds of CPU time.
benchmark::Counter nanoseconds_per(std::uint64_t count) {
  return benchmark::Counter(static_cast<double>(count) * 1e-9,
                            benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}

template <class T>
void register_precision(std::uint64_t seed, bool quick) {
  // Held until the program ends: the benchmarks run after registration returns.
  static std::vector<Implementation<T>> implementations = all_implementations<T>();
  static std::vector<std::vector<Ray<T>>> sets;
  for (RaySet set : all_ray_sets) sets.push_back(make_ray_set<T>(set, seed, quick));

  for (const Implementation<T>& implementation : implementations) {
    for (Convention convention : {Convention::cell, Convention::node}) {
      for (std::size_t s = 0; s < all_ray_sets.size(); ++s) {
        const std::string name = step_benchmark_name<T>(implementation.name, convention, all_ray_sets[s]);
        const std::vector<Ray<T>>* rays = &sets[s];
        const Implementation<T>* i = &implementation;
        benchmark::RegisterBenchmark(name.c_str(), [=](benchmark::State& state) {
          std::uint64_t entries = 0;
          for (auto _ : state) entries += i->traverse_all(*rays, convention, max_entries);
          const std::uint64_t traced = static_cast<std::uint64_t>(state.iterations()) * rays->size();
          state.SetItemsProcessed(static_cast<std::int64_t>(entries));
          state.counters["ns_per_step"] = nanoseconds_per(entries);
          state.counters["ns_per_ray"] = nanoseconds_per(traced);
          state.counters["entries_per_ray"] = static_cast<double>(entries) / static_cast<double>(traced);
        });
      }
      const std::string name = setup_benchmark_name<T>(implementation.name, convention);
      const std::vector<Ray<T>>* rays = &sets[1];
      const Implementation<T>* i = &implementation;
      benchmark::RegisterBenchmark(name.c_str(), [=](benchmark::State& state) {
        std::uint64_t set_up = 0;
        for (auto _ : state) set_up += i->set_up_all(*rays, convention);
        state.counters["ns_per_ray"] = nanoseconds_per(set_up);
      });
    }
  }
}

}  // namespace
}  // namespace celldda::bench

int main(int argc, char** argv) {
  using namespace celldda::bench;
  benchmark::Initialize(&argc, argv);
  std::uint64_t seed = default_seed;
  bool quick = false;
  for (int i = 1; i < argc; ++i) {
    if (!read_ray_set_flag(argv[i], seed, quick)) {
      std::fprintf(stderr, "celldda-bench: unknown argument %s\n", argv[i]);
      return 2;
    }
  }
  static_assert(all_ray_sets[1] == RaySet::short_rays, "setup/ benchmarks use the short set");
  benchmark::AddCustomContext("celldda_seed", std::to_string(seed));
  benchmark::AddCustomContext("celldda_quick", quick ? "true" : "false");
  std::string counts;
  for (RaySet set : all_ray_sets)
    counts += std::string(counts.empty() ? "" : " ") + ray_set_name(set) + "=" +
              std::to_string(ray_count(set, quick));
  benchmark::AddCustomContext("celldda_ray_counts", counts);
  register_precision<double>(seed, quick);
  register_precision<float>(seed, quick);
  register_tree_benchmarks(seed, quick);
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
