// How every implementation consumes an entry while it is timed: the entry is made to exist
// (benchmark::DoNotOptimize) and nothing more, so what is measured is the traversal.
#pragma once

#include <benchmark/benchmark.h>

#include "celldda/ray.hpp"

namespace celldda::bench {

template <class T>
inline void consume(const Entry<T>& entry) {
  benchmark::DoNotOptimize(entry);
}

}  // namespace celldda::bench
