// Counts of how often each exact decision needed its slow path: the evidence that the exact
// fallback is rare (benchmarks report it) and that it runs at all (tests require it).
#pragma once

#include <cstdint>

namespace celldda::exact {

/// Decisions taken by the exact traversal, by the path that settled them.
struct PathCounts {
  std::uint64_t roundings = 0;          ///< crossing times rounded
  std::uint64_t rounding_fallbacks = 0; ///< ... of which needed the exact accumulator
  std::uint64_t tie_checks = 0;         ///< equal rounded times compared exactly
  std::uint64_t tie_fallbacks = 0;      ///< ... of which needed the exact accumulator
  std::uint64_t locations = 0;          ///< start or end cells located
  std::uint64_t location_fallbacks = 0; ///< ... of which needed the exact accumulator

  PathCounts& operator+=(const PathCounts& o) {
    roundings += o.roundings;
    rounding_fallbacks += o.rounding_fallbacks;
    tie_checks += o.tie_checks;
    tie_fallbacks += o.tie_fallbacks;
    locations += o.locations;
    location_fallbacks += o.location_fallbacks;
    return *this;
  }
};

}  // namespace celldda::exact
