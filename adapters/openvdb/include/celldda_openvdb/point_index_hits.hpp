// Ray hits on the points of an OpenVDB PointIndexGrid (contract section 13): the grid buckets
// the indices of the user's point array (OpenVDB's PointArray: size() and getPos(n, Vec3R&),
// world positions), and each point is a ball of a uniform radius or of its own radius.
//
// Set-up, once (celldda/points/grown_cells.hpp gives the reasons):
//   - the grid's map must be axis-aligned (celldda_openvdb/world.hpp); points and rays are in
//     world space and every ball decision is exact in world space;
//   - every point is read once: its exact cell (the cell whose world box holds it, decided
//     exactly) against the voxel OpenVDB bucketed it in, which rounds; the largest difference
//     is the displacement e of Claim 1. The largest radius and e give the reach;
//   - the reach view is the grid's topology dilated by the largest reach (26-neighbour steps,
//     one voxel per step on every axis), as a MaskTree.
// Queries run on scene(), with celldda/points/point_hits.hpp's first_hit, any_hit and
// for_each_hit; they read the grid, the point array and the radii and never write them, and
// each query holds its own unregistered ValueAccessor (Cursor), so any number of threads may
// query at once.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <optional>
#include <vector>

#include <openvdb/openvdb.h>
#include <openvdb/tools/Morphology.h>
#include <openvdb/tools/PointIndexGrid.h>

#include "celldda/exact/path_counts.hpp"
#include "celldda/points/grown_cells.hpp"
#include "celldda/points/point_hits.hpp"
#include "celldda/points/sphere_hit.hpp"
#include "celldda/validate.hpp"
#include "celldda/world/world_exact.hpp"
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
  }
  return "unknown";
}

/// The radii: one for every point, or each point its own (`per_point[n]` for point n).
struct PointRadii {
  double uniform = 0;
  const std::vector<double>* per_point = nullptr;
};

/// The balls of a PointIndexGrid's points, ready for the point queries. The grid, the point
/// array and the radii must outlive it and must not change while it is used.
template <class PointArray>
class PointIndexSpheres {
 public:
  using Tree = ::openvdb::tools::PointIndexTree;
  using ReachView = TreeView<::openvdb::MaskTree>;

  PointIndexSpheres(const ::openvdb::tools::PointIndexGrid& grid, const PointArray& points,
                    PointRadii radii)
      : tree_(grid.tree()), points_(points), radii_(radii) {
    const World world = world_of(grid);
    if (world.error != world::MapError::none) {
      map_error_ = world.error;
      error_ = PointSetError::map_not_axis_aligned;
      return;
    }
    map_ = world.map;
    error_ = read_points();
    if (error_ != PointSetError::none) return;
    if (!points::reach_of(max_radius_, map_, displacement_, reach_)) {
      error_ = PointSetError::reach_too_large;
      return;
    }
    reach_tree_.topologyUnion(tree_);
    const std::int64_t widest = *std::max_element(reach_.begin(), reach_.end());
    ::openvdb::tools::dilateActiveValues(reach_tree_, static_cast<int>(widest),
                                         ::openvdb::tools::NN_FACE_EDGE_VERTEX,
                                         ::openvdb::tools::EXPAND_TILES);
    reach_view_.emplace(reach_tree_);  // after the dilation: the view reads its bounds once
  }
  PointIndexSpheres(const PointIndexSpheres&) = delete;
  PointIndexSpheres& operator=(const PointIndexSpheres&) = delete;

  /// Why the set cannot be traced, or none; for map_not_axis_aligned, map_error() says more.
  PointSetError error() const { return error_; }
  world::MapError map_error() const { return map_error_; }
  /// The largest radius, the displacement e and the reach of grown_cells.hpp's Claim 1.
  double max_radius() const { return max_radius_; }
  std::int64_t displacement() const { return displacement_; }
  const std::array<std::int64_t, 3>& reach() const { return reach_; }
  /// The bytes the reach tree holds (OpenVDB's memUsage), beyond the grid's own.
  std::size_t reach_tree_bytes() const { return static_cast<std::size_t>(reach_tree_.memUsage()); }

  /// What the point queries walk (valid while this object lives; error() must be none).
  points::PointScene<ReachView, PointIndexSpheres> scene() const {
    return {*reach_view_, *this, map_, reach_};
  }

