// celldda's three modes through trace(), the entry point its users call.
#include <benchmark/benchmark.h>

#include "celldda/celldda.hpp"
#include "implementation_of.hpp"

namespace celldda::bench {
namespace {

template <Mode mode>
struct CellddaMode {
  static constexpr const char* name = mode == Mode::exact ? "celldda-exact"
                                      : mode == Mode::fast ? "celldda-fast"
                                                           : "celldda-seed";

  template <class T, class Sink>
  static Outcome trace(const Ray<T>& ray, Convention convention, std::uint64_t cap, Sink&& sink) {
    const TraceResult result = celldda::trace(ray, Grid{convention, 0}, mode, cap, sink);
    return {result.entries, result.truncated, result.error != RayError::none, result.path_counts};
  }

  // What trace() does before its first step: validation (with the exact end cells) and the
  // iterator's constructor.
  template <class T>
  static void set_up(const Ray<T>& ray, Convention convention) {
    VoxelSpan span;
    exact::PathCounts counts;
    if (validate(ray, convention, span, counts) != RayError::none) return;
    const Grid grid{convention, 0};
    if constexpr (mode == Mode::exact) {
      ExactDDA<T> dda(ray, grid, span);
      benchmark::DoNotOptimize(dda);
    } else if constexpr (mode == Mode::fast) {
      FastDDA<T> dda(ray, grid, span, FastCrossings<T>(ray));
      benchmark::DoNotOptimize(dda);
    } else {
      SeedDDA<T> dda(ray, grid);
      benchmark::DoNotOptimize(dda);
    }
  }
};

}  // namespace

template <class T>
std::vector<Implementation<T>> celldda_modes() {
  return {implementation_of<CellddaMode<Mode::exact>, T>(),
          implementation_of<CellddaMode<Mode::seed>, T>(),
          implementation_of<CellddaMode<Mode::fast>, T>()};
}

template std::vector<Implementation<float>> celldda_modes();
template std::vector<Implementation<double>> celldda_modes();

}  // namespace celldda::bench
