// Every rejection reason of contract section 2, in both precisions and every mode, and the
// order in which they are checked. Nothing is traced for a rejected ray.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <limits>

#include "support/trace_list.hpp"

namespace celldda {
namespace {

template <class T>
Ray<T> make(T ox, T oy, T oz, T dx, T dy, T dz, T t0, T t1) {
  return {{ox, oy, oz}, {dx, dy, dz}, t0, t1};
}

template <class T>
void expect_rejected(const Ray<T>& ray, Grid grid, RayError reason) {
  for (Mode mode : {Mode::exact, Mode::seed, Mode::fast}) {
    const auto traced = testing::trace_list(ray, grid, mode);
    EXPECT_EQ(traced.result.error, reason)
        << "expected '" << describe(reason) << "', got '" << describe(traced.result.error)
        << "' in mode " << mode_name(mode) << " for ray " << testing::ray_text(ray);
    EXPECT_TRUE(traced.entries.empty());
  }
}

template <class T>
void expect_valid(const Ray<T>& ray, Grid grid) {
  for (Mode mode : {Mode::exact, Mode::fast}) {
    const auto traced = testing::trace_list(ray, grid, mode);
    EXPECT_EQ(traced.result.error, RayError::none) << testing::ray_text(ray);
    EXPECT_FALSE(traced.entries.empty());
  }
}

template <class T>
class Rejection : public ::testing::Test {};
using Precisions = ::testing::Types<float, double>;
TYPED_TEST_SUITE(Rejection, Precisions);

constexpr Grid cell0{Convention::cell, 0};
constexpr Grid node0{Convention::node, 0};

TYPED_TEST(Rejection, NonFiniteInAnyComponent) {
  using T = TypeParam;
  const T nan = std::numeric_limits<T>::quiet_NaN();
  const T inf = std::numeric_limits<T>::infinity();
  for (int component = 0; component < 8; ++component) {
    for (T bad : {nan, inf, -inf}) {
      T v[8] = {0, 0, 0, 1, 0, 0, 0, 1};
      v[component] = bad;
      for (Grid grid : {cell0, node0})
        expect_rejected(make<T>(v[0], v[1], v[2], v[3], v[4], v[5], v[6], v[7]), grid,
                        RayError::non_finite);
    }
  }
}

TYPED_TEST(Rejection, ZeroDirectionWithEitherSignOfZero) {
  using T = TypeParam;
  expect_rejected(make<T>(0.5, 0.5, 0.5, 0, 0, 0, 0, 1), cell0, RayError::zero_direction);
  expect_rejected(make<T>(0.5, 0.5, 0.5, -0.0, 0, -0.0, 0, 1), node0, RayError::zero_direction);
  expect_rejected(make<T>(1, 2, 3, -0.0, -0.0, -0.0, 2, 2), cell0, RayError::zero_direction);
}

TYPED_TEST(Rejection, ReversedRange) {
  using T = TypeParam;
  expect_rejected(make<T>(0, 0, 0, 1, 0, 0, 1, 0), cell0, RayError::reversed_range);
  const T below_zero = -std::numeric_limits<T>::denorm_min();
  expect_rejected(make<T>(0, 0, 0, 1, 1, 1, 0, below_zero), node0, RayError::reversed_range);
}

TYPED_TEST(Rejection, IndexOutsideInt32AtEitherEnd) {
  using T = TypeParam;
  const T two31 = T(2147483648.0);
  // At t0: voxel 2^31 in both conventions.
  expect_rejected(make<T>(two31, 0, 0, 1, 0, 0, 0, 1), node0, RayError::index_out_of_range);
  expect_rejected(make<T>(0, two31, 0, 0, -1, 0, 0, 1), cell0, RayError::index_out_of_range);
  // At t1 only: the ray walks out of range.
  expect_rejected(make<T>(0, 0, 0, 1, 0, 0, 0, T(3e9)), cell0, RayError::index_out_of_range);
  expect_rejected(make<T>(0, 0, 0, 0, 0, -1, 0, T(3e9)), node0, RayError::index_out_of_range);
  // Far beyond: an overflowing point is out of range, not a crash.
  const T big = std::numeric_limits<T>::max();
  expect_rejected(make<T>(0, 0, 0, big, 0, 0, 0, big), cell0, RayError::index_out_of_range);
  // Just inside: the lowest index, -2^31, and node 2^31 - 1 (in float the nearest to
  // 2^31 - 1/2 below 2^31 is 2^31 - 128).
  expect_valid(make<T>(-two31, 0, 0, 1, 0, 0, 0, 1), node0);
  expect_valid(make<T>(T(-two31 - T(0.5)), 0, 0, 1, 0, 0, 0, 1), cell0);
  expect_valid(make<T>(std::nextafter(two31, T(0)), 0, 0, -1, 0, 0, 0, 1), node0);
}

TYPED_TEST(Rejection, EndOneVoxelPastEitherInt32End) {
  using T = TypeParam;
  // From node 2^31 - 128 (a float too) the ray reaches x = 2^31, voxel 2^31, exactly at t1 = 128:
  // one voxel past the top is already out; stopping short at t1 = 64 is valid.
  const T below_top = T(2147483648.0 - 128.0);
  expect_rejected(make<T>(below_top, 0, 0, 1, 0, 0, 0, 128), node0, RayError::index_out_of_range);
  expect_valid(make<T>(below_top, 0, 0, 1, 0, 0, 0, 64), node0);
  // Downwards from -2^31 the first step below is voxel -2^31 - 1.
  const T bottom = T(-2147483648.0);
  expect_rejected(make<T>(0, bottom, 0, 0, -1, 0, 0, 1), node0, RayError::index_out_of_range);
  expect_valid(make<T>(0, bottom, 0, 0, 1, 0, 0, 1), node0);
}

TEST(RejectionDouble, CellIndexBoundsAreExact) {
  // Cell 2^31 - 1 spans [2^31 - 3/2, 2^31 - 1/2): its upper end is the first point out.
  expect_valid(make<double>(2147483647.25, 0, 0, 1, 0, 0, 0, 0), cell0);
  expect_rejected(make<double>(2147483647.5, 0, 0, 1, 0, 0, 0, 0), cell0, RayError::index_out_of_range);
  expect_rejected(make<double>(-2147483648.5 - 0x1p-21, 0, 0, 1, 0, 0, 0, 0), cell0,
                  RayError::index_out_of_range);
  // A huge origin that cancels exactly against t * d is a valid point near zero.
  expect_valid(make<double>(1e300, 0, 0, -1e300, 0, 0, 1, 1), cell0);
}

TYPED_TEST(Rejection, FirstReasonWins) {
  using T = TypeParam;
  const T nan = std::numeric_limits<T>::quiet_NaN();
  expect_rejected(make<T>(nan, 0, 0, 0, 0, 0, 1, 0), cell0, RayError::non_finite);
  expect_rejected(make<T>(T(3e9), 0, 0, 0, 0, 0, 1, 0), cell0, RayError::zero_direction);
  expect_rejected(make<T>(T(3e9), 0, 0, 1, 0, 0, 1, 0), cell0, RayError::reversed_range);
}

TYPED_TEST(Rejection, LevelAboveMax) {
  using T = TypeParam;
  expect_rejected(make<T>(0, 0, 0, 1, 0, 0, 0, 1), Grid{Convention::cell, max_level + 1},
                  RayError::level_out_of_range);
}

// Level max_level itself is walked: voxels -2 to 2 lie in the level-31 blocks -2^31 and 0,
// whose shared boundary (cell convention) is -1/2, met at t = 3/2.
TYPED_TEST(Rejection, LevelAtMaxIsWalked) {
  using T = TypeParam;
  const Ray<T> ray = make<T>(-2, 0, 0, 1, 0, 0, 0, 4);
  const Grid grid{Convention::cell, max_level};
  for (Mode mode : {Mode::exact, Mode::seed, Mode::fast}) {
    const auto list = testing::trace_list(ray, grid, mode);
    ASSERT_EQ(list.result.error, RayError::none) << describe(list.result.error);
    ASSERT_EQ(list.entries.size(), 2u);
    EXPECT_EQ(list.entries[0].ijk, (Index3{std::numeric_limits<std::int32_t>::min(), 0, 0}));
    EXPECT_EQ(list.entries[1].ijk, (Index3{0, 0, 0}));
    EXPECT_EQ(list.entries[0].t_exit, T(1.5));
  }
}

TYPED_TEST(Rejection, CapCutsAndReports) {
  using T = TypeParam;
  const Ray<T> ray = make<T>(0, 0, 0, 1, 0, 0, 0, 100);  // 101 entries in cell convention
  for (Mode mode : {Mode::exact, Mode::seed, Mode::fast}) {
    const auto whole = testing::trace_list(ray, cell0, mode, 101);
    EXPECT_FALSE(whole.result.truncated);
    EXPECT_EQ(whole.entries.size(), 101u);
    const auto cut = testing::trace_list(ray, cell0, mode, 10);
    EXPECT_TRUE(cut.result.truncated);
    EXPECT_EQ(cut.entries.size(), 10u);
  }
}

}  // namespace
}  // namespace celldda
