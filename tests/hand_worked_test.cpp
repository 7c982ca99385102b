// Hand-worked traversals, expected lists written out: both conventions, levels 0, 3 and 7.
// Every number is a small dyadic, exact in float, so each case runs in both precisions.
#include <gtest/gtest.h>

#include <vector>

#include "support/trace_list.hpp"

namespace celldda {
namespace {

struct Expected {
  std::int32_t i, j, k;
  double t_enter, t_exit;
};

struct HandCase {
  const char* why;
  Convention convention;
  unsigned level;
  Ray<double> ray;
  std::vector<Expected> expected;
};

Ray<double> ray(double ox, double oy, double oz, double dx, double dy, double dz, double t0, double t1) {
  return {{ox, oy, oz}, {dx, dy, dz}, t0, t1};
}

constexpr Convention cell = Convention::cell;
constexpr Convention node = Convention::node;

const std::vector<HandCase>& hand_cases() {
  static const std::vector<HandCase> cases = {
      // Level 0.
      {"cell: t1 on a boundary crossed in +: trailing zero-length entry", cell, 0,
       ray(0, 0, 0, 1, 0, 0, 0, 0.5), {{0, 0, 0, 0, 0.5}, {1, 0, 0, 0.5, 0.5}}},
      {"node: t1 on a boundary crossed in -: no trailing entry", node, 0,
       ray(0.5, 0, 0, -1, 0, 0, 0, 0.5), {{0, 0, 0, 0, 0.5}}},
      {"cell: start on a boundary crossed in -: leading zero-length entry", cell, 0,
       ray(0.5, 0, 0, -1, 0, 0, 0, 2), {{1, 0, 0, 0, 0}, {0, 0, 0, 0, 1}, {-1, 0, 0, 1, 2}}},
      {"node: diagonal through a corner, same signs: one jump", node, 0,
       ray(0.5, 0.25, 0, 1, 1.5, 0, 0, 1), {{0, 0, 0, 0, 0.5}, {1, 1, 0, 0.5, 1}}},
      {"node: axes crossing one after the other", node, 0,
       ray(0.25, 0.5, 0, 2, 1, 0, 0, 1),
       {{0, 0, 0, 0, 0.375}, {1, 0, 0, 0.375, 0.5}, {1, 1, 0, 0.5, 0.875}, {2, 1, 0, 0.875, 1}}},
      {"cell: mixed-sign corner in three axes", cell, 0,
       ray(0, 0, 0, 1, -1, 1, 0, 1), {{0, 0, 0, 0, 0.5}, {1, 0, 1, 0.5, 0.5}, {1, -1, 1, 0.5, 1}}},
      {"node: a ray on the plane y = 0 belongs to the + side", node, 0,
       ray(-1, 0, 0.5, 1, 0, 0, 0, 1.5), {{-1, 0, 0, 0, 1}, {0, 0, 0, 1, 1.5}}},
      {"cell: t0 == t1 on a corner gives one zero-length entry", cell, 0,
       ray(0.5, -0.5, 0.5, -1, 1, 1, 3, 3), {{-2, 3, 4, 3, 3}}},
      // Level 3: blocks of 8.
      {"node level 3: two block crossings", node, 3,
       ray(1, 2, 3, 1, 0, 0, 0, 20), {{0, 0, 0, 0, 7}, {8, 0, 0, 7, 15}, {16, 0, 0, 15, 20}}},
      {"cell level 3: boundaries at 8b - 1/2", cell, 3,
       ray(1, 2, 3, 1, 0, 0, 0, 20), {{0, 0, 0, 0, 6.5}, {8, 0, 0, 6.5, 14.5}, {16, 0, 0, 14.5, 20}}},
      {"node level 3: mixed-sign tie at a block edge", node, 3,
       ray(7.5, 8.5, 0, 1, -1, 0, 0, 1), {{0, 8, 0, 0, 0.5}, {8, 8, 0, 0.5, 0.5}, {8, 0, 0, 0.5, 1}}},
      {"cell level 3: the same tie, half a voxel over", cell, 3,
       ray(7, 8, 0, 1, -1, 0, 0, 1), {{0, 8, 0, 0, 0.5}, {8, 8, 0, 0.5, 0.5}, {8, 0, 0, 0.5, 1}}},
      {"cell level 3: negative blocks, moving -", cell, 3,
       ray(-0.25, -9, 0, -1, 0, 0, 0, 10),
       {{0, -16, 0, 0, 0.25}, {-8, -16, 0, 0.25, 8.25}, {-16, -16, 0, 8.25, 10}}},
      // Level 7: blocks of 128.
      {"cell level 7: start on a block boundary moving -", cell, 7,
       ray(-0.5, 127.5, 0, -1, 1, 0, 0, 1), {{0, 128, 0, 0, 0}, {-128, 128, 0, 0, 1}}},
      {"node level 7: the same ray crosses y = 128 instead", node, 7,
       ray(-0.5, 127.5, 0, -1, 1, 0, 0, 1), {{-128, 0, 0, 0, 0.5}, {-128, 128, 0, 0.5, 1}}},
      {"node level 7: same-sign diagonal jump through a block corner", node, 7,
       ray(64, 64, 64, 1, 1, 0, -64, 128), {{0, 0, 0, -64, 64}, {128, 128, 0, 64, 128}}},
  };
  return cases;
}

template <class T>
void check_case(const HandCase& c) {
  Ray<T> r;
  for (int a = 0; a < 3; ++a) {
    r.origin[a] = static_cast<T>(c.ray.origin[a]);
    r.direction[a] = static_cast<T>(c.ray.direction[a]);
  }
  r.t0 = static_cast<T>(c.ray.t0);
  r.t1 = static_cast<T>(c.ray.t1);
  std::vector<Entry<T>> expected;
  for (const Expected& e : c.expected)
    expected.push_back({{e.i, e.j, e.k}, static_cast<T>(e.t_enter), static_cast<T>(e.t_exit)});
  const auto traced = testing::trace_list(r, Grid{c.convention, c.level});
  EXPECT_EQ(traced.result.error, RayError::none);
  EXPECT_FALSE(traced.result.truncated);
  EXPECT_EQ(testing::to_text(traced.entries), testing::to_text(expected))
      << c.why << "\nray " << testing::ray_text(r) << " level " << c.level;
}

TEST(HandWorked, DoublePrecision) {
  for (const HandCase& c : hand_cases()) check_case<double>(c);
}

TEST(HandWorked, FloatPrecision) {
  for (const HandCase& c : hand_cases()) check_case<float>(c);
}

}  // namespace
}  // namespace celldda
