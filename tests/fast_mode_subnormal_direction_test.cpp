// Fast mode where 1 / d overflows (|d| < 2^-1024): its times then come from a division, not a
// multiplication by an infinite inverse. A crossing at a finite time still needs a distance
// below 2^-50 or so: the ray starts next to a boundary and moves a few ulps in a huge time.
#include <gtest/gtest.h>

#include <cmath>

#include "support/trace_list.hpp"

namespace celldda {
namespace {

TEST(FastModeSubnormalDirection, DividesWhenTheInverseOverflows) {
  // Axis 0 crosses the cell boundary 1/2 at t = 2^-54 / 2^-1030 = 2^976 (exact), t1 = 2^977.
  const Ray<double> ray{{0.5 - 0x1p-54, 0.25, 0.25}, {0x1p-1030, 0, 0}, 0, 0x1p977};
  ASSERT_TRUE(std::isinf(1 / ray.direction[0]));
  const Grid grid{Convention::cell, 0};
  const auto exact = testing::trace_list(ray, grid, Mode::exact);
  const auto fast = testing::trace_list(ray, grid, Mode::fast);
  ASSERT_EQ(exact.result.error, RayError::none);
  ASSERT_EQ(fast.result.error, RayError::none);
  EXPECT_EQ(testing::to_text(exact.entries), "0 0 0 0x0p+0 0x1p+976\n1 0 0 0x1p+976 0x1p+977\n");
  // The division is exact here, so fast mode's list is exact mode's.
  EXPECT_EQ(testing::to_text(fast.entries), testing::to_text(exact.entries));
}

}  // namespace
}  // namespace celldda
