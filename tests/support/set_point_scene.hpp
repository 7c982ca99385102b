// Test support: a point scene (celldda/points/point_hits.hpp) held in ordered sets, with no
// grid library: each point bucketed in its exact cell (world::locate), or, for grid points, in
// its voxel as a PointDataGrid holds it; and a reach view that
// is a SetTree holding every voxel within the reach of a nonempty bucket. The fuzz target and
// the properties walk it; their reference is a brute force over the points, not this.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <map>
#include <optional>
#include <vector>

#include "celldda/exact/path_counts.hpp"
#include "celldda/points/grid_point_center.hpp"
#include "celldda/points/grown_cells.hpp"
#include "celldda/points/point_hits.hpp"
#include "celldda/points/sphere_hit.hpp"
#include "celldda/validate.hpp"
#include "celldda/world/world_exact.hpp"
#include "support/set_tree.hpp"

namespace celldda::testing {

/// Points as balls (world coordinates) in the cells of `map`.
class SetPointScene {
 public:
  /// Buckets every ball; false, as an adapter's set-up refuses, when a ball is outside the
  /// sphere domain (contract section 12), a centre's cell is outside int32 or the reach is too
  /// large (the scene is then unusable).
  bool build(const std::vector<points::Sphere>& balls, const world::AxisMap& map) {
    balls_ = balls;
    map_ = map;
    double largest = 0;
    exact::PathCounts counts;
    const Ray<double> unit_ray{{0, 0, 0}, {1, 0, 0}, 0, 1};  // in the domain: only the ball is judged
    for (std::uint64_t n = 0; n < balls.size(); ++n) {
      if (points::check_sphere_query(unit_ray, balls[n]) != points::SphereError::none) return false;
      Index3 cell{};
      for (int a = 0; a < 3; ++a) {
        const world::WorldAxis axis =
            world::WorldAxis::of(balls[n].center[a], 0, map.translation()[a], map.scale()[a]);
        const exact::Located located = world::locate(axis, 0, index_offset(Convention::cell), counts);
        if (!located.in_range) return false;
        cell[a] = static_cast<std::int32_t>(located.index);
      }
      buckets_[cell].push_back(n);
      largest = std::max(largest, balls[n].radius);
    }
    return grow_reach(largest, 0);
  }

  /// Buckets grid points as a PointDataGrid does: ball n in voxel voxels[n], its float offset
  /// offsets[n] putting it displacement floor(w + 1/2) cells away (the reach allows for it).
  /// False, as the adapter's set-up refuses, when a ball is outside the sphere domain or the
  /// reach is too large.
  bool build_grid_points(const std::vector<points::Sphere>& balls, const std::vector<std::array<std::int32_t, 3>>& voxels,
                         const std::vector<std::array<float, 3>>& offsets, const world::AxisMap& map) {
    balls_ = balls;
    map_ = map;
    double largest = 0;
    std::int64_t displacement = 0;
    const Ray<double> unit_ray{{0, 0, 0}, {1, 0, 0}, 0, 1};  // in the domain: only the ball is judged
    for (std::uint64_t n = 0; n < balls.size(); ++n) {
      if (points::check_sphere_query(unit_ray, balls[n]) != points::SphereError::none) return false;
      for (float w : offsets[n])
        displacement = std::max(displacement, static_cast<std::int64_t>(std::fabs(points::cell_shift_of(w))));
      buckets_[voxels[n]].push_back(n);
      largest = std::max(largest, balls[n].radius);
    }
    return grow_reach(largest, displacement);
  }

  /// The buckets of point_hits.hpp: the scene is its own cursor (it caches nothing).
  const SetPointScene& cursor() const { return *this; }
  template <class F>
  bool for_each_point(const Index3& cell, F&& f) const {
    const auto found = buckets_.find(cell);
    if (found == buckets_.end()) return true;
    for (std::uint64_t n : found->second)
      if (!f(n, balls_[n])) return false;
    return true;
  }

  points::PointScene<SetTree<3>, SetPointScene> scene() const {
    return {reach_tree_, *this, map_, reach_};
  }
  const std::vector<points::Sphere>& balls() const { return balls_; }
  std::size_t bucket_count() const { return buckets_.size(); }

 private:
  // The reach of the largest radius and the displacement, and the reach view around the buckets.
  bool grow_reach(double largest, std::int64_t displacement) {
    if (!points::reach_of(largest, map_, displacement, reach_)) return false;
    for (const auto& [cell, ids] : buckets_)
      for (std::int64_t i = -reach_[0]; i <= reach_[0]; ++i)
        for (std::int64_t j = -reach_[1]; j <= reach_[1]; ++j)
          for (std::int64_t k = -reach_[2]; k <= reach_[2]; ++k) {
            const std::array<std::int64_t, 3> v{cell[0] + i, cell[1] + j, cell[2] + k};
            bool in_range = true;
            for (std::int64_t x : v) in_range = in_range && x >= INT32_MIN && x <= INT32_MAX;
            if (in_range)
              reach_tree_.add_voxel({static_cast<std::int32_t>(v[0]), static_cast<std::int32_t>(v[1]),
                                     static_cast<std::int32_t>(v[2])});
          }
    return true;
  }

  std::vector<points::Sphere> balls_;
  world::AxisMap map_;
  std::map<Index3, std::vector<std::uint64_t>> buckets_;
  std::array<std::int64_t, 3> reach_{};
  SetTree<3> reach_tree_{{5, 4, 3}};
};

}  // namespace celldda::testing
