// The exact index of a point on a lattice axis, searched from a rounded guess: the tree walk's
// locations in index space (tree/instant.hpp) and in world space (world/world_tree.hpp) and the
// world traversal's end cells (world/world_exact.hpp) all decide "is the point at or past face
// k?" exactly and let this search find the last face it is at or past.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>

namespace celldda::exact {

/// The largest k in [low, high) with holds(k), for a predicate that holds for every k up to
/// some point and for none after it, given holds(low) and !holds(high): a galloping search
/// out of `guess` (clamped into the range), then bisection. At most about 4 log2(high - low)
/// calls; a right guess takes two.
template <class Holds>
std::int64_t largest_holding(std::int64_t low, std::int64_t high, std::int64_t guess,
                             Holds&& holds) {
  guess = std::min(std::max(guess, low), high - 1);
  if (holds(guess)) {
    low = guess;
    for (std::int64_t stride = 1; stride < high - low; stride *= 2) {
      if (!holds(low + stride)) {
        high = low + stride;
        break;
      }
      low += stride;
    }
  } else {
    high = guess;
    for (std::int64_t stride = 1; stride < high - low; stride *= 2) {
      if (holds(high - stride)) {
        low = high - stride;
        break;
      }
      high -= stride;
    }
  }
  while (high - low > 1) {
    const std::int64_t middle = low + (high - low) / 2;
    (holds(middle) ? low : high) = middle;
  }
  return low;
}

/// A rounded index-space coordinate as a search guess: floor(u + h) when |u| < 2^40, else 0.
inline std::int64_t index_guess(double u, double h) {
  if (!(std::fabs(u) < 0x1p40)) return 0;
  return static_cast<std::int64_t>(std::floor(u + h));
}

/// A point's index on one axis, and whether the point lies exactly on that index's lower face.
struct FaceIndex {
  std::int64_t index;
  bool on_face;
};

/// The largest k in [low, high) with side_of_face(k) >= 0, where side_of_face(k) is the exact
/// sign of the point's coordinate minus face k (nonincreasing in k; >= 0 at low, < 0 at high),
/// and whether that sign is 0 there. The sign at the answer is the one the search saw, so
/// knowing the face costs no extra call unless the answer is `low` itself, never tried.
template <class SideOfFace>
FaceIndex face_index(std::int64_t low, std::int64_t high, std::int64_t guess,
                     SideOfFace&& side_of_face) {
  std::int64_t tried = low - 1;  // the largest k tried with a sign >= 0, and that sign
  int tried_side = 1;
  const auto holds = [&](std::int64_t k) {
    const int side = side_of_face(k);
    if (side >= 0 && k > tried) {
      tried = k;
      tried_side = side;
    }
    return side >= 0;
  };
  const std::int64_t index = largest_holding(low, high, guess, holds);
  const int side = tried == index ? tried_side : side_of_face(index);
  return {index, side == 0};
}

}  // namespace celldda::exact
