// Zero heap allocations per ray in the tree queries as the tree benchmarks time them: on the
// generated scenes, through the OpenVDB and NanoVDB adapters (tests/tree_allocation_test.cpp
// checks the queries themselves on a test tree without either library). The scenes are built
// and every celldda implementation is set up first (both allocate); then, inside the counted
// window, each answers every ray of every scene with the benchmarks' own run_all: any
// allocation fails the test. A plain main, so that no test framework allocates in the window.
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <memory>
#include <vector>

#include "counting_allocator.hpp"
#include "ray_sets.hpp"
#include "tree_implementations.hpp"
#include "tree_scenes.hpp"

int main() {
  using namespace celldda::bench;
  std::printf("seed %llu (quick scenes)\n", static_cast<unsigned long long>(default_seed));
  const std::vector<TreeScene> scenes = make_tree_scenes(default_seed, true);
  bool ok = true;
  for (const TreeImplementation& implementation : all_tree_implementations()) {
    if (std::strncmp(implementation.name, "celldda-", 8) != 0) continue;  // the peers' are theirs
    for (const TreeScene& scene : scenes) {
      const std::unique_ptr<PreparedTree> prepared = implementation.prepare(scene);
      const std::uint64_t before = allocations();
      const std::uint64_t answered = prepared->run_all(scene.rays);
      const std::uint64_t counted = allocations() - before;
      // Every scene's rays aim at its active voxels, three in four: some must be answered.
      const bool scene_ok = counted == 0 && answered > 0;
      std::printf("%-6s %-21s %-17s: %3llu of %3zu rays answered, %llu allocations%s\n",
                  tree_query_name(implementation.query), implementation.name, scene.name.c_str(),
                  static_cast<unsigned long long>(answered), scene.rays.size(),
                  static_cast<unsigned long long>(counted), scene_ok ? "" : "  FAILED");
      ok = ok && scene_ok;
    }
  }
  std::puts(ok ? "tree allocation test: no heap allocation in any tree query on any scene"
               : "tree allocation test: FAILED");
  return ok ? 0 : 1;
}
