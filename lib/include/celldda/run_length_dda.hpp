// The traversal skeleton shared by the exact and fast modes: it walks the blocks of one level
// and emits the contract's run-length list (section 3), zero-length entries included.
//
// Per axis the state is obvious: the next boundary crossing, the one after it, and how many
// crossings are left (known exactly from the end indices, which bounds the loop and proves
// termination). The crossing after the next is computed ahead so that its cost overlaps the
// following steps instead of lengthening the chain from one step to the next. Where crossing
// times come from and how crossings with equal rounded times compare exactly is the Crossings
// policy's business (exact_dda.hpp, fast_dda.hpp).
//
// An event is the earliest crossing time t; the axes crossing at t split into P (moving +)
// and N (moving -). At t the point already has the new index on P and still the old one on
// N (floor), so when both are non-empty the cell "P stepped, N not" is a zero-length entry.
//
// Levels and restarts: the iterator walks any level and starts from any VoxelSpan, with the
// ray's t0 and t1 as the first entry's and last entry's times. A tree adapter that finds a
// block entry worth descending into restarts a finer iterator over that entry: the same ray
// with t0, t1 set to the entry's times, and the span of voxels the entry covers. Crossing
// times depend only on (boundary - o) / d, so the finer list's times agree bit for bit with
// the coarser one's. The span's ends are the voxels at the entry's ends, taken as limits
// where the entry's run is open: at an end reached by a crossing in + the run is closed at
// its start and open at its exit, in - the other way round (contract section 3).
#pragma once

#include <algorithm>
#include <array>
#include <cstdint>
#include <limits>

#include "celldda/exact/ieee.hpp"
#include "celldda/ray.hpp"
#include "celldda/validate.hpp"

namespace celldda {

/// Iterates the run-length list of a valid ray at one level; `next` yields entries in order.
///
/// Crossings is a policy with a type `Crossing` that has a member `time` (the crossing's time
/// rounded to T, or to a wider type whose rounding to T is then monotone: the list is ordered
/// by these times and reports them rounded to T), a function `Crossing crossing(int axis,
/// double boundary)`, and `int compare(int a, const Crossing&, int b, const Crossing&)`, the
/// sign of the difference of the two crossings' times, asked only when their `time`s are
/// equal.
template <class T, class Crossings>
class RunLengthDDA {
 public:
  /// `span` must come from validate() of this ray in grid.convention, and grid.level must be
  /// at most max_level. `crossings` is the policy, constructed for the same ray.
  RunLengthDDA(const Ray<T>& ray, Grid grid, const VoxelSpan& span, Crossings crossings)
      : crossings_(crossings), enter_(ray.t0), t1_(ray.t1) {
    set_up(grid, span);
  }

  /// The same with the policy Crossings(ray), made in place: what trace() does in exact mode.
  /// A copy of a policy just made waits for it where its wide loads cannot take their data from
  /// the narrower stores still in flight: built with -march=native (AVX-512), g++ 12 copies in
  /// 64-byte moves, and scripts/bench's exact set-up of a short ray took 56 ns instead of 31.
  RunLengthDDA(const Ray<T>& ray, Grid grid, const VoxelSpan& span)
      : crossings_(ray), enter_(ray.t0), t1_(ray.t1) {
    set_up(grid, span);
  }

  /// The next entry; false once the list is exhausted. Inline: a call would keep the state in
  /// memory between steps and cost a fifth of an exact step.
  CELLDDA_HOT_INLINE bool next(Entry<T>& entry) {
    if (state_ != State::stepping) return pending_or_end(entry);  // one test on the common path
    // One axis strictly first: the common step. Branches on which axis (predicted, so the
    // next step's work starts before this one's comparisons resolve) and constant indices
    // (so each axis's state can stay in registers).
    const Time n0 = axis_[0].next.time, n1 = axis_[1].next.time, n2 = axis_[2].next.time;
    if (n0 < n1 && n0 < n2) return step_alone<0>(entry, n0);
    if (n1 < n0 && n1 < n2) return step_alone<1>(entry, n1);
    if (n2 < n0 && n2 < n1) return step_alone<2>(entry, n2);
    const Time t = std::min(std::min(n0, n1), n2);
    if (t == never) {
      entry = {current_, enter_, t1_};
      state_ = State::finished;
      return true;
    }
    const unsigned at_t = (axis_[0].next.time == t) | (axis_[1].next.time == t) << 1 |
                          (axis_[2].next.time == t) << 2;
    entry = {current_, enter_, static_cast<T>(t)};
    enter_ = static_cast<T>(t);
    // Rounded times tie: decide which crossings are truly first, then step them together.
    const unsigned crossing = earliest(at_t);
    const unsigned plus = crossing & positive_axes_;
    if (plus != 0 && plus != crossing) {
      Index3 half_stepped = current_;
      for (int a = 0; a < 3; ++a)
        if (plus >> a & 1u) half_stepped[a] = stepped(half_stepped[a], axis_[a].index_step);
      pending_ = {half_stepped, enter_, enter_};
      state_ = State::pending;
    }
    for (int a = 0; a < 3; ++a)
      if (crossing >> a & 1u) advance(a);
    return true;
  }

  /// The policy, for its statistics.
  const Crossings& crossings() const { return crossings_; }

