// Ray hits on the points of an OpenVDB PointDataGrid (contract section 13): each point is a
// ball about its exact position, T + s (v + w) per axis in real arithmetic (v its voxel, w the
// position attribute "P" decoded by its codec, whichever it is; points/grid_point_center.hpp),
// of a uniform radius or of its own from a float attribute such as "pscale". A point's id is
// its index in the grid's own order: leaves in tree order, each leaf's points in attribute
// order (what openvdb::points::pointOffsets counts).
//
// Set-up, once (celldda/points/grown_cells.hpp and ball_lists.hpp give the reasons):
//   - the grid's map must be axis-aligned (celldda_openvdb/world.hpp), and "P" of Vec3f;
//   - every point is read once: its ball must lie in sphere_hit.hpp's domain (its exact
//     position on the 2^-112 grid), and its exact cell, v + floor(w + 1/2), lies within the
//     displacement e of its voxel (w may be anything a codec decodes, not only [-1/2, 1/2));
//   - each leaf's attribute handles are bound once (binding allocates), so queries do not;
//   - then one of two lookups (PointLookup, point_set.hpp), as for a PointIndexGrid
//     (point_index_hits.hpp). Ball lists: each ball's exact cell box
//     (points::grid_point_cell_box), every cell listing the balls that reach it
//     (ball_list_tree.hpp), walked with a reach of zero, and each point's voxel, offset and
//     radius copied into one array, so that a listed ball costs no search of the leaves. Grid
//     buckets: the reach view is every voxel holding points, dilated by the largest reach, as
//     a MaskTree.
// Queries run on scene() with celldda/points/point_hits.hpp's first_hit, any_hit and
// for_each_hit. They only read the grid and the set-up's state; each holds its own cache of
// leaves and their handles (Cursor, neighbour_leaves.hpp) or its lists' cursor, so any number
// of threads may query at once.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <openvdb/openvdb.h>
#include <openvdb/points/PointDataGrid.h>

#include "celldda/points/ball_lists.hpp"
#include "celldda/points/grid_point_center.hpp"
#include "celldda/points/grown_cells.hpp"
#include "celldda/points/point_hits.hpp"
#include "celldda/points/sphere_hit.hpp"
#include "celldda_openvdb/ball_list_tree.hpp"
#include "celldda_openvdb/neighbour_leaves.hpp"
#include "celldda_openvdb/point_set.hpp"
#include "celldda_openvdb/tree_view.hpp"
#include "celldda_openvdb/world.hpp"

namespace celldda::vdb {

/// The radii of a PointDataGrid's points: `uniform` for every point, or, when `attribute` is
/// not empty, each point's value of that float attribute (any codec), in world units.
struct PointDataRadii {
  double uniform = 0;
  std::string attribute;
};

/// The balls of a PointDataGrid's points, ready for the point queries. The grid must outlive
/// it and must not change while it is used.
class PointDataSpheres : public PointSetBase<PointDataSpheres> {
 public:
  using Tree = ::openvdb::points::PointDataTree;
  using Leaf = Tree::LeafNodeType;

 private:
  // A leaf with its handles bound and the id of its first point.
  struct BoundLeaf {
    const Leaf* leaf;
    std::uint64_t first_id;
    ::openvdb::points::AttributeHandle<::openvdb::Vec3f> positions;
    std::optional<::openvdb::points::AttributeHandle<float>> radii;
  };

 public:
  PointDataSpheres(const ::openvdb::points::PointDataGrid& grid, PointDataRadii radii,
                   PointLookup lookup = PointLookup::automatic)
      : tree_(grid.tree()), radii_(std::move(radii)) {
    if (!take_map(grid)) return;
    if (radii_.attribute.empty() && !radius_in_domain(radii_.uniform)) {
      error_ = PointSetError::radius_outside_domain;
      return;
    }
    error_ = bind_leaves();
    if (error_ == PointSetError::none) error_ = read_points();
    if (error_ != PointSetError::none || !take_reach()) return;
    if (lookup != PointLookup::grid_buckets) {
      if (take_ball_lists(store_points(), lookup)) return;
      stored_ = {};  // only the lists read them
    }
    grow_reach_tree();
  }

  /// The number of points (ids run from 0 to this).
  std::uint64_t point_count() const { return point_count_; }

