// Fast mode in float orders crossings by their double times (fast_dda.hpp): two crossings of
// different axes whose exact times differ by far more than the double times' errors (3.01 2^-53
// relative) keep their order, even when both round to the same float. The cell between them
// is then listed with zero length, as in exact mode's float list, instead of being skipped by
// a diagonal step (what ordering by the float times did).
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "support/trace_list.hpp"

namespace celldda {
namespace {

using testing::to_text;
using testing::trace_list;

std::vector<Index3> cells(const std::vector<Entry<float>>& entries) {
  std::vector<Index3> result;
  for (const Entry<float>& e : entries) result.push_back(e.ijk);
  return result;
}

// From (0, 2^-30, 0) along (1, 1, 0), cell convention: y crosses 1/2 at 1/2 - 2^-30, x at 1/2,
// both 1/2 in float (its ulp there is 2^-24).
TEST(FastModeFloatOrder, ANearTieWithinAFloatUlpListsTheCellBetween) {
  const Ray<float> ray{{0, 0x1p-30f, 0}, {1, 1, 0}, 0, 1};
  const Grid grid{Convention::cell, 0};
  const auto fast = trace_list(ray, grid, Mode::fast);
  const auto exact = trace_list(ray, grid, Mode::exact);
  const std::vector<Index3> expected{{0, 0, 0}, {0, 1, 0}, {1, 1, 0}};
  EXPECT_EQ(cells(exact.entries), expected) << to_text(exact.entries);
  EXPECT_EQ(cells(fast.entries), expected) << to_text(fast.entries);
  ASSERT_EQ(fast.entries.size(), 3u);
  EXPECT_EQ(fast.entries[1].t_enter, 0.5f);
  EXPECT_EQ(fast.entries[1].t_exit, 0.5f);
}

// Every near-tie of this kind: from 0, one axis offset by +-2^-k (k in [26, 40]), along each
// of the eight diagonals (1, 1, 1) with signs, t in [0, 8], both conventions. The offset
// axis crosses each boundary 2^-k before or after the others (whose crossings tie exactly),
// always within half a float ulp of them; fast mode's cells must be exact mode's.
TEST(FastModeFloatOrder, NearTiesBelowAFloatUlpKeepExactModesCells) {
  int rays = 0, zero_length = 0;
  for (const Convention convention : {Convention::cell, Convention::node})
    for (int k = 26; k <= 40; ++k)
      for (int offset_axis = 0; offset_axis < 3; ++offset_axis)
        for (const float offset_sign : {1.0f, -1.0f})
          for (unsigned signs = 0; signs < 8; ++signs) {
            Ray<float> ray{{0, 0, 0}, {1, 1, 1}, 0, 8};
            for (int a = 0; a < 3; ++a)
              if (signs >> a & 1u) ray.direction[a] = -1;
            ray.origin[offset_axis] = std::ldexp(offset_sign, -k);
            const Grid grid{convention, 0};
            const auto fast = trace_list(ray, grid, Mode::fast);
            const auto exact = trace_list(ray, grid, Mode::exact);
            ASSERT_EQ(cells(fast.entries), cells(exact.entries))
                << "ray " << testing::ray_text(ray) << "\nfast " << to_text(fast.entries)
                << "\nexact " << to_text(exact.entries);
            ++rays;
            for (const Entry<float>& e : fast.entries) zero_length += e.t_enter == e.t_exit;
          }
  EXPECT_EQ(rays, 1440);
  EXPECT_GT(zero_length, rays);  // the cells between near-ties, and the exact ties' own
}

}  // namespace
}  // namespace celldda
