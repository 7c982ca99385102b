// What the two point adapters (point_index_hits.hpp for a PointIndexGrid and the user's point
// array, point_data_hits.hpp for a PointDataGrid) share: the reasons a point set is refused,
// the radius domain, and the reach tree (celldda/points/grown_cells.hpp's Claim 1: every cell
// within the reach of a nonempty bucket, so the walk visits exactly those) with the state and
// accessors around it (PointSetBase).
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <optional>

#include <openvdb/openvdb.h>
#include <openvdb/tools/Morphology.h>

#include "celldda/points/grown_cells.hpp"
#include "celldda/points/point_hits.hpp"
#include "celldda/points/sphere_hit.hpp"
#include "celldda/world/axis_map.hpp"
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
};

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

  /// What the point queries walk (valid while the adapter lives; error() must be none).
  points::PointScene<ReachView, Derived> scene() const {
    return {*reach_view_, static_cast<const Derived&>(*this), map_, reach_};
  }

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

  /// The reach from max_radius_ and displacement_, then the reach tree (its nonempty buckets
  /// on entry) dilated to it; false, with the refusal, when the reach is too large.
  bool finish_reach() {
    if (!points::reach_of(max_radius_, map_, displacement_, reach_)) {
      error_ = PointSetError::reach_too_large;
      return false;
    }
    dilate_to_reach(reach_tree_, reach_);
    reach_view_.emplace(reach_tree_);  // after the dilation: the view reads its bounds once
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
};

}  // namespace celldda::vdb
