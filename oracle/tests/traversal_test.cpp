// Single traversals whose exact answer is known by hand: the contract's own example, the
// block levels' extremes, and a capped ray far too long to enumerate.
#include <array>
#include <chrono>
#include <vector>

#include <gmpxx.h>
#include <gtest/gtest.h>

#include "celldda_oracle/oracle.hpp"

namespace {

using celldda::Convention;
using celldda::Grid;
using celldda::Index3;
using celldda::oracle::Answer;
using celldda::oracle::trace;

struct Expected {
  Index3 ijk;
  mpq_class t_enter;
  mpq_class t_exit;
};

void expect_entries(const Answer& answer, const std::vector<Expected>& expected) {
  ASSERT_EQ(answer.error, celldda::RayError::none);
  ASSERT_EQ(answer.entries.size(), expected.size());
  for (std::size_t i = 0; i < expected.size(); ++i) {
    EXPECT_EQ(answer.entries[i].ijk, expected[i].ijk) << "entry " << i;
    EXPECT_EQ(answer.entries[i].t_enter, expected[i].t_enter) << "entry " << i;
    EXPECT_EQ(answer.entries[i].t_exit, expected[i].t_exit) << "entry " << i;
  }
}

TEST(Traversal, TheContractsZeroLengthExample) {
  const Answer answer = trace({0.5, 0.5, 0.5, 1, -1, 0, 0, 1}, Grid{Convention::node, 0}, 100);
  expect_entries(answer, {{{0, 0, 0}, 0, mpq_class(1, 2)},
                          {{1, 0, 0}, mpq_class(1, 2), mpq_class(1, 2)},
                          {{1, -1, 0}, mpq_class(1, 2), 1}});
}

TEST(Traversal, ThirdsAreExact) {
  // x = 3t crosses 1, 2, 3 at t = 1/3, 2/3, 1; y = -2t starts on 0 moving down, crosses -1
  // at 1/2 and reaches -2 at t1 (still node -2 there: floor).
  const Answer answer = trace({0, 0, 0, 3, -2, 0, 0, 1}, Grid{Convention::node, 0}, 100);
  expect_entries(answer, {{{0, 0, 0}, 0, 0},
                          {{0, -1, 0}, 0, mpq_class(1, 3)},
                          {{1, -1, 0}, mpq_class(1, 3), mpq_class(1, 2)},
                          {{1, -2, 0}, mpq_class(1, 2), mpq_class(2, 3)},
                          {{2, -2, 0}, mpq_class(2, 3), 1},
                          {{3, -2, 0}, 1, 1}});
}

TEST(Traversal, EqualEndsGiveOneZeroLengthEntry) {
  // The corner (1, 1, 1) of nodes, reached at t = 1/2, with the - axis on its boundary.
  const Answer answer = trace({0.5, 1.5, 0.5, 1, -1, 1, 0.5, 0.5}, Grid{Convention::node, 0}, 100);
  expect_entries(answer, {{{1, 1, 1}, mpq_class(1, 2), mpq_class(1, 2)}});
}

TEST(Traversal, LevelThirtyOneHasTwoBlocksPerAxis) {
  // Cells: block 0 spans [-1/2, 2^31 - 1/2), block -2^31 below it.
  const Answer answer = trace({-1, 0, 0, 1, 0, 0, 0, 2}, Grid{Convention::cell, 31}, 100);
  expect_entries(answer,
                 {{{INT32_MIN, 0, 0}, 0, mpq_class(1, 2)}, {{0, 0, 0}, mpq_class(1, 2), 2}});
}

TEST(Traversal, BlocksListTheirOrigins) {
  // Level 3, nodes: x from -9 to 17 meets the blocks at -16, -8, 0, 8 and 16.
  const Answer answer = trace({-9, 3, 3, 1, 0, 0, 0, 26}, Grid{Convention::node, 3}, 100);
  expect_entries(answer, {{{-16, 0, 0}, 0, 1},
                          {{-8, 0, 0}, 1, 9},
                          {{0, 0, 0}, 9, 17},
                          {{8, 0, 0}, 17, 25},
                          {{16, 0, 0}, 25, 26}});
}

TEST(Traversal, AFloatRayIsTracedAtItsExactValue) {
  celldda::Ray<float> ray;
  ray.origin = {0.1f, 0.5f, -0.3f};
  ray.direction = {1.0f, 0.125f, 0.0f};
  ray.t0 = 0.0f;
  ray.t1 = 2.0f;
  const Answer from_ray = trace(ray, Grid{}, 100);
  const Answer widened = trace({0.1f, 0.5f, -0.3f, 1.0f, 0.125f, 0.0f, 0.0f, 2.0f}, Grid{}, 100);
  ASSERT_EQ(from_ray.entries.size(), widened.entries.size());
  for (std::size_t i = 0; i < widened.entries.size(); ++i) {
    EXPECT_EQ(from_ray.entries[i].ijk, widened.entries[i].ijk);
    EXPECT_EQ(from_ray.entries[i].t_enter, widened.entries[i].t_enter);
    EXPECT_EQ(from_ray.entries[i].t_exit, widened.entries[i].t_exit);
  }
  // The first crossing is at the float 0.1f's distance from 1/2, not 0.4.
  EXPECT_EQ(widened.entries[1].t_enter, mpq_class(1, 2) - mpq_class(double(0.1f)));
}

TEST(Traversal, ACappedRayCostsOnlyItsCap) {
  // 2^32 - 1 voxels on x and as many on y: enumerating them would take hours.
  const double start = -2147483648.0;
  const double length = 4294967295.0;
  const auto began = std::chrono::steady_clock::now();
  const Answer answer =
      trace({start, start, 0, 1, 1, 0, 0, length}, Grid{Convention::node, 0}, 1000);
  const auto took = std::chrono::steady_clock::now() - began;
  EXPECT_TRUE(answer.truncated);
  ASSERT_EQ(answer.entries.size(), 1000u);
  EXPECT_EQ(answer.entries.back().ijk, (Index3{INT32_MIN + 999, INT32_MIN + 999, 0}));
  EXPECT_LT(took, std::chrono::seconds(5));  // generous: the real cost is milliseconds
}

}  // namespace
