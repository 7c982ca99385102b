// Distance in ulps between two values of one precision: how many representable values lie
// between them, counting one of the ends (0 for equal values, +0 and -0 equal).
#pragma once

#include <cmath>
#include <cstdint>
#include <limits>

#include "celldda/exact/ieee.hpp"

namespace celldda::bench {

/// The distance; the largest uint64 when either is NaN.
template <class T>
std::uint64_t ulps_between(T a, T b) {
  if (std::isnan(a) || std::isnan(b)) return std::numeric_limits<std::uint64_t>::max();
  // Map the sign-magnitude bit patterns onto one increasing unsigned scale.
  const auto key = [](T x) -> std::uint64_t {
    if (x == 0) x = 0;  // -0 to +0
    constexpr std::uint64_t sign = std::uint64_t{1} << (8 * sizeof(T) - 1);
    const std::uint64_t bits = exact::to_bits(x);
    return bits & sign ? sign - (bits & ~sign) : sign + bits;
  };
  const std::uint64_t ka = key(a), kb = key(b);
  return ka > kb ? ka - kb : kb - ka;
}

}  // namespace celldda::bench
