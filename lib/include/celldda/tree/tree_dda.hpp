// Exact hierarchical traversal of a sparse tree (tree_view.hpp): the ray is clipped exactly to
// the tree's bounds (or, with Clip::active_bounds, to the box of its active voxels), the top level is walked with exact mode at its block size, and a finer
// exact iterator is restarted only inside the entries of child nodes (run_length_dda.hpp's
// restart design): the same ray, t0 and t1 the entry's rounded times, the span the exact
// voxels at the entry's ends (instant.hpp). Active tiles at any level are blocks of active
// voxels; inactive tiles and absent children are passed over whole, their voxels never visited.
//
// Invariant: for a ray the flat traversal accepts, every active voxel is reported with exactly
// the t_enter and t_exit, bit for bit, that the flat exact level-0 traversal of the same ray
// (ExactDDA, the contract's list) gives that voxel, in the same order, zero-length entries
// included; a tile reported whole has its first voxel's t_enter and its last voxel's t_exit,
// and a visited node the times of the flat exact traversal at its level. (One exception to
// "bit for bit": an exact time 0 may come out as -0 where the flat list has +0 or back, since
// 0 / d takes the sign of whichever tied axis a list reads; as values they are equal.) It holds because
// every time reported is a crossing instant (or t0, t1) correctly rounded, and every list
// restarted inside an entry is that entry's part of the finer list: a finer iterator's first
// and last voxels are the exact voxels at the entry's exact end instants.
//
// Semi-infinite rays: t1 = +inf is taken as the largest finite T, t0 = -inf as the lowest (so
// every reported time is finite); a ray that misses the tree's bounds, an empty tree included,
// ends at once (OpenVDB #1710). No heap allocation: the stack of iterators has the tree's
// fixed depth.
#pragma once

#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <optional>
#include <type_traits>

#include "celldda/exact/path_counts.hpp"
#include "celldda/exact_dda.hpp"
#include "celldda/ray.hpp"
#include "celldda/ray_error.hpp"
#include "celldda/run_length_dda.hpp"
#include "celldda/tree/instant.hpp"
#include "celldda/tree/tree_view.hpp"
#include "celldda/validate.hpp"

namespace celldda::tree {

namespace detail {

template <class Visitor, class = void>
struct reads_values : std::false_type {};
template <class Visitor>
struct reads_values<Visitor, std::enable_if_t<Visitor::reads_values>> : std::true_type {};

}  // namespace detail

/// One hierarchical traversal of one ray through one tree view. Construct, then run() with a
/// visitor that has
///   bool node(const NodeVisit<T>&)      every block examined at a tree level (false: stop)
///   bool active(const ActiveEntry<T>&)  every active voxel, or tile with Tiles::whole
///   bool gap()                          an inactive block or voxel was passed over
/// called in increasing time. A visitor with `static constexpr bool reads_values = true` (on a
/// view with values, tree_view.hpp) has instead
///   bool start(const Index3& voxel, T t) the first voxel of the clipped ray and its time,
///                                        before anything else
///   bool active(const ActiveEntry<T>&, const typename View::Value&)
///                                        every active voxel or tile with its value
///
/// LineT is the ray's line on the lattice: Line (index space, instant.hpp) or world::WorldLine
/// (world space through an axis-aligned map, world/world_tree.hpp). Both give the exact
/// instants' order, rounding and locations the walk needs, and the flat iterator's Crossings.
/// The ray is checked as validate() does with Ends::infinite. With Clip::active_bounds the walk
/// starts and ends at the box of active voxels: every active entry (and gap between two) is the
/// same, the blocks visited are fewer, and start() reports the first voxel of that box's clip.
template <class T, class View, class LineT = Line>
class TreeDDA {
 public:
  /// An index-space ray.
  TreeDDA(const View& view, const Ray<T>& ray, Convention convention, Tiles tiles,
          Clip clip = Clip::tree_bounds)
      : TreeDDA(view, ray, convention, tiles, Line::of(ray, convention), clip) {}

