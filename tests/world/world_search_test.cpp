// The index search of the world traversal and the tree walk (celldda/exact/index_search.hpp):
// largest_holding finds the last k that holds from any guess, above or below the answer, near
// or far, within its call budget; index_guess gives no guess for coordinates beyond 2^40 (or
// NaN); face_index tells a point on its index's face from one inside it, at no extra call
// when the search tried the answer.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <limits>

#include "celldda/exact/index_search.hpp"

namespace celldda::exact {
namespace {

TEST(WorldSearch, LargestHoldingFindsTheAnswerFromAnyGuess) {
  const std::int64_t low = -1000, high = 1000;  // holds(low), !holds(high)
  // Galloping from the guess takes at most 11 calls (strides 1 .. 1024 cover 2000), leaves a
  // bracket of at most 1024, which bisection closes in at most 10: with the guess, 22.
  const int budget = 22;
  for (std::int64_t answer : {-1000, -999, -1, 0, 1, 37, 998, 999}) {
    for (std::int64_t guess : {low - 5, low, answer - 9, answer - 1, answer, answer + 1,
                               answer + 2, answer + 9, answer + 700, high - 1, high + 5}) {
      int calls = 0;
      const auto holds = [&](std::int64_t k) {
        ++calls;
        EXPECT_GE(k, low);
        EXPECT_LT(k, high);
        return k <= answer;
      };
      EXPECT_EQ(largest_holding(low, high, guess, holds), answer) << answer << " " << guess;
      EXPECT_LE(calls, budget) << answer << " " << guess;
      if (guess == answer) {
        EXPECT_LE(calls, 2) << answer;  // a right guess takes two
      }
    }
  }
}

TEST(WorldSearch, IndexGuessIsTheFloorWithinReachAndZeroBeyond) {
  EXPECT_EQ(index_guess(3.2, 0.5), 3);
  EXPECT_EQ(index_guess(-0.7, 0.5), -1);
  EXPECT_EQ(index_guess(0x1p40 - 1, 0), (std::int64_t{1} << 40) - 1);
  EXPECT_EQ(index_guess(0x1p40, 0), 0);
  EXPECT_EQ(index_guess(-0x1p41, 0.5), 0);
  EXPECT_EQ(index_guess(std::numeric_limits<double>::quiet_NaN(), 0), 0);
  EXPECT_EQ(index_guess(std::numeric_limits<double>::infinity(), 0), 0);
}

TEST(WorldSearch, FaceIndexTellsAPointOnItsFaceFromOneInside) {
  const std::int64_t low = -1000, high = 1000;
  for (double point : {-1000.0, -999.75, -1.0, -0.5, 0.0, 0.25, 37.0, 998.5, 999.0}) {
    const auto answer = static_cast<std::int64_t>(std::floor(point));
    for (std::int64_t guess : {low, answer - 3, answer, answer + 1, high - 1}) {
      int calls = 0;
      const auto side_of_face = [&](std::int64_t k) {
        ++calls;
        const double gap = point - static_cast<double>(k);  // exact: small integers and quarters
        return gap > 0 ? 1 : gap < 0 ? -1 : 0;
      };
      const FaceIndex found = face_index(low, high, guess, side_of_face);
      EXPECT_EQ(found.index, answer) << point << " " << guess;
      EXPECT_EQ(found.on_face, point == std::floor(point)) << point << " " << guess;
      if (guess == answer) {
        EXPECT_LE(calls, 2) << point;  // the answer's sign was seen: no third call
      }
    }
  }
}

}  // namespace
}  // namespace celldda::exact
