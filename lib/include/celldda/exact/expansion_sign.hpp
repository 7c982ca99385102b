// The exact sign of a short sum of doubles (Shewchuk 1997, Grow-Expansion): the terms are
// folded into a nonoverlapping expansion with two_sum, which is exact, and the sign of an
// expansion is the sign of its largest nonzero component.
#pragma once

#include <array>
#include <cstddef>

#include "celldda/exact/error_free.hpp"

namespace celldda::exact {

/// sign(terms[0] + ... + terms[N-1]) exactly, for finite terms whose partial sums do not
/// overflow.
template <std::size_t N>
int sign_of_sum(const std::array<double, N>& terms) {
  std::array<double, N> expansion{};  // nonoverlapping, increasing magnitude
  std::size_t length = 0;
  for (double term : terms) {
    double carry = term;
    for (std::size_t i = 0; i < length; ++i) {
      const TwoTerm sum = two_sum(carry, expansion[i]);
      expansion[i] = sum.lo;
      carry = sum.hi;
    }
    expansion[length++] = carry;
  }
  for (std::size_t i = length; i-- > 0;)
    if (expansion[i] != 0) return expansion[i] > 0 ? 1 : -1;
  return 0;
}

}  // namespace celldda::exact
