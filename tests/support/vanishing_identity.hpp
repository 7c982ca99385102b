// Test support: the vanishing identity both sign filters are tested on (filtered_value_test.cpp,
// bounded_double_test.cpp). (a + b)(c + d)(e + a) - S e - S a with S = ac + ad + bc + bd, plus
// a small double delta, is exactly delta, while a filter's roundings leave residues of the size
// of its error bound: a bound that misses any rounding decides a residue's sign, a sound one
// says undecided or delta's sign. Inputs are multiples of 2^-50 below 2^30, as both filters'
// conditions ask.
#pragma once

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <random>

#include "celldda/exact/expansion.hpp"

namespace celldda::exact::filter_tests {

template <class N>
N vanishing_plus(const std::array<double, 5>& v, double delta) {
  const N a(v[0]), b(v[1]), c(v[2]), d(v[3]), e(v[4]);
  const N s = a * c + a * d + b * c + b * d;
  return (a + b) * (c + d) * (e + a) - s * e - s * a + N(delta);
}

/// 20000 seeded identities (the seed printed): every sign the filter N decides is the exact
/// one, and both outcomes occur (large deltas decided, small ones and zero not).
template <class N>
void expect_decided_signs_exact(std::uint64_t seed) {
  std::printf("seed %llu\n", static_cast<unsigned long long>(seed));
  std::mt19937_64 random(seed);
  std::uniform_int_distribution<std::int64_t> significand(-(std::int64_t{1} << 40),
                                                           std::int64_t{1} << 40);
  std::uniform_int_distribution<int> exponent(-50, -10), delta_exponent(-100, 40);
  const auto sign_of = [](double x) { return (x > 0) - (x < 0); };
  int decided_nonzero = 0, undecided = 0;
  for (int i = 0; i < 20000; ++i) {
    std::array<double, 5> v{};
    for (double& x : v) x = std::ldexp(static_cast<double>(significand(random)), exponent(random));
    const double delta = i % 3 == 0 ? 0.0 : std::ldexp(i % 2 ? 1.0 : -1.0, delta_exponent(random));
    const int exact = vanishing_plus<Expansion>(v, delta).sign();
    ASSERT_EQ(exact, sign_of(delta));  // the identity holds exactly
    const int filtered = vanishing_plus<N>(v, delta).sign();
    ASSERT_TRUE(filtered == exact || filtered == N::undecided)
        << std::hexfloat << v[0] << " " << v[1] << " " << v[2] << " " << v[3] << " " << v[4]
        << " delta " << delta << ": filter " << filtered << ", exact " << exact;
    decided_nonzero += filtered == exact && exact != 0;
    undecided += filtered == N::undecided;
  }
  EXPECT_GT(decided_nonzero, 1000);
  EXPECT_GT(undecided, 1000);
}

}  // namespace celldda::exact::filter_tests