  /// One query's view of the buckets (point_hits.hpp): an unregistered ValueAccessor of its
  /// own caches the last leaf, so that the cells of a step, mostly in one leaf, cost one
  /// descent of the tree.
  class Cursor {
   public:
    explicit Cursor(const PointIndexSpheres& spheres) : spheres_(spheres), accessor_(spheres.tree_) {}
    /// Each point of voxel `cell` as (its index, its ball); false when f stopped.
    template <class F>
    bool for_each_point(const Index3& cell, F&& f) {
      return spheres_.for_each_point_of(accessor_.probeConstLeaf(::openvdb::Coord(cell[0], cell[1], cell[2])),
                                        cell, f);
    }

   private:
    const PointIndexSpheres& spheres_;
    ::openvdb::tree::ValueAccessor<const Tree, /*IsSafe=*/false> accessor_;
  };
  Cursor cursor() const { return Cursor(*this); }

  /// Each point of voxel `cell` as (its index, its ball), without a cursor; false when f
  /// stopped.
  template <class F>
  bool for_each_point(const Index3& cell, F&& f) const {
    return for_each_point_of(tree_.probeConstLeaf(::openvdb::Coord(cell[0], cell[1], cell[2])), cell, f);
  }

  /// Point n's ball, world coordinates.
  points::Sphere ball(std::uint64_t n) const {
    ::openvdb::Vec3R p;
    points_.getPos(static_cast<std::size_t>(n), p);
    points::Sphere s;
    s.center = {p[0], p[1], p[2]};
    s.radius = radii_.per_point ? (*radii_.per_point)[n] : radii_.uniform;
    return s;
  }

 private:
  template <class Leaf, class F>
  bool for_each_point_of(const Leaf* leaf, const Index3& cell, F&& f) const {
    if (leaf == nullptr) return true;
    const ::openvdb::PointIndex32* begin = nullptr;
    const ::openvdb::PointIndex32* end = nullptr;
    if (!leaf->getIndices(::openvdb::Coord(cell[0], cell[1], cell[2]), begin, end)) return true;
    for (const auto* index = begin; index != end; ++index) {
      const std::uint64_t n = static_cast<std::uint32_t>(*index);
      if (!f(n, ball(n))) return false;
    }
    return true;
  }

  static bool in_domain(double x) {
    const double m = std::fabs(x);
    return m == 0 || (m >= points::domain_min && m <= points::domain_max);
  }
  static bool radius_in_domain(double r) { return r >= 0 && std::isfinite(r) && in_domain(r); }

  // Checks every radius and every bucketed point; sets max_radius_ and displacement_.
  PointSetError read_points() {
    const std::size_t count = points_.size();
    if (radii_.per_point) {
      if (radii_.per_point->size() != count) return PointSetError::radius_count;
      for (double r : *radii_.per_point) {
        if (!radius_in_domain(r)) return PointSetError::radius_outside_domain;
        max_radius_ = std::max(max_radius_, r);
      }
    } else {
      if (!radius_in_domain(radii_.uniform)) return PointSetError::radius_outside_domain;
      max_radius_ = radii_.uniform;
    }
    const double h = index_offset(Convention::cell);
    exact::PathCounts counts;
    for (auto leaf = tree_.cbeginLeaf(); leaf; ++leaf) {
      for (auto voxel = leaf->cbeginValueOn(); voxel; ++voxel) {
        const ::openvdb::Coord ijk = voxel.getCoord();
        const ::openvdb::PointIndex32* begin = nullptr;
        const ::openvdb::PointIndex32* end = nullptr;
        leaf->getIndices(ijk, begin, end);
        for (const auto* index = begin; index != end; ++index) {
          const std::size_t n = static_cast<std::uint32_t>(*index);
          if (n >= count) return PointSetError::index_out_of_range;
          ::openvdb::Vec3R p;
          points_.getPos(n, p);
          for (int a = 0; a < 3; ++a) {
            if (!std::isfinite(p[a]) || !in_domain(p[a])) return PointSetError::point_outside_domain;
            const world::WorldAxis axis = world::WorldAxis::of(
                p[a], 0, map_.translation()[a], map_.scale()[a]);
            const exact::Located cell = world::locate(axis, 0, h, counts);
            if (!cell.in_range) return PointSetError::cell_out_of_range;
            displacement_ = std::max<std::int64_t>(displacement_, std::llabs(cell.index - ijk[a]));
          }
        }
      }
    }
    return PointSetError::none;
  }

  const Tree& tree_;
  const PointArray& points_;
  PointRadii radii_;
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