  /// A ray on the lattice `line`, made from this ray in this convention.
  TreeDDA(const View& view, const Ray<T>& ray, Convention convention, Tiles tiles,
          const LineT& line, Clip clip = Clip::tree_bounds)
      : view_(view), ray_(ray), line_(line), crossings_(line.crossings(ray)),
        convention_(convention), tiles_(tiles), clip_(clip) {
    static_assert(View::depth >= 1 && View::depth <= 31, "a tree has 1 to 31 levels of blocks");
    VoxelSpan unused;
    error_ = validate(ray, convention, unused, counts_, Ends::infinite);
    constexpr T largest = std::numeric_limits<T>::max();
    if (ray_.t0 < -largest) ray_.t0 = -largest;
    if (ray_.t1 > largest) ray_.t1 = largest;
  }

  /// Why the ray cannot be traced, or none.
  RayError error() const { return error_; }

  /// Walks the ray through the tree; false when the visitor stopped it, true when it ran to
  /// the end (a rejected ray visits nothing).
  template <class Visitor>
  bool run(Visitor& visitor) {
    if (error_ != RayError::none) return true;
    Instant start{-1, static_cast<double>(ray_.t0)}, end{-1, static_cast<double>(ray_.t1)};
    std::array<std::int64_t, 3> first{}, last{};
    if (!clip(start, end, first, last)) return true;
    if constexpr (detail::reads_values<Visitor>::value) {
      static_assert(has_values_v<View>, "a visitor that reads values needs a view with values");
      const Index3 voxel{static_cast<std::int32_t>(first[0]), static_cast<std::int32_t>(first[1]),
                         static_cast<std::int32_t>(first[2])};  // inside the bounds: int32
      if (!visitor.start(voxel, round_instant<T>(line_, start, counts_))) return false;
    }
    int top = 0;
    open(frames_[0], 0, view_.root(), false, start, end,
         round_instant<T>(line_, start, counts_), round_instant<T>(line_, end, counts_), first,
         last);
    while (top >= 0) {
      Frame& frame = frames_[top];
      Entry<T> entry;
      Instant entry_start, entry_end;
      if (!pull(frame, entry, entry_start, entry_end)) {
        --top;
        continue;
      }
      if (frame.k == View::depth) {  // voxels
        typename View::Handle unused{};
        const bool on = frame.all_active ||
                        view_.probe(View::depth, frame.node, entry.ijk, unused) == NodeState::active;
        if (!on) {
          if (!visitor.gap()) return false;
        } else if (!report(visitor, ActiveEntry<T>{entry.ijk, entry.t_enter, entry.t_exit, 0},
                           frame.all_active ? frame.tile_k : View::depth, frame.node,
                           frame.all_active ? frame.tile_origin : entry.ijk)) {
          return false;
        }
        continue;
      }
      const unsigned level = view_.block_log2(frame.k);
      typename View::Handle child{};
      const NodeState state = view_.probe(frame.k, frame.node, entry.ijk, child);
      if (!visitor.node(NodeVisit<T>{entry.ijk, entry.t_enter, entry.t_exit, level, state}))
        return false;
      if (state == NodeState::inactive) {
        if (!visitor.gap()) return false;
      } else if (state == NodeState::active && tiles_ == Tiles::whole) {
        if (!report(visitor, ActiveEntry<T>{entry.ijk, entry.t_enter, entry.t_exit, level},
                    frame.k, frame.node, entry.ijk))
          return false;
      } else {
        const bool tile = state == NodeState::active;
        const int k = tile ? View::depth : frame.k + 1;
        Frame& below = frames_[top + 1];
        descend(frame, below, k, tile ? frame.node : child, tile, entry, level, entry_start,
                entry_end);
        below.tile_k = frame.k;  // read by the voxels of a tile only
        below.tile_origin = entry.ijk;
        ++top;
      }
    }
    return true;
  }

