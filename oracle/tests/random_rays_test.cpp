// The oracle on seeded random rays: the geometric check of traversal_check.hpp, and the
// identities between traversals that the contract implies (levels, the cell/node offset,
// the cap).
#include <algorithm>
#include <array>
#include <cstdio>
#include <random>
#include <string>
#include <vector>

#include <gmpxx.h>
#include <gtest/gtest.h>

#include "celldda_oracle/oracle.hpp"
#include "random_rays.hpp"
#include "traversal_check.hpp"

namespace {

using celldda::Convention;
using celldda::Grid;
using celldda::oracle::Answer;
using celldda::oracle::ExactEntry;
using celldda::oracle::trace;
using namespace celldda::oracle_test;

constexpr std::size_t no_cap = 1000000;

std::string describe(const std::array<double, 8>& ray, Grid grid) {
  std::string text = grid.convention == Convention::cell ? "cell" : "node";
  text += " level " + std::to_string(grid.level) + ":";
  char number[32];
  for (double value : ray) {
    std::snprintf(number, sizeof number, " %a", value);
    text += number;
  }
  return text;
}

/// The level-L list from the level-0 one: c_L(t) is the block of c_0(t), so mapping each
/// voxel to its block origin and merging equal neighbours is the level-L run-length list.
std::vector<ExactEntry> coarsen(const std::vector<ExactEntry>& voxels, unsigned level) {
  std::vector<ExactEntry> blocks;
  const std::int64_t edge = std::int64_t{1} << level;
  for (const ExactEntry& voxel : voxels) {
    ExactEntry block = voxel;
    for (int a = 0; a < 3; ++a) {
      const std::int64_t index = voxel.ijk[a];
      const std::int64_t floor_div = index >= 0 ? index / edge : -((-index + edge - 1) / edge);
      block.ijk[a] = static_cast<std::int32_t>(floor_div * edge);
    }
    if (!blocks.empty() && blocks.back().ijk == block.ijk) {
      blocks.back().t_exit = block.t_exit;
    } else {
      blocks.push_back(block);
    }
  }
  return blocks;
}

bool same_entries(const std::vector<ExactEntry>& a, const std::vector<ExactEntry>& b) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i) {
    if (a[i].ijk != b[i].ijk || a[i].t_enter != b[i].t_enter || a[i].t_exit != b[i].t_exit) {
      return false;
    }
  }
  return true;
}

TEST(RandomRays, PassTheGeometricCheck) {
  std::mt19937_64 rng(test_seed());
  std::size_t zero_length = 0;
  for (int i = 0; i < 4000; ++i) {
    const auto ray = random_ray(rng);
    const Grid grid = random_grid(rng);
    const Answer answer = trace(ray, grid, no_cap);
    ASSERT_EQ(answer.error, celldda::RayError::none) << describe(ray, grid);
    ASSERT_FALSE(answer.truncated);
    for (const ExactEntry& entry : answer.entries) zero_length += entry.t_enter == entry.t_exit;
    const auto problems = check_traversal(ray, grid, answer);
    for (const std::string& problem : problems)
      ADD_FAILURE() << describe(ray, grid) << ": " << problem;
    if (!problems.empty()) return;
  }
  // The generator is meant to produce ties; make sure it still does.
  EXPECT_GT(zero_length, 100u);
}

TEST(RandomRays, LevelsCoarsenTheVoxelTraversal) {
  std::mt19937_64 rng(test_seed() + 1);
  for (int i = 0; i < 2000; ++i) {
    const auto ray = random_ray(rng);
    const Grid grid = random_grid(rng);
    const Answer voxels = trace(ray, Grid{grid.convention, 0}, no_cap);
    const Answer blocks = trace(ray, grid, no_cap);
    ASSERT_TRUE(same_entries(blocks.entries, coarsen(voxels.entries, grid.level)))
        << describe(ray, grid);
  }
}

// Contract section 3: the cell traversal of (o, d) is the node traversal of (o + 1/2, d),
// wherever o + 1/2 is exact in double.
TEST(RandomRays, CellIsNodeShiftedByHalf) {
  std::mt19937_64 rng(test_seed() + 2);
  int compared = 0;
  while (compared < 2000) {
    auto ray = random_ray(rng);
    const Grid grid = random_grid(rng);
    std::array<double, 8> shifted = ray;
    bool exact = true;
    for (int a = 0; a < 3; ++a) {
      shifted[a] = ray[a] + 0.5;
      exact = exact && mpq_class(shifted[a]) == mpq_class(ray[a]) + mpq_class(1, 2);
    }
    if (!exact) continue;
    ++compared;
    const Answer cells = trace(ray, Grid{Convention::cell, grid.level}, no_cap);
    const Answer nodes = trace(shifted, Grid{Convention::node, grid.level}, no_cap);
    ASSERT_TRUE(same_entries(cells.entries, nodes.entries)) << describe(ray, grid);
  }
}

TEST(RandomRays, TheCapKeepsThePrefixAndSaysSo) {
  std::mt19937_64 rng(test_seed() + 3);
  for (int i = 0; i < 1000; ++i) {
    const auto ray = random_ray(rng);
    const Grid grid = random_grid(rng);
    const Answer whole = trace(ray, grid, no_cap);
    const std::size_t size = whole.entries.size();
    ASSERT_GE(size, 1u);
    for (std::size_t cap : {std::size_t{0}, size / 2, size - 1, size, size + 1}) {
      const Answer cut = trace(ray, grid, cap);
      const std::vector<ExactEntry> prefix(whole.entries.begin(),
                                           whole.entries.begin() + std::min(cap, size));
      ASSERT_TRUE(same_entries(cut.entries, prefix)) << describe(ray, grid) << " cap " << cap;
      ASSERT_EQ(cut.truncated, cap < size) << describe(ray, grid) << " cap " << cap;
    }
  }
}

}  // namespace
