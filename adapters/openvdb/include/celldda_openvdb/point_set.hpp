// What the two point adapters (point_index_hits.hpp for a PointIndexGrid and the user's point
// array, point_data_hits.hpp for a PointDataGrid) share: the reasons a point set is refused,
// the radius domain, and the reach tree (celldda/points/grown_cells.hpp's Claim 1: every cell
// within the reach of a nonempty bucket, so the walk visits exactly those; or, with ball lists,
// celldda/points/ball_lists.hpp's listing cells) with the state and accessors around it
// (PointSetBase).
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <vector>

#include <openvdb/openvdb.h>
#include <openvdb/tools/Morphology.h>

#include "celldda/points/ball_lists.hpp"
#include "celldda/points/grown_cells.hpp"
#include "celldda/points/point_hits.hpp"
#include "celldda/points/sphere_hit.hpp"
#include "celldda/world/axis_map.hpp"
#include "celldda_openvdb/ball_list_tree.hpp"
#include "celldda_openvdb/tree_view.hpp"
#include "celldda_openvdb/world.hpp"

namespace celldda::vdb {

/// Why a point set cannot be traced. `none` means it can.
enum class PointSetError : std::uint8_t {
  none,
  map_not_axis_aligned,  ///< the grid's map is not an exact axis-aligned one (map_error says why)
  index_out_of_range,    ///< the grid holds an index >= the point array's size
  radius_count,          ///< per-point radii, but not one for each point
  point_outside_domain,  ///< a coordinate non-finite, or nonzero below 2^-60 or above 2^60
  radius_outside_domain, ///< a radius negative, non-finite, or nonzero outside [2^-60, 2^60]
  cell_out_of_range,     ///< a point's exact cell lies outside int32
  reach_too_large,       ///< the radius spans more than points::max_reach cells
  no_positions,          ///< a PointDataGrid without a "P" attribute of Vec3f
  no_radius_attribute,   ///< the radius attribute named is absent or not of float
  position_too_fine,     ///< a point's exact position has bits below 2^-112 (sphere_hit.hpp)
  too_many_listings,     ///< ball lists asked for, but they need over 2^32 slots
};

/// How a point adapter finds the balls near a ray (the adapters' header comments say more).
enum class PointLookup : std::uint8_t {
  automatic,     ///< ball_lists while they hold at most 27 listings a point, else grid_buckets
  ball_lists,    ///< each cell lists the balls that reach it (celldda/points/ball_lists.hpp)
  grid_buckets,  ///< the grid's buckets and the grown walk (celldda/points/grown_cells.hpp)
};

/// Which cells the queries of scene() walk (celldda/points/point_hits.hpp's CellWalk); the
/// answers are the same either way.
enum class PointWalk : std::uint8_t {
  automatic,  ///< flat where the reach tree's leaves fill at least 3/4 of their box, else tree
  tree,       ///< the reach tree's hierarchy, its empty blocks skipped
  flat,       ///< every cell of the ray in the reach tree's active box, no descents
};

/// The automatic walk's limit: flat when the reach tree's leaves are at least this share of the
/// leaf-sized blocks of their bounding box. Where the box is that full, most rays cross leaf after
/// leaf, and a flat step costs less than the descents and block steps the hierarchy pays to skip
/// the few gaps. Measured in callgrind on ball lists of 10^5 balls of radius 1/2 in leaves drawn
/// at random (first hits, instructions a ray, flat against tree): fill 1.0 -18%, 0.81 -3%,
/// 0.61 +6%, 0.34 +25%, 0.23 +29%: the two cross near 3/4.
inline constexpr double min_leaf_fill_for_flat_walk = 0.75;

/// The automatic lookup's limit: listings a point on average (a box of 3 x 3 x 3 cells).
inline constexpr double max_listings_per_point = 27;

/// The reason in words.
constexpr const char* describe(PointSetError error) {
  switch (error) {
    case PointSetError::none: return "none";
    case PointSetError::map_not_axis_aligned: return "the grid's map is not axis-aligned";
    case PointSetError::index_out_of_range: return "the grid holds a point index beyond the point array";
    case PointSetError::radius_count: return "per-point radii, but not one for each point";
    case PointSetError::point_outside_domain:
      return "a point coordinate is non-finite or of magnitude outside [2^-60, 2^60]";
    case PointSetError::radius_outside_domain:
      return "a radius is negative, non-finite or of magnitude outside [2^-60, 2^60]";
    case PointSetError::cell_out_of_range: return "a point lies outside the int32 cells";
    case PointSetError::reach_too_large: return "a radius spans more than 4096 voxels";
    case PointSetError::no_positions: return "the grid has no position attribute \"P\" of Vec3f";
    case PointSetError::no_radius_attribute: return "the radius attribute is absent or not of float";
    case PointSetError::position_too_fine:
      return "a point's exact position has bits below 2^-112 (an offset too small for the voxel size)";
    case PointSetError::too_many_listings: return "the ball lists would need over 2^32 slots";
  }
  return "unknown";
}

/// Whether a radius lies in sphere_hit.hpp's domain: 0, or finite in [2^-60, 2^60].
inline bool radius_in_domain(double r) {
  return r == 0 || (r >= points::domain_min && r <= points::domain_max);
}

/// Grows the active voxels of `reach_tree` (each nonempty bucket, on entry) by the largest
/// reach on every axis (26-neighbour steps, one voxel per step on every axis).
inline void dilate_to_reach(::openvdb::MaskTree& reach_tree, const std::array<std::int64_t, 3>& reach) {
  const std::int64_t widest = *std::max_element(reach.begin(), reach.end());
  ::openvdb::tools::dilateActiveValues(reach_tree, static_cast<int>(widest),
                                       ::openvdb::tools::NN_FACE_EDGE_VERTEX,
                                       ::openvdb::tools::EXPAND_TILES);
}

/// What both point adapters hold and answer once set up (Derived: the adapter, which is the
/// scene's buckets): the refusal, the reach of grown_cells.hpp's Claim 1 and its tree.
template <class Derived>
class PointSetBase {
 public:
  using ReachView = TreeView<::openvdb::MaskTree>;

