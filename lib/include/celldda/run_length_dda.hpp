// The traversal skeleton shared by the exact and fast modes: it walks the blocks of one level
// and emits the contract's run-length list (section 3), zero-length entries included.
//
// Per axis the state is obvious: the next boundary the ray crosses, how many crossings are
// left (known exactly from the end indices, which bounds the loop and proves termination)
// and the time of the next crossing. Where times come from, and how ties among equal times
// are settled, is the Crossings policy's business (exact_crossings.hpp, fast_crossings.hpp).
//
// An event is the earliest crossing time t; the axes crossing at t split into P (moving +)
// and N (moving -). At t the point already has the new index on P and still the old one on
// N (floor), so when both are non-empty the cell "P stepped, N not" is a zero-length entry.
#pragma once

#include <algorithm>
#include <array>
#include <cstdint>
#include <limits>

#include "celldda/ray.hpp"
#include "celldda/validate.hpp"

namespace celldda {

/// Iterates the run-length list of a valid ray at one level; `next` yields entries in order.
/// Crossings is a policy with `T time_of(int axis, double boundary)` (the crossing time of
/// that axis at that boundary, made current for the axis) and `unsigned earliest(unsigned
/// axes)` (of axes whose times are equal, those whose crossings are truly the earliest).
template <class T, class Crossings>
class RunLengthDDA {
 public:
  /// `span` must come from validate() of this ray in grid.convention, and grid.level must be
  /// at most max_level. `crossings` is the policy, constructed for the same ray.
  RunLengthDDA(const Ray<T>& ray, Grid grid, const VoxelSpan& span, Crossings crossings)
      : crossings_(crossings), enter_(ray.t0), t1_(ray.t1) {
    const std::int64_t edge = std::int64_t{1} << grid.level;
    const double h = index_offset(grid.convention);
    for (int a = 0; a < 3; ++a) {
      Axis& axis = axis_[a];
      const std::int64_t first = block_of(span.first[a], grid.level);
      const std::int64_t last = block_of(span.last[a], grid.level);
      current_[a] = first * edge;
      // Block b spans [b D - h, (b + 1) D - h); moving + it is left at its upper boundary,
      // moving - at its lower one. Boundaries are multiples of 1/2 below 2^33: exact.
      if (last > first) {
        axis.crossings_left = last - first;
        axis.index_step = edge;
        axis.boundary = static_cast<double>((first + 1) * edge) - h;
        positive_axes_ |= 1u << a;
      } else if (last < first) {
        axis.crossings_left = first - last;
        axis.index_step = -edge;
        axis.boundary = static_cast<double>(first * edge) - h;
      }
      axis.boundary_step = static_cast<double>(axis.index_step);
      axis.time = axis.crossings_left > 0 ? crossings_.time_of(a, axis.boundary) : never;
    }
  }

  /// The next entry; false once the list is exhausted.
  bool next(Entry<T>& entry) {
    if (has_pending_) {
      entry = pending_;
      has_pending_ = false;
      return true;
    }
    if (finished_) return false;
    const T t = std::min(std::min(axis_[0].time, axis_[1].time), axis_[2].time);
    if (t == never) {
      entry = {coordinates(current_), enter_, t1_};
      finished_ = true;
      return true;
    }
    unsigned at_t = (axis_[0].time == t) | (axis_[1].time == t) << 1 | (axis_[2].time == t) << 2;
    if (at_t & (at_t - 1)) at_t = crossings_.earliest(at_t);  // rounded times tie: decide
    entry = {coordinates(current_), enter_, t};
    const unsigned plus = at_t & positive_axes_;
    if (plus != 0 && plus != at_t) {
      std::array<std::int64_t, 3> half_stepped = current_;
      for (int a = 0; a < 3; ++a)
        if (plus >> a & 1u) half_stepped[a] += axis_[a].index_step;
      pending_ = {coordinates(half_stepped), t, t};
      has_pending_ = true;
    }
    for (int a = 0; a < 3; ++a)
      if (at_t >> a & 1u) advance(a);
    enter_ = t;
    return true;
  }

  /// The policy, for its statistics.
  const Crossings& crossings() const { return crossings_; }

 private:
  static constexpr T never = std::numeric_limits<T>::infinity();

  struct Axis {
    double boundary = 0;             // the next boundary crossed
    double boundary_step = 0;        // +-D
    std::int64_t index_step = 0;     // +-D, 0 when the axis never crosses
    std::int64_t crossings_left = 0;
    T time = never;                  // of the next crossing
  };

  void advance(int a) {
    Axis& axis = axis_[a];
    current_[a] += axis.index_step;
    if (--axis.crossings_left == 0) {
      axis.time = never;
      return;
    }
    axis.boundary += axis.boundary_step;
    axis.time = crossings_.time_of(a, axis.boundary);
  }

  // Block origins stay inside int32: they lie between the two validated end voxels' blocks.
  static Index3 coordinates(const std::array<std::int64_t, 3>& c) {
    return {static_cast<std::int32_t>(c[0]), static_cast<std::int32_t>(c[1]),
            static_cast<std::int32_t>(c[2])};
  }

  Crossings crossings_;
  std::array<Axis, 3> axis_{};
  std::array<std::int64_t, 3> current_{};
  unsigned positive_axes_ = 0;
  T enter_;
  T t1_;
  Entry<T> pending_{};
  bool has_pending_ = false;
  bool finished_ = false;
};

}  // namespace celldda
