// The tree benchmarks (tree_benchmarks.hpp): every pass answers every ray of one scene with one
// implementation, set up beforehand (its view, accessor or the peer's own tree copy); rates
// use CPU time, as the other benchmarks do.
#include "tree_benchmarks.hpp"

#include <memory>
#include <string>
#include <vector>

#include <benchmark/benchmark.h>

#include "tree_implementations.hpp"
#include "tree_scenes.hpp"

namespace celldda::bench {

void register_tree_benchmarks(std::uint64_t seed, bool quick) {
  // Held until the program ends: the benchmarks run after registration returns.
  static std::vector<TreeScene> scenes = make_tree_scenes(seed, quick);
  static std::vector<std::unique_ptr<PreparedTree>> prepared;
  std::string counts;
  for (const TreeScene& scene : scenes)
    counts += (counts.empty() ? "" : " ") + scene.name + "=" + std::to_string(scene.rays.size());
  benchmark::AddCustomContext("celldda_tree_ray_counts", counts);
  for (const TreeImplementation& implementation : all_tree_implementations()) {
    for (const TreeScene& scene : scenes) {
      prepared.push_back(implementation.prepare(scene));
      PreparedTree* p = prepared.back().get();
      const std::vector<Ray<float>>* rays = &scene.rays;
      const std::string name = std::string(tree_query_name(implementation.query)) + "/" + implementation.name +
                               "/node/float/" + scene.name;
      benchmark::RegisterBenchmark(name.c_str(), [=](benchmark::State& state) {
        std::uint64_t answered = 0;
        for (auto _ : state) answered += p->run_all(*rays);
        benchmark::DoNotOptimize(answered);
        const double traced = static_cast<double>(state.iterations()) * static_cast<double>(rays->size());
        state.counters["ns_per_ray"] =
            benchmark::Counter(traced * 1e-9, benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
        state.counters["answered_per_ray"] = static_cast<double>(answered) / traced;
      });
    }
  }
}

}  // namespace celldda::bench
