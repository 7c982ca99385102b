// The ball lists' bookkeeping (celldda/points/ball_lists.hpp): on random monotone walks of
// neighbouring cells, filtered to the cells some ball reaches as a walk over the lists'
// topology reports them, a ball is tested (listed in the cell and not listed_at the arrival)
// exactly once when the walk meets its box and never otherwise (Claim B).
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cstdint>
#include <cstdio>
#include <random>
#include <vector>

#include "celldda/points/ball_lists.hpp"

namespace celldda::points {
namespace {

bool in_box(const CellBox& box, const Index3& cell) {
  for (int a = 0; a < 3; ++a)
    if (cell[a] < box.lo[a] || cell[a] > box.hi[a]) return false;
  return true;
}

TEST(BallLists, WithoutACellBeforeEveryListedBallIsTested) {
  const CellBox box{{0, 0, 0}, {1, 1, 1}};
  for (const Index3& cell : {Index3{0, 0, 0}, Index3{1, 1, 1}, Index3{1, 0, 1}})
    for (std::uint64_t id : {std::uint64_t{0}, std::uint64_t{1}, std::uint64_t{3}, std::uint64_t{64},
                             std::uint64_t{127}, ListedBall::max_id}) {
      const ListedBall listed = ListedBall::of(id, box, cell);
      EXPECT_EQ(listed.id(), id);
      EXPECT_FALSE(listed.listed_at(arrival_of(false, {}, cell))) << "id " << id;
      EXPECT_FALSE(listed.listed_at(arrival_of(true, {cell[0] + 2, cell[1], cell[2]}, cell))) << "id " << id;
    }
}

TEST(BallLists, ABallIsTestedOnceOnEveryWalkThatMeetsItsBox) {
  const std::uint64_t seed = 20261221;
  std::printf("seed %llu\n", static_cast<unsigned long long>(seed));
  std::mt19937_64 random(seed);
  std::uniform_int_distribution<int> coordinate(-3, 3), width(0, 2), sign(0, 1), axis_count(1, 3);
  std::uint64_t walks_meeting = 0, long_runs = 0;  // long: the walk passes 2+ cells of the box
  for (int trial = 0; trial < 20000; ++trial) {
    std::vector<CellBox> boxes(3);
    for (CellBox& box : boxes)
      for (int a = 0; a < 3; ++a) {
        box.lo[a] = coordinate(random);
        box.hi[a] = box.lo[a] + width(random);
      }
    // A walk from a random cell, each step +-1 on one to three axes, each axis one way.
    std::array<int, 3> direction{};
    for (int& d : direction) d = sign(random) ? 1 : -1;
    Index3 cell{coordinate(random), coordinate(random), coordinate(random)};
    std::vector<Index3> walk{cell};
    for (int step = 0; step < 12; ++step) {
      const int moved = axis_count(random);
      std::array<int, 3> order{0, 1, 2};
      std::shuffle(order.begin(), order.end(), random);
      for (int m = 0; m < moved; ++m) cell[order[m]] += direction[order[m]];
      walk.push_back(cell);
    }
    std::vector<int> tested(boxes.size(), 0), met(boxes.size(), 0), cells_met(boxes.size(), 0);
    bool has_previous = false;
    Index3 previous{};
    for (const Index3& c : walk) {
      bool listing = false;
      for (const CellBox& box : boxes) listing = listing || in_box(box, c);
      if (!listing) continue;  // the lists' topology has no such cell: the walk skips it
      const std::uint64_t arrival = arrival_of(has_previous, previous, c);
      for (std::size_t n = 0; n < boxes.size(); ++n) {
        if (!in_box(boxes[n], c)) continue;
        met[n] = 1;
        ++cells_met[n];
        tested[n] += !ListedBall::of(n, boxes[n], c).listed_at(arrival);
      }
      has_previous = true;
      previous = c;
    }
    for (std::size_t n = 0; n < boxes.size(); ++n) {
      ASSERT_EQ(tested[n], met[n]) << "trial " << trial << " ball " << n;
      walks_meeting += met[n];
      long_runs += cells_met[n] > 1;
    }
  }
  std::printf("walks meeting a box %llu, passing 2+ of its cells %llu\n",
              static_cast<unsigned long long>(walks_meeting), static_cast<unsigned long long>(long_runs));
  EXPECT_GT(walks_meeting, 2000u);  // the walks do meet the boxes, often along several cells
  EXPECT_GT(long_runs, 500u);
}

}  // namespace
}  // namespace celldda::points
