// The cells' ball lists of celldda/points/ball_lists.hpp, stored in an OpenVDB tree: each
// listing cell is an active voxel whose value v says where its list lies in one array of
// listings, `count` at [v - 1] and the listings at [v, v + count). Built once from the balls'
// cell boxes, in the order given (the tree is filled through one accessor, so an order that
// keeps neighbours together, such as a grid's, builds it faster); read-only afterwards, so any
// number of cursors may read it at once.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include <openvdb/openvdb.h>

#include "celldda/points/ball_lists.hpp"
#include "celldda/ray.hpp"

namespace celldda::vdb {

/// The ball lists of a set of balls (see the header comment): which balls reach each cell.
class BallListTree {
 public:
  using Tree = ::openvdb::UInt32Tree;

  /// The most slots (listings and one count a cell) the tree's 32-bit values address.
  static constexpr std::uint64_t max_slots = 0xFFFFFFFFu;

  /// The listings of `balls`: the cells of all their boxes (a double: it may pass 2^64).
  static double listing_count(const std::vector<points::BallBox>& balls) {
    double count = 0;
    for (const points::BallBox& ball : balls) count += ball.box.cells();
    return count;
  }

  /// Whether `listings` listings fit: they need one slot each and one count for each listing
  /// cell, at most as many as the listings.
  static bool fits(double listings) { return 2 * listings <= static_cast<double>(max_slots); }

  /// The size from which a walk's look-ahead pays (Cursor::looks_ahead). Measured with
  /// scripts/bench --points-only (balls of radius 1/2 voxel; a core with 1 MiB of L2, sharing
  /// its L3 with other work): lists of 10^4 balls (1.8 MB) ran 12% to 14% slower with it,
  /// lists of 10^5 (14.5 MB) anywhere from 0.72x to 1.57x as fast from run to run as the L3
  /// was shared, 10^6 and 10^7 15% and 18% faster. Lists several times a core's L2 cannot
  /// count on the L3 keeping them, and the look-ahead costs little where it does.
  static constexpr std::size_t look_ahead_bytes = std::size_t{8} << 20;

  /// Lists each ball (its id at most ListedBall::max_id) in every cell of its box; `balls`
  /// must fit (fits(listing_count(balls))).
  explicit BallListTree(const std::vector<points::BallBox>& balls) {
    ::openvdb::tree::ValueAccessor<Tree> accessor(tree_);
    for_each_listing(balls, [&](const points::BallBox&, const ::openvdb::Coord& ijk) {
      accessor.setValueOn(ijk, accessor.getValue(ijk) + 1);  // the counts
    });
    listings_.reserve(static_cast<std::size_t>(listing_count(balls)) + tree_.activeVoxelCount());
    for (auto value = tree_.beginValueOn(); value; ++value) {  // each value: its list's end
      const std::uint32_t count = *value;
      listings_.push_back(count);
      listings_.resize(listings_.size() + count);
      value.setValue(static_cast<std::uint32_t>(listings_.size()));
    }
    for_each_listing(balls, [&](const points::BallBox& ball, const ::openvdb::Coord& ijk) {
      const std::uint32_t at = accessor.getValue(ijk) - 1;  // filled from the end down
      listings_[at] = points::ListedBall::of(ball.id, ball.box, Index3{ijk[0], ijk[1], ijk[2]}).bits;
      accessor.setValue(ijk, at);
    });
    looks_ahead_ = bytes() >= look_ahead_bytes;
  }

  BallListTree(const BallListTree&) = delete;
  BallListTree& operator=(const BallListTree&) = delete;

  /// The listing cells as active voxels.
  const Tree& tree() const { return tree_; }
  /// The bytes held: the tree (OpenVDB's memUsage) and the listings.
  std::size_t bytes() const {
    return static_cast<std::size_t>(tree_.memUsage()) + listings_.capacity() * sizeof(std::uint64_t);
  }
  /// Whether walks look ahead for these lists: they hold at least look_ahead_bytes.
  bool looks_ahead() const { return looks_ahead_; }

  /// One walk's reader: call for_each_new once for each reported cell, in the walk's order.
  class Cursor {
   public:
    explicit Cursor(const BallListTree& lists)
        : lists_(lists), accessor_(lists.tree_), cell_accessor_(lists.tree_), contents_accessor_(lists.tree_) {}

    /// f(id) for each ball listed in `cell` and not in the cell this cursor was called with
    /// before (ball_lists.hpp's Claim B); false when f returned false.
    template <class F>
    bool for_each_new(const Index3& cell, F&& f) {
      const std::uint64_t arrival = points::arrival_of(has_previous_, previous_, cell);
      has_previous_ = true;
      previous_ = cell;
      const std::uint32_t begin = accessor_.getValue(::openvdb::Coord(cell[0], cell[1], cell[2]));
      if (begin == 0) return true;  // not a listing cell
      const std::uint64_t* listing = lists_.listings_.data() + begin;
      const std::uint64_t* const end = listing + listing[-1];
      for (; listing != end; ++listing) {
        const points::ListedBall ball{*listing};
        if (!ball.listed_at(arrival) && !f(ball.id())) return false;
      }
      return true;
    }

    /// Whether a walk should look ahead for this cursor (look_ahead.hpp): the lists are large.
    bool looks_ahead() const { return lists_.looks_ahead(); }

    /// Starts fetching the cell's entry in the tree's leaf (celldda/points/look_ahead.hpp): the
    /// accessor finds where the value lies (getValue returns a reference to it), unread.
    void prefetch_cell(const Index3& cell) {
      prefetch(&cell_accessor_.getValue(::openvdb::Coord(cell[0], cell[1], cell[2])));
    }
    /// Starts fetching the cell's list, its entry having been fetched (look_ahead.hpp).
    void prefetch_contents(const Index3& cell) {
      const std::uint32_t begin = contents_accessor_.getValue(::openvdb::Coord(cell[0], cell[1], cell[2]));
      if (begin != 0) prefetch(lists_.listings_.data() + begin - 1);
    }

   private:
    static void prefetch(const void* address) {
#if defined(__GNUC__) || defined(__clang__)
      __builtin_prefetch(address);
#else
      (void)address;
#endif
    }

    const BallListTree& lists_;
    ::openvdb::tree::ValueAccessor<const Tree, /*IsSafe=*/false> accessor_;
    // The look-ahead's own (two cells and one cell ahead of accessor_): each follows the ray, so
    // that its cache serves it as well as accessor_'s serves the lookups.
    ::openvdb::tree::ValueAccessor<const Tree, /*IsSafe=*/false> cell_accessor_;
    ::openvdb::tree::ValueAccessor<const Tree, /*IsSafe=*/false> contents_accessor_;
    bool has_previous_ = false;
    Index3 previous_{};
  };

 private:
  template <class F>
  static void for_each_listing(const std::vector<points::BallBox>& balls, F&& f) {
    for (const points::BallBox& ball : balls) {
      const points::CellBox& box = ball.box;
      for (std::int64_t i = box.lo[0]; i <= box.hi[0]; ++i)
        for (std::int64_t j = box.lo[1]; j <= box.hi[1]; ++j)
          for (std::int64_t k = box.lo[2]; k <= box.hi[2]; ++k)
            f(ball, ::openvdb::Coord(static_cast<std::int32_t>(i), static_cast<std::int32_t>(j),
                                     static_cast<std::int32_t>(k)));
    }
  }

  Tree tree_;
  std::vector<std::uint64_t> listings_;
  bool looks_ahead_ = false;  // bytes() >= look_ahead_bytes, set once the lists are built
};

}  // namespace celldda::vdb