  /// Why the set cannot be traced, or none; for map_not_axis_aligned, map_error() says more.
  PointSetError error() const { return error_; }
  world::MapError map_error() const { return map_error_; }
  /// The largest radius, the displacement e and the reach of grown_cells.hpp's Claim 1.
  double max_radius() const { return max_radius_; }
  std::int64_t displacement() const { return displacement_; }
  const std::array<std::int64_t, 3>& reach() const { return reach_; }
  /// The bytes the reach tree holds (OpenVDB's memUsage), beyond the grid's own.
  std::size_t reach_tree_bytes() const { return static_cast<std::size_t>(reach_tree_.memUsage()); }
  /// The lookup the queries use: ball_lists or grid_buckets.
  PointLookup lookup() const { return lists_ ? PointLookup::ball_lists : PointLookup::grid_buckets; }
  /// The ball lists, when the lookup is ball_lists (else null).
  const BallListTree* lists() const { return lists_ ? &*lists_ : nullptr; }
  /// The bytes of what the set-up built beyond the grid: the reach tree and the ball lists.
  std::size_t index_bytes() const { return reach_tree_bytes() + (lists_ ? lists_->bytes() : 0); }

  /// What the point queries walk (valid while the adapter lives; error() must be none): the
  /// reach tree with Claim 1's reach, or, for ball lists, their cells with a reach of zero;
  /// through its hierarchy or flat, as `walk` says.
  points::PointScene<ReachView, Derived> scene(PointWalk walk = PointWalk::automatic) const {
    const bool flat = walk == PointWalk::flat ||
                      (walk == PointWalk::automatic && leaf_fill_ >= min_leaf_fill_for_flat_walk);
    return {*reach_view_, static_cast<const Derived&>(*this), map_, walk_reach_,
            flat ? points::CellWalk::flat : points::CellWalk::tree};
  }
  /// The share of the leaf-sized blocks of the reach tree's leaf box that hold a leaf (0 for
  /// an empty tree): what PointWalk::automatic decides by.
  double leaf_fill() const { return leaf_fill_; }

