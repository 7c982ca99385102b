// Whether a sum rounds: the properties that add an offset (o + 1/2, o + k 2^L) hold only where
// the sum is exact in the ray's precision.
#pragma once

namespace celldda::props {

/// a + b is exact in T: Knuth's TwoSum error term is zero. Exact for finite a, b whose sum
/// does not overflow, in float as in double (T's own arithmetic, no wider type needed).
template <class T>
bool adds_exactly(T a, T b) {
  const T sum = a + b;
  const T b_virtual = sum - a;
  const T a_virtual = sum - b_virtual;
  return (a - a_virtual) + (b - b_virtual) == 0;
}

}  // namespace celldda::props