 private:
  using Crossing = typename Crossings::Crossing;
  using Time = decltype(Crossing::time);  // T, or wider (fast mode in float orders by double)
  static constexpr Time never = std::numeric_limits<Time>::infinity();

  // Every member is set by set_up_axis (no default values: zeroing the three axes first would
  // cost a set-up as much as a few of its crossings).
  struct Axis {
    Crossing next;               // the next crossing; time `never` when none is left
    Crossing following;          // the one after it, when crossings_left > 1, else `never`
    double following_boundary;
    double boundary_step;        // +-D
    std::int64_t index_step;     // +-D, 0 when the axis never crosses
    std::int64_t crossings_left;
  };

  void set_up(Grid grid, const VoxelSpan& span) {
    const std::int64_t edge = std::int64_t{1} << grid.level;
    const double h = index_offset(grid.convention);
    const auto set_up_block_axis = [&](int a) {
      set_up_axis(a, block_of(span.first[a], grid.level), block_of(span.last[a], grid.level), edge, h);
    };
    set_up_block_axis(0);  // unrolled: a loop's exit is one more branch to mispredict
    set_up_block_axis(1);
    set_up_block_axis(2);
  }

  // Axis a from block `first` to block `last` (block origins are multiples of `edge`). The
  // direction's sign is selected, not branched on: a set-up is a few dozen instructions, and a
  // mispredicted branch on a random direction would cost as much as all of them.
  CELLDDA_HOT_INLINE void set_up_axis(int a, std::int64_t first, std::int64_t last, std::int64_t edge,
                                      double h) {
    Axis& axis = axis_[a];
    const bool up = last > first;
    const std::int64_t sign = static_cast<std::int64_t>(up) - static_cast<std::int64_t>(last < first);
    current_[a] = static_cast<std::int32_t>(first * edge);  // a block origin: inside int32
    axis.crossings_left = (last - first) * sign;
    axis.index_step = edge * sign;
    axis.boundary_step = static_cast<double>(axis.index_step);
    positive_axes_ |= static_cast<unsigned>(up) << a;
    if (axis.crossings_left == 0) {
      Crossing none{};  // value-initialized: a policy's Crossing may hold more than its time
      none.time = never;
      axis.next = axis.following = none;
      axis.following_boundary = 0;
      return;
    }
    // Block b spans [b D - h, (b + 1) D - h); moving + it is left at its upper boundary,
    // moving - at its lower one. Boundaries are multiples of 1/2 below 2^33: exact.
    const double boundary = static_cast<double>((first + up) * edge) - h;
    axis.next = crossings_.crossing(a, boundary);
    // With one crossing left there is no following one: rather than branch on that, this
    // rounds the same crossing again (a rounding costs less than a mispredicted branch) and
    // drops its time.
    const bool more = axis.crossings_left > 1;
    axis.following_boundary = boundary + axis.boundary_step * static_cast<double>(more);
    axis.following = crossings_.crossing(a, axis.following_boundary);
    axis.following.time = exact::select(more, axis.following.time, never);
  }

  // Of the axes in `axes` (two or three, equal rounded times), those whose crossings are
  // truly the earliest.
  unsigned earliest(unsigned axes) {
    int best = axes & 1u ? 0 : 1;
    unsigned result = 1u << best;
    for (int a = best + 1; a < 3; ++a) {
      if (!(axes >> a & 1u)) continue;
      const int order = crossings_.compare(a, axis_[a].next, best, axis_[best].next);
      if (order < 0) {
        best = a;
        result = 1u << a;
      } else if (order == 0) {
        result |= 1u << a;
      }
    }
    return result;
  }

  // The entry left pending by a zero-length split, or false at the end of the list.
  bool pending_or_end(Entry<T>& entry) {
    if (state_ == State::finished) return false;
    entry = pending_;
    state_ = State::stepping;
    return true;
  }

  template <int a>
  CELLDDA_HOT_INLINE bool step_alone(Entry<T>& entry, Time t) {
    entry = {current_, enter_, static_cast<T>(t)};
    enter_ = static_cast<T>(t);
    advance(a);
    return true;
  }

  CELLDDA_HOT_INLINE void advance(int a) {
    Axis& axis = axis_[a];
    current_[a] = stepped(current_[a], axis.index_step);
    axis.next = axis.following;
    if (--axis.crossings_left > 1) {
      axis.following_boundary += axis.boundary_step;
      axis.following = crossings_.crossing(a, axis.following_boundary);
    } else {
      axis.following.time = never;
    }
  }

  // The block origin one step on. It stays inside int32, between the two validated end
  // voxels' blocks, though the step (up to 2^31 at level 31) may not: the sum is taken wide.
  static std::int32_t stepped(std::int32_t origin, std::int64_t step) {
    return static_cast<std::int32_t>(origin + step);
  }

  Crossings crossings_;
  std::array<Axis, 3> axis_;
  // Stepping on, a zero-length entry's successor pending (next() returns it first), or done.
  enum class State : unsigned char { stepping, pending, finished };

  Index3 current_;  // set by set_up_axis
  unsigned positive_axes_ = 0;
  T enter_;
  T t1_;
  Entry<T> pending_;  // read only in State::pending, which is set with it
  State state_ = State::stepping;
};

}  // namespace celldda