  /// Exact decisions of the clip and the descents, and their fallbacks.
  const exact::PathCounts& path_counts() const { return counts_; }

 private:
  using Handle = typename View::Handle;
  using Crossings = typename LineT::template Crossings<T>;

  // One level's iterator over one entry (or the clipped ray), with a look-ahead entry: the
  // next entry's block tells which face the current one is left by, hence its exact end.
  struct Frame {
    std::optional<RunLengthDDA<T, Crossings>> dda;
    int k = 0;             // the view's level of the entries: depth for voxels
    Handle node{};         // the node that holds the entries
    bool all_active = false;  // voxels of an active tile
    int tile_k = 0;           // that tile's level and origin in `node`, for its value
    Index3 tile_origin{};
    Entry<T> upcoming{};
    bool has_upcoming = false;
    Instant boundary{};    // where the upcoming entry starts, exactly
    Instant end{};         // where the frame's range ends, exactly
    // The exact voxels at the range's ends (the clip's, or the parent entry's), which are the
    // first entry's first voxel and the last entry's last: at an open end of the clip the voxel
    // at the instant lies outside the range, though maybe inside the entry's block.
    std::array<std::int64_t, 3> first{};
    std::array<std::int64_t, 3> last{};
    bool upcoming_is_first = false;  // the upcoming entry starts the range
    bool pulled_first = false;       // the entry pulled last starts the range
    bool pulled_last = false;        // the entry pulled last ends the range
    // The voxel at `boundary` and at the pulled entry's start, once located: an entry descended
    // into after another one was starts where that one ended, so it is located once.
    std::optional<InstantVoxel> boundary_voxel;
    std::optional<InstantVoxel> start_voxel;
  };

  // An active voxel or tile to the visitor, with the value `probe(k, node, where)` addresses
  // when the visitor reads values.
  template <class Visitor>
  bool report(Visitor& visitor, const ActiveEntry<T>& e, int k, Handle node, const Index3& where) {
    if constexpr (detail::reads_values<Visitor>::value) {
      return visitor.active(e, view_.value(k, node, where));
    } else {
      (void)k, (void)node, (void)where;
      return visitor.active(e);
    }
  }

  unsigned level_of(int k) const { return k == View::depth ? 0 : view_.block_log2(k); }

  void open(Frame& frame, int k, Handle node, bool all_active, const Instant& start,
            const Instant& end, T t_enter, T t_exit, const std::array<std::int64_t, 3>& first,
            const std::array<std::int64_t, 3>& last) {
    VoxelSpan span;
    span.first = first;
    span.last = last;
    const Ray<T> restarted{ray_.origin, ray_.direction, t_enter, t_exit};
    frame.dda.emplace(restarted, Grid{convention_, level_of(k)}, span, crossings_);
    frame.k = k;
    frame.node = node;
    frame.all_active = all_active;
    frame.boundary = start;
    frame.boundary_voxel.reset();
    frame.end = end;
    frame.first = first;
    frame.last = last;
    frame.upcoming_is_first = true;
    frame.has_upcoming = frame.dda->next(frame.upcoming);
  }

  // Opens `frame` over the entry just pulled from `parent`, with the entry's exact voxels at its
  // ends: the parent range's own where the entry starts or ends it; elsewhere the voxel at the
  // start instant unless it lies outside the entry's block (the run is open there), then the
  // one just after it; the end likewise.
  void descend(Frame& parent, Frame& frame, int k, Handle node, bool all_active,
               const Entry<T>& entry, unsigned level, const Instant& start, const Instant& end) {
    std::array<std::int64_t, 3> first = parent.first;
    if (!parent.pulled_first) {
      const InstantVoxel at_start =
          parent.start_voxel ? *parent.start_voxel : locate_voxel(line_, start, counts_);
      first = at_start.at;
      if (!inside(first, entry.ijk, level)) first = at_start.on(Side::after, line_);
    }
    std::array<std::int64_t, 3> last = parent.last;
    if (!parent.pulled_last) {
      const InstantVoxel at_end = locate_voxel(line_, end, counts_);
      parent.boundary_voxel = at_end;  // pull() made `end` the parent's boundary
      last = at_end.at;
      if (!inside(last, entry.ijk, level)) last = at_end.on(Side::before, line_);
    }
    open(frame, k, node, all_active, start, end, entry.t_enter, entry.t_exit, first, last);
  }