 protected:
  PointSetBase() = default;
  PointSetBase(const PointSetBase&) = delete;
  PointSetBase& operator=(const PointSetBase&) = delete;
  ~PointSetBase() = default;

  /// The map of `grid`, or the refusal; true when it is axis-aligned.
  bool take_map(const ::openvdb::GridBase& grid) {
    const World world = world_of(grid);
    if (world.error != world::MapError::none) {
      map_error_ = world.error;
      error_ = PointSetError::map_not_axis_aligned;
      return false;
    }
    map_ = world.map;
    return true;
  }

  /// The reach from max_radius_ and displacement_; false, with the refusal, when it is too
  /// large.
  bool take_reach() {
    if (points::reach_of(max_radius_, map_, displacement_, reach_)) return true;
    error_ = PointSetError::reach_too_large;
    return false;
  }

  /// The reach tree (its nonempty buckets on entry) dilated to the reach, walked with it.
  void grow_reach_tree() {
    dilate_to_reach(reach_tree_, reach_);
    take_reach_view();  // after the dilation: the view reads its bounds once
    walk_reach_ = reach_;
  }

  /// The view of the finished reach tree, and its leaf fill.
  void take_reach_view() {
    reach_view_.emplace(reach_tree_);
    ::openvdb::CoordBBox box;
    if (!reach_tree_.evalLeafBoundingBox(box)) return;
    // The box runs from a leaf's first voxel to a leaf's last: its width is a multiple of DIM.
    constexpr std::int64_t leaf = ::openvdb::MaskTree::LeafNodeType::DIM;
    double blocks = 1;
    for (int a = 0; a < 3; ++a)
      blocks *= static_cast<double>((std::int64_t{box.max()[a]} - box.min()[a] + 1) / leaf);
    leaf_fill_ = static_cast<double>(reach_tree_.leafCount()) / blocks;
  }

  /// For `lookup` ball_lists, or automatic within max_listings_per_point: the lists of `balls`
  /// and their cells as the reach tree, walked with a reach of zero. True when it built them or
  /// refused (ball_lists asked for but over BallListTree::max_slots, or an id over
  /// ListedBall::max_id); false when the grid's buckets are to be used.
  bool take_ball_lists(const std::vector<points::BallBox>& balls, PointLookup lookup) {
    const double listings = BallListTree::listing_count(balls);
    bool fit = BallListTree::fits(listings);
    for (const points::BallBox& ball : balls) fit = fit && ball.id <= points::ListedBall::max_id;
    if (lookup == PointLookup::ball_lists && !fit) {
      error_ = PointSetError::too_many_listings;
      return true;
    }
    if (lookup != PointLookup::ball_lists &&
        !(fit && listings <= max_listings_per_point * static_cast<double>(balls.size())))
      return false;
    lists_.emplace(balls);
    reach_tree_.topologyUnion(lists_->tree());
    take_reach_view();
    walk_reach_ = {0, 0, 0};
    return true;
  }

  /// take_reach, then grow_reach_tree.
  bool finish_reach() {
    if (!take_reach()) return false;
    grow_reach_tree();
    return true;
  }

  ::openvdb::MaskTree reach_tree_;
  std::optional<ReachView> reach_view_;
  world::AxisMap map_;
  world::MapError map_error_ = world::MapError::none;
  PointSetError error_ = PointSetError::none;
  double max_radius_ = 0;
  std::int64_t displacement_ = 0;
  std::array<std::int64_t, 3> reach_{};
  std::array<std::int64_t, 3> walk_reach_{};  // the scene's: reach_, or zero for ball lists
  std::optional<BallListTree> lists_;
  double leaf_fill_ = 0;
};

}  // namespace celldda::vdb
