// Where the exact point o + t d lies along one axis: floor(o + t d + h), with h = 1/2 for
// cells and 0 for nodes (contract section 1), decided exactly.
#pragma once

#include <cmath>
#include <cstdint>

#include "celldda/exact/error_free.hpp"
#include "celldda/exact/exact_accumulator.hpp"
#include "celldda/exact/expansion_sign.hpp"
#include "celldda/exact/path_counts.hpp"

namespace celldda::exact {

/// A located index, or none when |o + t d| is beyond 2^40 (far outside any int32 index).
struct Located {
  bool in_range;
  std::int64_t index;
};

namespace detail {

// sign((o + t d) - w) in the exact accumulator: when t d underflows.
CELLDDA_COLD inline int side_of_exactly(double o, double d, double t, double w, PathCounts& counts) {
  ++counts.location_fallbacks;
  ExactAccumulator sum;
  sum.add(o);
  sum.add_product(t, d);
  sum.add(-w);
  return sum.sign();
}

// The exact sign of (o + t d) - w.
// Filter: x = fma(t, d, o) = RN(o + t d), so |x - (o + t d)| <= ulp(x)/2 <= 2^-53 |x| + 2^-1075
// (the second term for subnormal x). `slack` = fl(2^-52 |x| + 2^-1073) exceeds RN of that
// bound even after its own rounding and a possible underflow in 2^-52 |x|, so fl(x - w) >
// slack proves o + t d > w (else x - w <= the bound and fl(x - w) <= RN(bound) < slack), and
// symmetrically below. Inside the slack (a point on or near a boundary, common for lattice
// rays) t d is split exactly by two_product and the four-term sign is exact; only when that
// product underflows does the accumulator decide.
inline int side_of(double o, double d, double t, double x, double slack, double w,
                   PathCounts& counts) {
  const double gap = x - w;
  if (gap > slack) return 1;
  if (gap < -slack) return -1;
  const TwoTerm product = two_product(t, d);
  if (product_is_exact(t, d, product.hi)) return sign_of_sum<4>({o, -w, product.hi, product.lo});
  return side_of_exactly(o, d, t, w, counts);
}

}  // namespace detail

/// floor(o + t d + h) for finite o, d, t and h in {0, 1/2}.
inline Located locate(double o, double d, double t, double h, PathCounts& counts) {
  ++counts.locations;
  const double x = std::fma(t, d, o);
  // |x| < 2^40 bounds the exact point by 2^40 + 1 too; inf (overflow) fails it.
  if (!(std::fabs(x) < 0x1p40)) return {false, 0};
  const double slack = std::fabs(x) * 0x1p-52 + 0x1p-1073;
  auto index = static_cast<std::int64_t>(std::floor(x + h));  // a guess, off by at most one
  // The answer k satisfies k - h <= o + t d < k + 1 - h; both bounds are exact doubles.
  for (;;) {
    const double lower = static_cast<double>(index) - h;
    if (detail::side_of(o, d, t, x, slack, lower, counts) < 0) { --index; continue; }
    if (detail::side_of(o, d, t, x, slack, lower + 1, counts) >= 0) { ++index; continue; }
    return {true, index};
  }
}

}  // namespace celldda::exact
