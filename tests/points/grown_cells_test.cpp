// grown_cells.hpp on its own: Claim 1's reach from a radius and a map, and Claim 2's looking
// (each cell of the boxes around a walk's reported cells looked into once per run of
// consecutive reported cells whose boxes hold it), checked by counting against the definition.
#include <gtest/gtest.h>

#include <array>
#include <cstdint>
#include <cstdio>
#include <map>
#include <random>
#include <vector>

#include "celldda/points/grown_cells.hpp"

namespace celldda::points {
namespace {

world::AxisMap scaled(double x, double y, double z) {
  world::AxisMap map;
  EXPECT_EQ(world::AxisMap::make({0, 0, 0}, {x, y, z}, map), world::MapError::none);
  return map;
}

TEST(Reach, IsOnePlusTheWholeVoxelsARadiusSpans) {
  std::array<std::int64_t, 3> k{};
  ASSERT_TRUE(reach_of(0, scaled(1, 1, 1), 0, k));
  EXPECT_EQ(k, (std::array<std::int64_t, 3>{1, 1, 1}));
  ASSERT_TRUE(reach_of(0.5, scaled(1, 0.25, -2), 0, k));  // 0.5, 2 and 0.25 voxels
  EXPECT_EQ(k, (std::array<std::int64_t, 3>{1, 3, 1}));
  ASSERT_TRUE(reach_of(2, scaled(1, 1, 1), 3, k));  // an integer radius and a displacement
  EXPECT_EQ(k, (std::array<std::int64_t, 3>{6, 6, 6}));
}

TEST(Reach, NeverBelowTheExactQuotientsFloor) {
  // Exact quotients (of the doubles): 0.3 / 0.1 = 2.99999999999999983..., RN 2.9999999999999996:
  // floor 2, reach 3. 0.9 / 0.3 = 3.0000000000000001..., RN 3: floor 3, reach 4.
  // 1.095 / 0.219 = 4.99999999999999987..., RN 5: reach 6, one more than needed (safe).
  std::array<std::int64_t, 3> k{};
  ASSERT_TRUE(reach_of(0.3, scaled(0.1, 0.3, 0.219), 0, k));
  EXPECT_EQ(k, (std::array<std::int64_t, 3>{3, 2, 2}));
  ASSERT_TRUE(reach_of(0.9, scaled(0.3, 1, 1), 0, k));
  EXPECT_EQ(k[0], 4);
  ASSERT_TRUE(reach_of(1.095, scaled(0.219, 1, 1), 0, k));
  EXPECT_EQ(k[0], 6);
}

TEST(Reach, RefusesARadiusOfMoreThanMaxReachVoxels) {
  std::array<std::int64_t, 3> k{7, 7, 7};
  EXPECT_FALSE(reach_of(static_cast<double>(max_reach), scaled(1, 1, 1), 0, k));
  EXPECT_FALSE(reach_of(1, scaled(0x1p-20, 1, 1), 0, k));
  EXPECT_EQ(k, (std::array<std::int64_t, 3>{7, 7, 7}));
}

// A walk's reported cells: monotone on each axis, with face, edge, corner and longer steps.
std::vector<Index3> random_walk(std::mt19937_64& random, int length) {
  std::array<int, 3> sign{};
  for (int& s : sign) s = random() % 2 ? 1 : -1;
  std::vector<Index3> walk{{static_cast<std::int32_t>(random() % 9) - 4, 0, 3}};
  std::uniform_int_distribution<int> small(0, 1), long_jump(2, 6), kind(0, 9);
  while (static_cast<int>(walk.size()) < length) {
    Index3 next = walk.back();
    bool moved = false;
    for (int a = 0; a < 3; ++a) {
      const int step = kind(random) == 0 ? long_jump(random) : small(random);
      next[a] += sign[a] * step;
      moved = moved || step != 0;
    }
    if (moved) walk.push_back(next);
  }
  return walk;
}

bool in_box(const Index3& n, const Index3& c, const std::array<std::int64_t, 3>& k) {
  for (int a = 0; a < 3; ++a)
    if (n[a] < c[a] - k[a] || n[a] > c[a] + k[a]) return false;
  return true;
}

TEST(LookIntoNewCells, EachCellOncePerRunOfBoxesHoldingIt) {
  const std::uint64_t seed = 20261217;
  std::printf("seed %llu\n", static_cast<unsigned long long>(seed));
  std::mt19937_64 random(seed);
  const std::array<std::array<std::int64_t, 3>, 4> reaches{
      {{1, 1, 1}, {2, 1, 3}, {0, 0, 0}, {1, 4, 2}}};
  for (int trial = 0; trial < 200; ++trial) {
    const std::array<std::int64_t, 3>& k = reaches[trial % reaches.size()];
    const std::vector<Index3> walk = random_walk(random, 12);
    std::map<Index3, int> looked;
    for (std::size_t i = 0; i < walk.size(); ++i)
      ASSERT_TRUE(look_into_new_cells(walk[i], i > 0, i > 0 ? walk[i - 1] : walk[i], k,
                                      [&](const Index3& n) {
                                        ++looked[n];
                                        return true;
                                      }));
    // Expected: the number of maximal runs of consecutive walk cells whose box holds n.
    std::map<Index3, int> runs;
    for (std::size_t i = 0; i < walk.size(); ++i)
      for (std::int64_t x = -k[0]; x <= k[0]; ++x)
        for (std::int64_t y = -k[1]; y <= k[1]; ++y)
          for (std::int64_t z = -k[2]; z <= k[2]; ++z) {
            const Index3 n{walk[i][0] + static_cast<std::int32_t>(x),
                           walk[i][1] + static_cast<std::int32_t>(y),
                           walk[i][2] + static_cast<std::int32_t>(z)};
            if (i == 0 || !in_box(n, walk[i - 1], k)) ++runs[n];
          }
    ASSERT_EQ(looked, runs) << "trial " << trial;
    // The walk is monotone, so every run is the only one: each cell looked into once.
    for (const auto& [cell, count] : looked) ASSERT_EQ(count, 1) << "trial " << trial;
  }
}

TEST(LookIntoNewCells, StopsWhenLookSaysSo) {
  int calls = 0;
  EXPECT_FALSE(look_into_new_cells({0, 0, 0}, false, {0, 0, 0}, {1, 1, 1}, [&](const Index3&) {
    return ++calls < 5;
  }));
  EXPECT_EQ(calls, 5);
}

TEST(LookIntoNewCells, LeavesOutCellsBeyondInt32) {
  const std::int32_t top = 2147483647;
  int calls = 0;
  EXPECT_TRUE(look_into_new_cells({top, 0, 0}, false, {0, 0, 0}, {1, 0, 0}, [&](const Index3& n) {
    EXPECT_LE(n[0], top);
    ++calls;
    return true;
  }));
  EXPECT_EQ(calls, 2);
}

}  // namespace
}  // namespace celldda::points
