// Error-free transformations (exactness notes): a sum or a product of two doubles as an
// unevaluated pair hi + lo that equals it exactly.
//
// Each function states when it is exact. The code is written so that contraction into fma
// (-ffp-contract=fast in a consumer's build) cannot change it: no a * b + c appears.
#pragma once

#include <cmath>

#include "celldda/exact/ieee.hpp"

namespace celldda::exact {

/// hi + lo with hi = fl(hi + lo) and |lo| <= ulp(hi) / 2: the canonical pair for a value, so
/// two pairs are equal exactly when their values are, and order lexicographically.
struct TwoTerm {
  double hi;
  double lo;
};

/// a + b exactly (Knuth's TwoSum, 6 flops). Exact for all finite a, b whose sum does not
/// overflow, subnormals included: addition of subnormals is exact.
CELLDDA_HOT_INLINE TwoTerm two_sum(double a, double b) {
  const double s = a + b;
  const double b_virtual = s - a;
  const double a_virtual = s - b_virtual;
  return {s, (a - a_virtual) + (b - b_virtual)};
}

/// a * b exactly, with one fma. Exact when the product neither overflows nor has bits
/// below 2^-1074 (then fma(a, b, -p) is the representable error): callers check this with
/// product_is_exact().
CELLDDA_HOT_INLINE TwoTerm two_product(double a, double b) {
  const double p = a * b;
  return {p, std::fma(a, b, -p)};
}

/// A sufficient condition for two_product(a, b) to be exact: either factor is zero, or the
/// rounded product p lies in [2^-969, 2^1023]. Then the exact product's lowest bit is at least
/// 2^(-969 - 105) = 2^-1074 (two 53-bit significands), so the error is representable.
inline bool product_is_exact(double a, double b, double p) {
  const double magnitude = std::fabs(p);
  return a == 0 || b == 0 || (magnitude >= 0x1p-969 && magnitude <= 0x1p1023);
}

/// Exact comparison of two canonical pairs: -1, 0 or +1 as x <, ==, > y.
/// Canonical (hi = fl(hi + lo)) makes hi monotone in the value, so hi decides unless equal.
inline int compare(TwoTerm x, TwoTerm y) {
  if (x.hi != y.hi) return x.hi < y.hi ? -1 : 1;
  if (x.lo != y.lo) return x.lo < y.lo ? -1 : 1;
  return 0;
}

}  // namespace celldda::exact
