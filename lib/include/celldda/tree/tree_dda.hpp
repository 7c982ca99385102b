// Exact hierarchical traversal of a sparse tree (tree_view.hpp): the ray is clipped exactly to
// the tree's bounds (or, with Clip::active_bounds, to the box of its active voxels), the top
// level is walked with exact mode at its block size, and a finer exact iterator is started only
// inside the entries of child nodes (run_length_dda.hpp's restart design): the same ray, t0 the
// entry's rounded enter time and t1 the clipped ray's, from the exact voxel at the entry's start
// (instant.hpp) to the clipped ray's last voxel. It stops where its next entry leaves the
// entry's block; when the parent's next entry is descended into at the same level, the stopped
// iterator goes on into it, so a run of consecutive children costs one start, not one each.
// Active tiles at any level are blocks of active voxels; inactive tiles and absent children are
// passed over whole, their voxels never visited.
//
// Invariant: for a ray the flat traversal accepts, every active voxel is reported with exactly
// the t_enter and t_exit, bit for bit, that the flat exact level-0 traversal of the same ray
// (ExactDDA, the contract's list) gives that voxel, in the same order, zero-length entries
// included; a tile reported whole has its first voxel's t_enter and its last voxel's t_exit,
// and a visited node the times of the flat exact traversal at its level. (One exception to
// "bit for bit": an exact time 0 may come out as -0 where the flat list has +0 or back, since
// 0 / d takes the sign of whichever tied axis a list reads; as values they are equal.) It holds
// because every time reported is a crossing instant (or t0, t1) correctly rounded, and every
// finer list started inside an entry is the flat finer list from that entry's first voxel on: a
// block is convex, so the entry's part of it is the run of its entries inside the block, and
// the run after it starts the next block's part.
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
    std::array<std::int64_t, 3> first{};
    double start_time = 0, end_time = 0;
    if (!clip(start, end, first, last_, start_time, end_time)) return true;
    const T t_start = time_in_t(start, start_time);
    if constexpr (detail::reads_values<Visitor>::value) {
      static_assert(has_values_v<View>, "a visitor that reads values needs a view with values");
      const Index3 voxel{static_cast<std::int32_t>(first[0]), static_cast<std::int32_t>(first[1]),
                         static_cast<std::int32_t>(first[2])};  // inside the bounds: int32
      if (!visitor.start(voxel, t_start)) return false;
    }
    t_exit_ = time_in_t(end, end_time);
    int top = 0;
    open(frames_[0], 0, view_.root(), false, start, t_start, first);
    frames_[0].in_block = false;
    for (int i = 1; i <= View::depth; ++i) frames_[i].continues = false;
    while (top >= 0) {
      Frame& frame = frames_[top];
      Entry<T> entry;
      Instant entry_start;
      if (!pull(frame, entry, entry_start)) {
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
      Frame& below = frames_[top + 1];  // top < depth: a frame of blocks is above the voxels'
      if (state == NodeState::inactive) {
        below.continues = false;
        if (!visitor.gap()) return false;
      } else if (state == NodeState::active && tiles_ == Tiles::whole) {
        below.continues = false;
        if (!report(visitor, ActiveEntry<T>{entry.ijk, entry.t_enter, entry.t_exit, level},
                    frame.k, frame.node, entry.ijk))
          return false;
      } else {
        const bool tile = state == NodeState::active;
        const int k = tile ? View::depth : frame.k + 1;
        const Handle node = tile ? frame.node : child;
        if (below.continues && below.k == k) {
          below.continues = false;  // its list goes on into this entry: no restart
          below.node = node;
          below.all_active = tile;
        } else {
          descend(frame, below, k, node, tile, entry, level, entry_start);
          if (top + 2 <= View::depth) frames_[top + 2].continues = false;
        }
        below.block_origin = entry.ijk;
        below.block_level = level;
        below.tile_k = frame.k;  // read by the voxels of a tile only
        below.tile_origin = entry.ijk;
        ++top;
      }
    }
    return true;
  }

  /// The flat level-0 list of the clipped ray instead of the hierarchy: sink(const Entry<T>&)
  /// for every cell from the clip's first voxel to its last, whatever the tree holds there
  /// (false: stop), zero-length entries included; false when the sink stopped. For a caller
  /// that looks its cells up itself where the tree is dense: there the descents cost more than
  /// they skip. The same entries, bit for bit, as the flat exact traversal of the ray from the
  /// clip's start to its end (a restart, run_length_dda.hpp).
  template <class Sink>
  bool run_cells(Sink&& sink) {
    if (error_ != RayError::none) return true;
    Instant start{-1, static_cast<double>(ray_.t0)}, end{-1, static_cast<double>(ray_.t1)};
    VoxelSpan span;
    double start_time = 0, end_time = 0;
    if (!clip(start, end, span.first, span.last, start_time, end_time)) return true;
    const Ray<T> clipped{ray_.origin, ray_.direction, time_in_t(start, start_time),
                         time_in_t(end, end_time)};
    RunLengthDDA<T, Crossings> dda(clipped, Grid{convention_, 0}, span, crossings_);
    Entry<T> entry;
    while (dda.next(entry))
      if (!sink(static_cast<const Entry<T>&>(entry))) return false;
    return true;
  }

  /// Exact decisions of the clip and the descents, and their fallbacks.
  const exact::PathCounts& path_counts() const { return counts_; }

 private:
  using Handle = typename View::Handle;
  using Crossings = typename LineT::template Crossings<T>;

  // One level's iterator from one entry's first voxel to the end of the clipped ray, with a
  // look-ahead entry. It stops where the look-ahead leaves the entry's block (a block is convex,
  // so the ray's finer entries in it are consecutive); the iterator then holds the finer list
  // of the next block on, which the parent's next entry, when it is descended into at the same
  // level, continues instead of restarting (no location, no set-up).
  struct Frame {
    std::optional<RunLengthDDA<T, Crossings>> dda;
    int k = 0;             // the view's level of the entries: depth for voxels
    Handle node{};         // the node that holds the entries
    bool all_active = false;  // voxels of an active tile
    int tile_k = 0;           // that tile's level and origin in `node`, for its value
    Index3 tile_origin{};
    bool in_block = true;      // false for the top frame, which has the whole clipped ray
    Index3 block_origin{};     // the block (the parent's entry) the entries lie in
    unsigned block_level = 0;
    Entry<T> upcoming{};
    bool has_upcoming = false;
    Instant boundary{};    // where the upcoming entry starts, exactly (blocks only: see pull)
    // The exact voxel at the range's start (the clip's, or the parent entry's): the first
    // entry's first voxel. At an open start of the clip the voxel at the instant lies outside
    // the range, though maybe inside the entry's block.
    std::array<std::int64_t, 3> first{};
    bool upcoming_is_first = false;  // the upcoming entry starts the range
    bool pulled_first = false;       // the entry pulled last starts the range
    bool continues = false;  // stopped at its block's end, the next block's first entry upcoming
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

  // Starts `frame`'s iterator at the voxel `first`, at the exact instant `start` (rounded:
  // t_enter), to the clipped ray's end.
  void open(Frame& frame, int k, Handle node, bool all_active, const Instant& start, T t_enter,
            const std::array<std::int64_t, 3>& first) {
    VoxelSpan span;
    span.first = first;
    span.last = last_;
    const Ray<T> restarted{ray_.origin, ray_.direction, t_enter, t_exit_};
    frame.dda.emplace(restarted, Grid{convention_, level_of(k)}, span, crossings_);
    frame.k = k;
    frame.node = node;
    frame.all_active = all_active;
    frame.in_block = true;
    frame.boundary = start;
    frame.first = first;
    frame.upcoming_is_first = true;
    frame.continues = false;
    frame.has_upcoming = frame.dda->next(frame.upcoming);
  }

  // Opens `frame` over the entry just pulled from `parent`, which starts at the exact instant
  // `start`, from the entry's exact first voxel: the parent range's own where the entry starts
  // it; elsewhere the voxel at `start` unless it lies outside the entry's block (the run is
  // open there), then the one just after it.
  void descend(const Frame& parent, Frame& frame, int k, Handle node, bool all_active,
               const Entry<T>& entry, unsigned level, const Instant& start) {
    std::array<std::int64_t, 3> first = parent.first;
    if (!parent.pulled_first) {
      const InstantVoxel at_start = locate_voxel(line_, start, counts_);
      first = at_start.at;
      if (!inside(first, entry.ijk, level)) first = at_start.on(Side::after, line_);
    }
    open(frame, k, node, all_active, start, entry.t_enter, first);
  }

  // Two indices lie in one block of edge 2^level when their two's complement bits agree from
  // bit `level` up (block_of is an arithmetic shift): one test for the three axes, no branch
  // per axis (pull() asks this of every entry).
  template <class Index>
  static bool inside(const std::array<Index, 3>& voxel, const Index3& origin, unsigned level) {
    std::uint64_t differing = 0;
    for (int a = 0; a < 3; ++a)
      differing |= static_cast<std::uint64_t>(std::int64_t{voxel[a]} ^ std::int64_t{origin[a]});
    return (differing >> level) == 0;
  }

  // The frame's next entry and the exact instant it starts (for a frame of voxels, only for its
  // first entry); false at the end of the clipped ray or of the frame's block (then the frame
  // continues).
  bool pull(Frame& frame, Entry<T>& entry, Instant& start) {
    if (!frame.has_upcoming) return false;
    if (frame.in_block && !inside(frame.upcoming.ijk, frame.block_origin, frame.block_level)) {
      frame.continues = true;
      return false;
    }
    entry = frame.upcoming;
    start = frame.boundary;
    frame.pulled_first = frame.upcoming_is_first;
    frame.upcoming_is_first = false;
    frame.has_upcoming = frame.dda->next(frame.upcoming);
    // Only a descent reads where an entry starts, and voxels are never descended into.
    if (frame.has_upcoming && frame.k != View::depth)
      frame.boundary = transition(line_, entry.ijk, frame.upcoming.ijk);
    return true;
  }

  // An instant's time rounded to T, given its rounded_time(): that is the answer in double.
  T time_in_t(const Instant& instant, double rounded) {
    if constexpr (std::is_same_v<T, double>) {
      return rounded;
    } else {
      return round_instant<T>(line_, instant, counts_);
    }
  }

  // Narrows [start, end] to the instants at which the exact point is in the view's bounds (or
  // its active voxels' box), and sets the voxels there and the instants' rounded_time()s;
  // false when there are none.
  bool clip(Instant& start, Instant& end, std::array<std::int64_t, 3>& first,
            std::array<std::int64_t, 3>& last, double& start_time, double& end_time) {
    Index3 lo{}, hi{};
    const bool any = clip_ == Clip::active_bounds ? view_.active_bounds(lo, hi) : view_.bounds(lo, hi);
    if (!any) return false;
    bool start_closed = true, end_closed = true;
    // Each instant's time is rounded once; compare() decides from those roundings unless two
    // are equal.
    start_time = rounded_time(line_, start, counts_);
    end_time = rounded_time(line_, end, counts_);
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
      const double enter_time = rounded_time(line_, enter, counts_);
      const int later = compare(line_, enter, enter_time, start, start_time, counts_);
      if (later > 0) {
        start = enter;
        start_time = enter_time;
        start_closed = moving > 0;
      } else if (later == 0) {
        start_closed = start_closed && moving > 0;
      }
      const double leave_time = rounded_time(line_, leave, counts_);
      const int earlier = compare(line_, leave, leave_time, end, end_time, counts_);
      if (earlier < 0) {
        end = leave;
        end_time = leave_time;
        end_closed = moving < 0;
      } else if (earlier == 0) {
        end_closed = end_closed && moving < 0;
      }
    }
    const int order = compare(line_, start, start_time, end, end_time, counts_);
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
  std::array<std::int64_t, 3> last_{};  // the clipped ray's last voxel and exit time
  T t_exit_ = 0;
  std::array<Frame, View::depth + 1> frames_{};
};

}  // namespace celldda::tree
