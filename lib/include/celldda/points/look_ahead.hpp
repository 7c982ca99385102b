// A point walk's look-ahead (point_hits.hpp): each cell the walk reports goes to the lookup two
// cells later, and meanwhile the bucket cursor may start fetching what that lookup will read.
// Where the buckets are larger than the caches (10^6 balls and more), a lookup's reads are a
// chain of dependent misses (the cell's entry in a tree leaf, then its list, then its balls);
// started a cell or two ahead, they overlap the tests of the cells before. The cells, their
// order, the stop and so every answer stay the walk's: only when the reads start changes.
//
// A cursor opts in with either or both of
//   void prefetch_cell(const Index3& cell);      start what its lookup of `cell` reads first
//   void prefetch_contents(const Index3& cell);  start what that lookup reads next (asked one
//                                                 cell after prefetch_cell, which has had a
//                                                 cell's time to arrive)
// and may say, with
//   bool looks_ahead() const;                    whether the look-ahead is worth its cost
// that it is not: where a cursor's buckets fit in the caches, prefetching only adds the
// lookups it starts, and the walk then visits each cell at once (look_ahead_wanted). A cursor
// without prefetch hooks is never looked ahead for: the delay alone would gain nothing.
#pragma once

#include <array>
#include <type_traits>
#include <utility>

#include "celldda/ray.hpp"

namespace celldda::points {

namespace detail {

template <class Cursor, class = void>
struct has_prefetch_cell : std::false_type {};
template <class Cursor>
struct has_prefetch_cell<Cursor, std::void_t<decltype(std::declval<Cursor&>().prefetch_cell(
                                     std::declval<const Index3&>()))>> : std::true_type {};

template <class Cursor, class = void>
struct has_prefetch_contents : std::false_type {};
template <class Cursor>
struct has_prefetch_contents<Cursor, std::void_t<decltype(std::declval<Cursor&>().prefetch_contents(
                                         std::declval<const Index3&>()))>> : std::true_type {};

// Either prefetch hook: what a look-ahead can tell the cursor of.
template <class Cursor>
constexpr bool has_prefetch_hooks = has_prefetch_cell<Cursor>::value || has_prefetch_contents<Cursor>::value;

template <class Cursor, class = void>
struct has_looks_ahead : std::false_type {};
template <class Cursor>
struct has_looks_ahead<Cursor, std::void_t<decltype(std::declval<const Cursor&>().looks_ahead())>>
    : std::true_type {};

}  // namespace detail

/// Whether a walk should visit its cells through a LookAhead for this cursor: it has a
/// prefetch hook and, if it says so with looks_ahead(), finds the look-ahead worth its cost.
template <class Cursor>
bool look_ahead_wanted(const Cursor& cursor) {
  if constexpr (!detail::has_prefetch_hooks<Cursor>) {
    (void)cursor;
    return false;
  } else if constexpr (detail::has_looks_ahead<Cursor>::value) {
    return cursor.looks_ahead();
  } else {
    (void)cursor;
    return true;
  }
}

/// Holds the walk's last two cells: push() each cell as the walk reports it, then finish()
/// unless a visit stopped the walk. visit(cell, t_enter) returns false to stop.
template <class Cursor, class Visit>
class LookAhead {
 public:
  LookAhead(Cursor& cursor, const Visit& visit) : cursor_(cursor), visit_(visit) {}

  /// The walk's next cell; false when the visit of the cell two before it stopped the walk.
  bool push(const Index3& cell, double t_enter) {
    if constexpr (detail::has_prefetch_cell<Cursor>::value) cursor_.prefetch_cell(cell);
    if constexpr (detail::has_prefetch_contents<Cursor>::value)
      if (held_ > 0) cursor_.prefetch_contents(cells_[held_ - 1].cell);
    if (held_ < 2) {
      cells_[held_++] = {cell, t_enter};
      return true;
    }
    const bool go_on = visit_(cells_[0].cell, cells_[0].t_enter);
    cells_[0] = cells_[1];
    cells_[1] = {cell, t_enter};
    return go_on;
  }

  /// After the walk's last cell: visits the cells still held, in order; false when one stopped.
  bool finish() {
    for (int k = 0; k < held_; ++k)
      if (!visit_(cells_[k].cell, cells_[k].t_enter)) return false;
    held_ = 0;
    return true;
  }

 private:
  struct Held {
    Index3 cell;
    double t_enter;
  };

  Cursor& cursor_;
  const Visit& visit_;
  std::array<Held, 2> cells_{};
  int held_ = 0;  // cells_[0, held_): reported, not yet visited, the oldest first
};

}  // namespace celldda::points
