// Ray hits on the points of an OpenVDB PointIndexGrid (contract section 13): the grid buckets
// the indices of the user's point array (OpenVDB's PointArray: size() and getPos(n, Vec3R&),
// world positions), and each point is a ball of a uniform radius or of its own radius.
//
// Set-up, once (celldda/points/grown_cells.hpp and ball_lists.hpp give the reasons):
//   - the grid's map must be axis-aligned (celldda_openvdb/world.hpp); points and rays are in
//     world space and every ball decision is exact in world space;
//   - every point is read once: its exact cell (the cell whose world box holds it, decided
//     exactly) against the voxel OpenVDB bucketed it in, which rounds; the largest difference
//     is the displacement e of Claim 1. The largest radius and e give the reach;
//   - then one of two lookups (PointLookup). Ball lists: each ball's cell box, its two extreme
//     coordinates on each axis located exactly, and every cell listing the balls that reach it
//     (celldda_openvdb/ball_list_tree.hpp), walked with a reach of zero. Grid buckets: the
//     grid's own buckets, and the grid's topology dilated by the largest reach (26-neighbour
//     steps, one voxel per step on every axis) as the reach view. The lists are the faster
//     (one lookup a step, not a slab of them) while the balls are small; automatic takes them
//     while they hold at most 27 listings a point on average (a box of 3 x 3 x 3 cells: radii up
//     to about a voxel), the buckets beyond.
// Queries run on scene(), with celldda/points/point_hits.hpp's first_hit, any_hit and
// for_each_hit; they read the grid, the point array, the radii and the lists and never write
// them, and each query holds its own unregistered ValueAccessor (Cursor), so any number of
// threads may query at once.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <limits>
#include <optional>
#include <vector>

#include <openvdb/openvdb.h>
#include <openvdb/tools/PointIndexGrid.h>

#include "celldda/exact/path_counts.hpp"
#include "celldda/points/ball_lists.hpp"
#include "celldda/points/grown_cells.hpp"
#include "celldda/points/point_hits.hpp"
#include "celldda/points/sphere_hit.hpp"
#include "celldda/validate.hpp"
#include "celldda/world/world_exact.hpp"
#include "celldda_openvdb/point_set.hpp"
#include "celldda_openvdb/tree_view.hpp"
#include "celldda_openvdb/world.hpp"

namespace celldda::vdb {

/// The radii: one for every point, or each point its own (`per_point[n]` for point n).
struct PointRadii {
  double uniform = 0;
  const std::vector<double>* per_point = nullptr;
};

/// The balls of a PointIndexGrid's points, ready for the point queries. The grid, the point
/// array and the radii must outlive it and must not change while it is used.
template <class PointArray>
class PointIndexSpheres : public PointSetBase<PointIndexSpheres<PointArray>> {
 public:
  using Tree = ::openvdb::tools::PointIndexTree;

  PointIndexSpheres(const ::openvdb::tools::PointIndexGrid& grid, const PointArray& points,
                    PointRadii radii, PointLookup lookup = PointLookup::automatic)
      : tree_(grid.tree()), points_(points), radii_(radii) {
    if (!this->take_map(grid)) return;
    this->error_ = read_points();
    if (this->error_ != PointSetError::none || !this->take_reach()) return;
    if (lookup != PointLookup::grid_buckets && this->take_ball_lists(cell_boxes(), lookup)) return;
    this->reach_tree_.topologyUnion(tree_);
    this->grow_reach_tree();
  }

  /// One query's view of the buckets (point_hits.hpp). With grid buckets, an unregistered
  /// ValueAccessor of its own caches the last leaf, so that the cells of a step, mostly in one
  /// leaf, cost one descent of the tree; with ball lists, the lists' cursor, which tests a ball
  /// at the first cell of the walk that lists it.
  class Cursor {
   public:
    explicit Cursor(const PointIndexSpheres& spheres) : spheres_(spheres), accessor_(spheres.tree_) {
      if (spheres.lists()) lists_.emplace(*spheres.lists());
    }
    /// Each point of voxel `cell` as (its index, its ball), or with ball lists each ball that
    /// reaches `cell` and not the cell asked before; false when f stopped.
    template <class F>
    bool for_each_point(const Index3& cell, F&& f) {
      if (lists_)
        return lists_->for_each_new(cell, [&](std::uint64_t n) { return f(n, spheres_.ball(n)); });
      return spheres_.for_each_point_of(accessor_.probeConstLeaf(::openvdb::Coord(cell[0], cell[1], cell[2])),
                                        cell, f);
    }

