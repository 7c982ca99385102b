// Exact mode at the ends of the double range, checked by power-of-two scaling: dividing the
// direction by 2^k multiplies every crossing time (B - o) / d by 2^k, and rounding commutes
// with that while both times are normal, so the scaled ray must list the same cells at exactly
// the scaled times. Scaled so that its times lie above 2^1021 or below 2^-960, the copy is
// rounded by the exact search (outside the corrected rounding's proven range), the original
// by the corrected rounding: the two paths must agree. Origins with bits below 1/2 make every
// numerator B - o inexact (n.lo != 0); the rays step each axis alone and all three at once.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "support/trace_list.hpp"

namespace celldda {
namespace {

// The base rays: t in [2, 3.75], so times scaled by 2^1020 lie in [2^1021, 2^1022).
std::vector<Ray<double>> base_rays() {
  return {
      {{0.1, 0.2, 0.3}, {5, 3.75, 2.5}, 2, 3.75},          // each axis steps alone
      {{0.1, -0.2, 0.3}, {-5, 3.75, -2.5}, 2, 3.75},       // moving - on two axes
      {{0.1, 0.1, 0.1}, {10, 10, 10}, 2, 3.75},            // every crossing a triple tie
      {{0.3, 0.3, -0.7}, {5, -5, 5}, 2, 3.75},             // ties with mixed signs
  };
}

// The ray with direction d / 2^k and times t 2^k: the same points at the same parameters.
Ray<double> scale(const Ray<double>& ray, int k) {
  Ray<double> scaled = ray;
  for (double& d : scaled.direction) d = std::ldexp(d, -k);  // exact: the results stay normal
  scaled.t0 = std::ldexp(ray.t0, k);
  scaled.t1 = std::ldexp(ray.t1, k);
  return scaled;
}

void expect_scaled_copy(const Ray<double>& base, int k, Grid grid) {
  const Ray<double> scaled = scale(base, k);
  const auto expected = testing::trace_list(base, grid);
  const auto actual = testing::trace_list(scaled, grid);
  ASSERT_EQ(expected.result.error, RayError::none) << testing::ray_text(base);
  ASSERT_EQ(actual.result.error, RayError::none) << testing::ray_text(scaled);
  std::vector<Entry<double>> rescaled = expected.entries;
  for (Entry<double>& e : rescaled) {
    e.t_enter = std::ldexp(e.t_enter, k);
    e.t_exit = std::ldexp(e.t_exit, k);
  }
  EXPECT_EQ(testing::to_text(actual.entries), testing::to_text(rescaled))
      << "base " << testing::ray_text(base) << " scaled by 2^" << k;
  // The base list has several entries per axis, so the test is not vacuous.
  EXPECT_GE(expected.entries.size(), 8u);
}

TEST(TimeScalingExtremes, TimesAbove2To1021MatchTheCorrectedRounding) {
  for (Convention convention : {Convention::cell, Convention::node})
    for (const Ray<double>& ray : base_rays()) expect_scaled_copy(ray, 1020, Grid{convention, 0});
}

TEST(TimeScalingExtremes, TimesBelow2ToMinus960MatchTheCorrectedRounding) {
  for (Convention convention : {Convention::cell, Convention::node})
    for (const Ray<double>& ray : base_rays()) expect_scaled_copy(ray, -1000, Grid{convention, 0});
}

TEST(TimeScalingExtremes, TheScaledCopiesNeedTheExactFallback) {
  // The base ray's times are all served by the fast paths, the copies' inexact ones are not.
  const Ray<double> base = base_rays()[0];
  const Grid grid{Convention::cell, 0};
  EXPECT_EQ(testing::trace_list(base, grid).result.path_counts.rounding_fallbacks, 0u);
  for (int k : {1020, -1000})
    EXPECT_GT(testing::trace_list(scale(base, k), grid).result.path_counts.rounding_fallbacks, 0u) << k;
}

}  // namespace
}  // namespace celldda