  static bool inside(const std::array<std::int64_t, 3>& voxel, const Index3& origin,
                     unsigned level) {
    for (int a = 0; a < 3; ++a)
      if (block_of(voxel[a], level) != block_of(origin[a], level)) return false;
    return true;
  }

  bool pull(Frame& frame, Entry<T>& entry, Instant& start, Instant& end) {
    if (!frame.has_upcoming) return false;
    entry = frame.upcoming;
    start = frame.boundary;
    frame.pulled_first = frame.upcoming_is_first;
    frame.upcoming_is_first = false;
    frame.start_voxel = frame.boundary_voxel;
    frame.has_upcoming = frame.dda->next(frame.upcoming);
    frame.pulled_last = !frame.has_upcoming;
    end = frame.has_upcoming ? transition(line_, entry.ijk, frame.upcoming.ijk) : frame.end;
    frame.boundary = end;
    frame.boundary_voxel.reset();
    return true;
  }

  // Narrows [start, end] to the instants at which the exact point is in the view's bounds (or
  // its active voxels' box), and sets the voxels there; false when there are none.
  bool clip(Instant& start, Instant& end, std::array<std::int64_t, 3>& first,
            std::array<std::int64_t, 3>& last) {
    Index3 lo{}, hi{};
    const bool any = clip_ == Clip::active_bounds ? view_.active_bounds(lo, hi) : view_.bounds(lo, hi);
    if (!any) return false;
    bool start_closed = true, end_closed = true;
    for (int a = 0; a < 3; ++a) {
      // Voxels lo .. hi span [lo - h, hi + 1 - h) in index space: the lower face belongs to
      // the box, the upper one does not. Both are exact doubles.
      const double lower = static_cast<double>(lo[a]) - line_.h;
      const double upper = static_cast<double>(hi[a]) + 1 - line_.h;
      const int moving = line_.index_direction(a);
      if (moving == 0) {
        if (!line_.stays_within(a, lower, upper, counts_)) return false;
        continue;
      }
      const Instant enter{a, moving > 0 ? lower : upper}, leave{a, moving > 0 ? upper : lower};
      const int later = compare(line_, enter, start, counts_);
      if (later > 0) {
        start = enter;
        start_closed = moving > 0;
      } else if (later == 0) {
        start_closed = start_closed && moving > 0;
      }
      const int earlier = compare(line_, leave, end, counts_);
      if (earlier < 0) {
        end = leave;
        end_closed = moving < 0;
      } else if (earlier == 0) {
        end_closed = end_closed && moving < 0;
      }
    }
    const int order = compare(line_, start, end, counts_);
    if (order > 0 || (order == 0 && !(start_closed && end_closed))) return false;
    first = voxel_at(line_, start, start_closed ? Side::at : Side::after, counts_);
    last = voxel_at(line_, end, end_closed ? Side::at : Side::before, counts_);
    return true;
  }

  const View& view_;
  Ray<T> ray_;
  LineT line_;
  // The flat iterators' crossings, made once: they depend on the ray's origin and direction
  // alone (not on t0, t1), so every restart copies them instead of dividing by d again.
  Crossings crossings_;
  Convention convention_;
  Tiles tiles_;
  Clip clip_;
  RayError error_ = RayError::none;
  exact::PathCounts counts_;
  std::array<Frame, View::depth + 1> frames_{};
};

}  // namespace celldda::tree