  /// One query's view of the buckets (point_hits.hpp). With grid buckets: the leaves around
  /// the cells of the last steps with their bound handles, each found once
  /// (neighbour_leaves.hpp), so that a step's slab of cells costs no search where it stays
  /// within leaves already seen. With ball lists: the lists' cursor, which tests a ball at the
  /// first cell of the walk that lists it.
  class Cursor {
   public:
    explicit Cursor(const PointDataSpheres& spheres) : spheres_(spheres), leaves_(spheres.tree_) {
      if (spheres.lists()) lists_.emplace(*spheres.lists());
    }
    /// Each point of voxel `cell` as (its id, its ball), or with ball lists each ball that
    /// reaches `cell` and not the cell asked before; false when f stopped.
    template <class F>
    bool for_each_point(const Index3& cell, F&& f) {
      if (lists_) return lists_->for_each_new(cell, [&](std::uint64_t id) { return f(id, spheres_.stored_ball(id)); });
      const ::openvdb::Coord ijk(cell[0], cell[1], cell[2]);
      const BoundLeaf* bound = leaves_.at(ijk, [&](const Leaf* leaf) {
        return leaf == nullptr ? nullptr : &spheres_.bound_leaf(leaf);
      });
      if (bound == nullptr) return true;
      return spheres_.for_each_point_of(*bound->leaf, *bound, cell, f);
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
    const PointDataSpheres& spheres_;
    NeighbourLeaves<Tree, const BoundLeaf*> leaves_;
    std::optional<BallListTree::Cursor> lists_;
  };
  Cursor cursor() const { return Cursor(*this); }

  /// Point `id`'s ball (id < point_count()), world coordinates, its centre exact.
  points::Sphere ball(std::uint64_t id) const {
    const auto after = std::upper_bound(leaves_.begin(), leaves_.end(), id,
                                        [](std::uint64_t n, const BoundLeaf& b) { return n < b.first_id; });
    const BoundLeaf& bound = *(after - 1);
    const auto index = static_cast<::openvdb::Index>(id - bound.first_id);
    // The voxel: the first whose running count passes the index.
    ::openvdb::Index offset = 0;
    while (end_of(*bound.leaf, offset) <= index) ++offset;
    const ::openvdb::Coord ijk = bound.leaf->offsetToGlobalCoord(offset);
    return ball_of(bound, index, {ijk[0], ijk[1], ijk[2]});
  }

 private:
  // One past the index of voxel `offset`'s last point (a PointDataGrid's voxel value).
  static ::openvdb::Index end_of(const Leaf& leaf, ::openvdb::Index offset) {
    return static_cast<::openvdb::Index>(leaf.getValue(offset));
  }

  // A leaf of the tree's bound record (the leaf is one of leaves_).
  const BoundLeaf& bound_leaf(const Leaf* leaf) const {
    return *std::lower_bound(by_address_.begin(), by_address_.end(), leaf,
                             [](const AddressedLeaf& a, const Leaf* l) { return std::less<const Leaf*>()(a.first, l); })
                ->second;
  }

  points::Sphere ball_of(const BoundLeaf& bound, ::openvdb::Index index,
                         const std::array<std::int32_t, 3>& voxel) const {
    const ::openvdb::Vec3f w = bound.positions.get(index);
    const double radius = bound.radii ? static_cast<double>(bound.radii->get(index)) : radii_.uniform;
    return points::grid_point_ball(map_, voxel, {w[0], w[1], w[2]}, radius);
  }

  // A point as the ball lists' queries read it (its radius when the radii are an attribute).
  struct StoredPoint {
    std::array<std::int32_t, 3> voxel;
    std::array<float, 3> offset;
    float radius;
  };

  points::Sphere stored_ball(std::uint64_t id) const {
    const StoredPoint& p = stored_[id];
    return points::grid_point_ball(map_, p.voxel, p.offset,
                                   radii_.attribute.empty() ? radii_.uniform : static_cast<double>(p.radius));
  }

  // Copies every point into stored_ and returns the cell boxes of their balls, by id.
  std::vector<points::BallBox> store_points() {
    std::vector<points::BallBox> balls;
    stored_.reserve(point_count_);
    balls.reserve(point_count_);
    for (const BoundLeaf& bound : leaves_) {
      ::openvdb::Index begin = 0;
      for (::openvdb::Index offset = 0; offset < Leaf::SIZE; ++offset) {
        const ::openvdb::Index end = end_of(*bound.leaf, offset);
        const ::openvdb::Coord ijk = bound.leaf->offsetToGlobalCoord(offset);
        for (::openvdb::Index i = begin; i < end; ++i) {
          const ::openvdb::Vec3f w = bound.positions.get(i);
          const float radius = bound.radii ? bound.radii->get(i) : 0.0f;
          stored_.push_back(StoredPoint{{ijk[0], ijk[1], ijk[2]}, {w[0], w[1], w[2]}, radius});
          balls.push_back({bound.first_id + i,
                           points::grid_point_cell_box(map_, stored_.back().voxel, stored_.back().offset,
                                                       bound.radii ? static_cast<double>(radius) : radii_.uniform)});
        }
        begin = end;
      }
    }
    return balls;
  }