    /// With ball lists, their look-ahead (celldda/points/look_ahead.hpp), where they are large
    /// enough for it to pay; the grid's buckets gain nothing from it.
    bool looks_ahead() const { return lists_ && lists_->looks_ahead(); }
    void prefetch_cell(const Index3& cell) {
      if (lists_) lists_->prefetch_cell(cell);
    }
    void prefetch_contents(const Index3& cell) {
      if (lists_) lists_->prefetch_contents(cell);
    }

   private:
    const PointIndexSpheres& spheres_;
    ::openvdb::tree::ValueAccessor<const Tree, /*IsSafe=*/false> accessor_;
    std::optional<BallListTree::Cursor> lists_;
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

  // Checks every radius and every bucketed point; sets max_radius_ and displacement_.
  PointSetError read_points() {
    const std::size_t count = points_.size();
    if (radii_.per_point) {
      if (radii_.per_point->size() != count) return PointSetError::radius_count;
      for (double r : *radii_.per_point) {
        if (!radius_in_domain(r)) return PointSetError::radius_outside_domain;
        this->max_radius_ = std::max(this->max_radius_, r);
      }
    } else {
      if (!radius_in_domain(radii_.uniform)) return PointSetError::radius_outside_domain;
      this->max_radius_ = radii_.uniform;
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
                p[a], 0, this->map_.translation()[a], this->map_.scale()[a]);
            const exact::Located cell = world::locate(axis, 0, h, counts);
            if (!cell.in_range) return PointSetError::cell_out_of_range;
            this->displacement_ = std::max<std::int64_t>(this->displacement_, std::llabs(cell.index - ijk[a]));
          }
        }
      }
    }
    return PointSetError::none;
  }

  // The cell box (ball_lists.hpp) of each point the grid holds, in the grid's order (the
  // lists build faster so); a point of the array it does not hold is never found, as by the
  // buckets. On each axis the exact cells of c_a - r and c_a + r: the positions o + t d of the
  // world line o = c_a, d = r at t = -1 and 1. A position beyond int32 clamps to int32's end
  // on its side: no cell lies beyond.
  std::vector<points::BallBox> cell_boxes() const {
    std::vector<points::BallBox> balls;
    const double h = index_offset(Convention::cell);
    exact::PathCounts counts;
    for (auto leaf = tree_.cbeginLeaf(); leaf; ++leaf)
      for (const std::uint32_t n : leaf->indices()) {  // read_points checked them in the array
        const points::Sphere b = ball(n);
        points::BallBox listed{n, {}};
        for (int a = 0; a < 3; ++a) {
          const double scale = this->map_.scale()[a];
          const world::WorldAxis axis =
              world::WorldAxis::of(b.center[a], b.radius, this->map_.translation()[a], scale);
          const double lower_end = scale > 0 ? -1 : 1;  // the time of the end with the lower index
          const exact::Located lo = world::locate(axis, lower_end, h, counts);
          const exact::Located hi = world::locate(axis, -lower_end, h, counts);
          listed.box.lo[a] = lo.in_range ? static_cast<std::int32_t>(lo.index) : std::numeric_limits<std::int32_t>::min();
          listed.box.hi[a] = hi.in_range ? static_cast<std::int32_t>(hi.index) : std::numeric_limits<std::int32_t>::max();
        }
        balls.push_back(listed);
      }
    return balls;
  }

  const Tree& tree_;
  const PointArray& points_;
  PointRadii radii_;
};

}  // namespace celldda::vdb
