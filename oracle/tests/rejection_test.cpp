// Every rejection reason of contract section 2, the order in which they are checked, and
// the edges of the int32 index range in both conventions.
#include <array>
#include <cmath>
#include <limits>
#include <stdexcept>

#include <gtest/gtest.h>

#include "celldda_oracle/oracle.hpp"

namespace {

using celldda::Convention;
using celldda::Grid;
using celldda::RayError;
using celldda::oracle::trace;
using Ray = std::array<double, 8>;

constexpr double inf = std::numeric_limits<double>::infinity();
constexpr double nan = std::numeric_limits<double>::quiet_NaN();
constexpr double two_31 = 2147483648.0;

RayError error_of(const Ray& ray, Convention convention = Convention::cell, unsigned level = 0) {
  return trace(ray, Grid{convention, level}, 1000).error;
}

TEST(Rejection, NonFiniteInAnyPosition) {
  for (int i = 0; i < 8; ++i) {
    for (double bad : {nan, inf, -inf}) {
      Ray ray{0, 0, 0, 1, 1, 1, 0, 1};
      ray[i] = bad;
      EXPECT_EQ(error_of(ray), RayError::non_finite) << "position " << i << " value " << bad;
    }
  }
}

TEST(Rejection, ZeroDirectionWithEitherSign) {
  EXPECT_EQ(error_of({0, 0, 0, 0, 0, 0, 0, 1}), RayError::zero_direction);
  EXPECT_EQ(error_of({1, 2, 3, -0.0, 0.0, -0.0, 0, 1}), RayError::zero_direction);
  EXPECT_EQ(error_of({0, 0, 0, 0, 0, 0, 1, 1}), RayError::zero_direction);
}

TEST(Rejection, ReversedRange) {
  EXPECT_EQ(error_of({0, 0, 0, 1, 0, 0, 1, 0}), RayError::reversed_range);
  EXPECT_EQ(error_of({0, 0, 0, 1, 0, 0, 0x1p-1074, 0}), RayError::reversed_range);
  EXPECT_EQ(error_of({0, 0, 0, 1, 0, 0, 0.0, -0.0}), RayError::none);  // -0 == 0
}

TEST(Rejection, ReasonsAreCheckedInOrder) {
  EXPECT_EQ(error_of({nan, 0, 0, 0, 0, 0, 1, 0}), RayError::non_finite);
  EXPECT_EQ(error_of({0, 0, 0, 0, 0, 0, 1, 0}), RayError::zero_direction);
  EXPECT_EQ(error_of({1e300, 0, 0, 1, 0, 0, 1, 0}), RayError::reversed_range);
}

// Node i spans [i, i+1) and cell i spans [i - 1/2, i + 1/2): the last int32 index ends at
// 2^31 for nodes and 2^31 - 1/2 for cells; the first begins at -2^31 and -2^31 - 1/2.
TEST(Rejection, IndexRangeEdgesAtT1) {
  const Ray node_inside{0, 0, 0, two_31 - 0x1p-21, 0, 0, 0, 1};
  const Ray node_outside{0, 0, 0, two_31, 0, 0, 0, 1};
  EXPECT_EQ(error_of(node_inside, Convention::node), RayError::none);
  EXPECT_EQ(error_of(node_outside, Convention::node), RayError::index_out_of_range);
  const Ray cell_inside{0, 0, 0, two_31 - 0.5 - 0x1p-21, 0, 0, 0, 1};
  const Ray cell_outside{0, 0, 0, two_31 - 0.5, 0, 0, 0, 1};
  EXPECT_EQ(error_of(cell_inside, Convention::cell), RayError::none);
  EXPECT_EQ(error_of(cell_outside, Convention::cell), RayError::index_out_of_range);
}

TEST(Rejection, IndexRangeEdgesAtT0) {
  // Moving up from below the range: the index at t0 is what leaves int32.
  const Ray node_inside{0, -two_31, 0, 0, 1, 0, 0, 1};
  const Ray node_outside{0, -two_31 - 0x1p-21, 0, 0, 1, 0, 0, 1};
  EXPECT_EQ(error_of(node_inside, Convention::node), RayError::none);
  EXPECT_EQ(error_of(node_outside, Convention::node), RayError::index_out_of_range);
  const Ray cell_inside{0, 0, -two_31 - 0.5, 0, 0, 1, 0, 1};
  const Ray cell_outside{0, 0, -two_31 - 0.5 - 0x1p-21, 0, 0, 1, 0, 1};
  EXPECT_EQ(error_of(cell_inside, Convention::cell), RayError::none);
  EXPECT_EQ(error_of(cell_outside, Convention::cell), RayError::index_out_of_range);
}

TEST(Rejection, IndexRangeDoesNotDependOnTheLevel) {
  const Ray outside{0, 0, 0, two_31, 0, 0, 0, 1};
  const Ray inside{0, 0, 0, two_31 - 1, 0, 0, 0, 1};
  for (unsigned level : {0u, 3u, 31u}) {
    EXPECT_EQ(error_of(outside, Convention::node, level), RayError::index_out_of_range);
    EXPECT_EQ(error_of(inside, Convention::node, level), RayError::none);
  }
}

TEST(Rejection, HugeProductsAreExactNotOverflowed) {
  // t * d overflows double, not the exact arithmetic: still an index-range rejection.
  EXPECT_EQ(error_of({0, 0, 0, 1e300, 0, 0, 0, 1e300}), RayError::index_out_of_range);
  // A direction too small to move the point out of its cell over a huge range.
  EXPECT_EQ(error_of({0, 0, 0, 0x1p-1074, 0, 0, 0, 1e300}), RayError::none);
}

TEST(Rejection, RejectedAnswersAreEmpty) {
  const auto answer = trace({nan, 0, 0, 1, 0, 0, 0, 1}, Grid{}, 10);
  EXPECT_TRUE(answer.entries.empty());
  EXPECT_FALSE(answer.truncated);
}

TEST(Rejection, LevelAboveTheMaximumIsAProgrammingError) {
  EXPECT_THROW(trace({0, 0, 0, 1, 0, 0, 0, 1}, Grid{Convention::cell, celldda::max_level + 1}, 10),
               std::invalid_argument);
}

}  // namespace