  template <class F>
  bool for_each_point_of(const Leaf& leaf, const BoundLeaf& bound, const Index3& cell, F&& f) const {
    const ::openvdb::Index offset = Leaf::coordToOffset(::openvdb::Coord(cell[0], cell[1], cell[2]));
    const ::openvdb::Index end = end_of(leaf, offset);
    const std::array<std::int32_t, 3> voxel{static_cast<std::int32_t>(cell[0]),
                                            static_cast<std::int32_t>(cell[1]),
                                            static_cast<std::int32_t>(cell[2])};
    for (::openvdb::Index i = offset == 0 ? 0 : end_of(leaf, offset - 1); i < end; ++i)
      if (!f(bound.first_id + i, ball_of(bound, i, voxel))) return false;
    return true;
  }

  // Binds every leaf's handles, numbering the points; checks the attributes' types.
  PointSetError bind_leaves() {
    for (auto leaf = tree_.cbeginLeaf(); leaf; ++leaf) {
      const auto& descriptor = leaf->attributeSet().descriptor();
      const std::size_t p = descriptor.find("P");
      if (p == ::openvdb::points::AttributeSet::INVALID_POS ||
          descriptor.valueType(p) != ::openvdb::typeNameAsString<::openvdb::Vec3f>())
        return PointSetError::no_positions;
      std::optional<::openvdb::points::AttributeHandle<float>> radii;
      if (!radii_.attribute.empty()) {
        const std::size_t r = descriptor.find(radii_.attribute);
        if (r == ::openvdb::points::AttributeSet::INVALID_POS ||
            descriptor.valueType(r) != ::openvdb::typeNameAsString<float>())
          return PointSetError::no_radius_attribute;
        radii.emplace(leaf->constAttributeArray(r));
      }
      leaves_.push_back(BoundLeaf{&*leaf, point_count_,
                                  ::openvdb::points::AttributeHandle<::openvdb::Vec3f>(leaf->constAttributeArray(p)),
                                  std::move(radii)});
      point_count_ += leaf->pointCount();
    }
    for (const BoundLeaf& bound : leaves_) by_address_.emplace_back(bound.leaf, &bound);
    std::sort(by_address_.begin(), by_address_.end(), [](const AddressedLeaf& a, const AddressedLeaf& b) {
      return std::less<const Leaf*>()(a.first, b.first);
    });
    return PointSetError::none;
  }

  // Checks every point's ball; sets max_radius_ and displacement_ and marks the nonempty
  // voxels in the reach tree.
  PointSetError read_points() {
    const Ray<double> probe{{0, 0, 0}, {1, 0, 0}, 0, 1};  // a ray in the domain, for the ball check
    for (const BoundLeaf& bound : leaves_) {
      ::openvdb::Index begin = 0;
      for (::openvdb::Index offset = 0; offset < Leaf::SIZE; ++offset) {
        const ::openvdb::Index end = end_of(*bound.leaf, offset);
        if (end == begin) continue;
        const ::openvdb::Coord ijk = bound.leaf->offsetToGlobalCoord(offset);
        reach_tree_.setValueOn(ijk);
        for (::openvdb::Index i = begin; i < end; ++i) {
          const ::openvdb::Vec3f w = bound.positions.get(i);
          for (int a = 0; a < 3; ++a) {
            if (!std::isfinite(w[a])) return PointSetError::point_outside_domain;
            const double cell = ijk[a] + points::cell_shift_of(w[a]);
            if (!(cell >= -0x1p31 && cell < 0x1p31)) return PointSetError::cell_out_of_range;
            displacement_ = std::max(displacement_, static_cast<std::int64_t>(std::fabs(cell - ijk[a])));
          }
          const points::Sphere ball = ball_of(bound, i, {ijk[0], ijk[1], ijk[2]});
          if (!radius_in_domain(ball.radius)) return PointSetError::radius_outside_domain;
          switch (points::check_sphere_query(probe, ball)) {
            case points::SphereError::none: break;
            case points::SphereError::center_tail: return PointSetError::position_too_fine;
            default: return PointSetError::point_outside_domain;
          }
          max_radius_ = std::max(max_radius_, ball.radius);
        }
        begin = end;
      }
    }
    return PointSetError::none;
  }

  const Tree& tree_;
  PointDataRadii radii_;
  using AddressedLeaf = std::pair<const Leaf*, const BoundLeaf*>;
  std::vector<BoundLeaf> leaves_;            // in tree order: first_id increasing
  std::vector<AddressedLeaf> by_address_;    // the same, sorted by leaf address
  std::vector<StoredPoint> stored_;           // by id; with ball lists only
  std::uint64_t point_count_ = 0;
};

}  // namespace celldda::vdb
