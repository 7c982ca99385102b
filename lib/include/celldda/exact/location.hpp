// Where the exact point o + t d lies along one axis: floor(o + t d + h), with h = 1/2 for
// cells and 0 for nodes (contract section 1), decided exactly.
#pragma once

#include <array>
#include <cmath>
#include <cstdint>

#if defined(__AVX2__) && defined(__FMA__)
#include <immintrin.h>
#endif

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
  const double guess = std::floor(x + h);  // off by at most one: x + h rounds
  // The answer k satisfies k - h <= o + t d < k + 1 - h; both bounds are exact doubles (k is
  // an integer below 2^41). The common case, x farther than the slack from both faces of the
  // guessed voxel, proves it with two subtractions (side_of's filter, inlined).
  const double lower = guess - h;
  if (x - lower > slack && (lower + 1) - x > slack) return {true, static_cast<std::int64_t>(guess)};
  auto index = static_cast<std::int64_t>(guess);
  for (;;) {
    const double face = static_cast<double>(index) - h;
    if (detail::side_of(o, d, t, x, slack, face, counts) < 0) { --index; continue; }
    if (detail::side_of(o, d, t, x, slack, face + 1, counts) >= 0) { ++index; continue; }
    return {true, index};
  }
}

namespace detail {

// locate_ends_quickly, one point at a time: the portable form, and the reference the vector
// form is tested against.
inline bool locate_ends_quickly_portable(const std::array<double, 3>& o,
                                         const std::array<double, 3>& d, double t0, double t1,
                                         double h, std::array<std::int64_t, 3>& first,
                                         std::array<std::int64_t, 3>& last) {
  std::array<double, 6> voxel{};
  bool proven = true;
  for (int i = 0; i < 6; ++i) {
    const int a = i % 3;
    const double x = std::fma(i < 3 ? t0 : t1, d[a], o[a]);
    const double slack = std::fabs(x) * 0x1p-52 + 0x1p-1073;
    voxel[i] = std::floor(x + h);
    const double lower = voxel[i] - h;
    // An int32 voxel also bounds |x| below 2^40, as locate()'s proof needs, and fails inf.
    const bool in_int32 = voxel[i] >= -0x1p31 && voxel[i] < 0x1p31;
    proven = proven & in_int32 & (x - lower > slack) & ((lower + 1) - x > slack);
  }
  if (!proven) return false;
  for (int a = 0; a < 3; ++a) {
    first[a] = static_cast<std::int64_t>(voxel[a]);
    last[a] = static_cast<std::int64_t>(voxel[a + 3]);
  }
  return true;
}

#if defined(__AVX2__) && defined(__FMA__)
// The same tests on the three axes at once, one end per vector; the fourth lane repeats axis
// z, so it passes or fails with it. (Not a zero lane: inlined, g++ 12 may build one with the
// register form of vmovq, which valgrind 3.19, Debian 12's, whose callgrind counts
// scripts/bench's instructions, cannot decode; and a masked load would wait for the caller's
// stores of o and d instead of taking them forwarded.) Separate multiply and add intrinsics
// keep the slack's two roundings, whatever the build's contraction flags.
inline bool locate_ends_quickly_avx2(const std::array<double, 3>& o, const std::array<double, 3>& d,
                                     double t0, double t1, double h,
                                     std::array<std::int64_t, 3>& first,
                                     std::array<std::int64_t, 3>& last) {
  const __m256d origin = _mm256_setr_pd(o[0], o[1], o[2], o[2]);
  const __m256d direction = _mm256_setr_pd(d[0], d[1], d[2], d[2]);
  const __m256d offset = _mm256_set1_pd(h);
  const __m256d magnitude_bits = _mm256_castsi256_pd(_mm256_set1_epi64x(0x7fffffffffffffff));
  const auto voxel_at = [&](double t, __m256d& proven) {
    const __m256d x = _mm256_fmadd_pd(_mm256_set1_pd(t), direction, origin);
    const __m256d slack = _mm256_add_pd(_mm256_mul_pd(_mm256_and_pd(x, magnitude_bits), _mm256_set1_pd(0x1p-52)),
                                        _mm256_set1_pd(0x1p-1073));
    const __m256d voxel = _mm256_floor_pd(_mm256_add_pd(x, offset));
    const __m256d lower = _mm256_sub_pd(voxel, offset);
    const __m256d upper = _mm256_add_pd(lower, _mm256_set1_pd(1));
    proven = _mm256_and_pd(_mm256_cmp_pd(voxel, _mm256_set1_pd(-0x1p31), _CMP_GE_OQ),
                           _mm256_cmp_pd(voxel, _mm256_set1_pd(0x1p31), _CMP_LT_OQ));
    proven = _mm256_and_pd(proven, _mm256_cmp_pd(_mm256_sub_pd(x, lower), slack, _CMP_GT_OQ));
    proven = _mm256_and_pd(proven, _mm256_cmp_pd(_mm256_sub_pd(upper, x), slack, _CMP_GT_OQ));
    return _mm256_cvttpd_epi32(voxel);
  };
  __m256d proven_first, proven_last;
  const __m128i voxels_first = voxel_at(t0, proven_first);
  const __m128i voxels_last = voxel_at(t1, proven_last);
  if (_mm256_movemask_pd(_mm256_and_pd(proven_first, proven_last)) != 0xf) return false;
  alignas(16) std::int32_t at_first[4], at_last[4];
  _mm_store_si128(reinterpret_cast<__m128i*>(at_first), voxels_first);
  _mm_store_si128(reinterpret_cast<__m128i*>(at_last), voxels_last);
  for (int a = 0; a < 3; ++a) {
    first[a] = at_first[a];
    last[a] = at_last[a];
  }
  return true;
}
#endif

}  // namespace detail

/// The voxels at both ends of a ray, per axis, when locate()'s filter proves all six without
/// help: floor(o_a + t d_a + h) for t = t0 into `first` and t = t1 into `last`. False, with
/// nothing written, when any of the six points is within the filter's slack of a face or its
/// voxel is outside int32; the caller then locates each with locate(), which decides those
/// exactly (and rejects what is out of range). Each test is locate()'s first one (see there for
/// why it proves the voxel); the six are combined without a branch, in vector registers where
/// the build targets AVX2 and FMA, so a set-up pays one predictable branch for them.
inline bool locate_ends_quickly(const std::array<double, 3>& o, const std::array<double, 3>& d,
                                double t0, double t1, double h, std::array<std::int64_t, 3>& first,
                                std::array<std::int64_t, 3>& last) {
#if defined(__AVX2__) && defined(__FMA__)
  return detail::locate_ends_quickly_avx2(o, d, t0, t1, h, first, last);
#else
  return detail::locate_ends_quickly_portable(o, d, t0, t1, h, first, last);
#endif
}

}  // namespace celldda::exact
