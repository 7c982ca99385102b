// World space for NanoVDB grids (contract section 10), as the OpenVDB adapter's world.hpp:
// a grid whose map (nanovdb::Map, double part) has a diagonal matrix and taper 1 gives the
// exact AxisMap: world x_a = mVecD[a] + mMatD[4a] u_a. Another linear map: not_axis_aligned,
// and index_ray() transforms the ray as NanoVDB does, origin' = grid.worldToIndex(origin) =
// mInvMatD (origin - mVecD), direction' = grid.worldToIndexDir(direction) = mInvMatD direction,
// in double, each component rounded once to T, t0 and t1 kept; exactness holds for that ray.
// A taper other than 1 (a frustum): not_linear, no answer.
#pragma once

#include <array>

#include <nanovdb/NanoVDB.h>

#include "celldda/ray.hpp"
#include "celldda/world/axis_map.hpp"

namespace celldda::nano {

/// A grid's world space: the exact map when `error` is none.
struct World {
  world::MapError error = world::MapError::none;
  world::AxisMap map;  ///< the identity unless error is none
};

/// The axis-aligned map of a NanoVDB map, or why there is none.
inline World world_of(const ::nanovdb::Map& map) {
  World world;
  if (map.mTaperD != 1.0) {
    world.error = world::MapError::not_linear;
    return world;
  }
  for (int row = 0; row < 3; ++row)
    for (int column = 0; column < 3; ++column)
      if (row != column && map.mMatD[3 * row + column] != 0) {
        world.error = world::MapError::not_axis_aligned;
        return world;
      }
  world.error = world::AxisMap::make({map.mVecD[0], map.mVecD[1], map.mVecD[2]},
                                     {map.mMatD[0], map.mMatD[4], map.mMatD[8]}, world.map);
  return world;
}

/// world_of() of a grid's map.
template <class TreeT>
World world_of(const ::nanovdb::Grid<TreeT>& grid) {
  return world_of(grid.map());
}

/// The index-space ray of a world ray through a grid's linear map, as NanoVDB computes it (the
/// header's formula); false, `index` untouched, for a tapered one.
template <class TreeT, class T>
bool index_ray(const ::nanovdb::Grid<TreeT>& grid, const Ray<T>& world_ray, Ray<T>& index) {
  if (grid.map().mTaperD != 1.0) return false;
  const auto vec = [](const std::array<T, 3>& v) { return ::nanovdb::Vec3d(v[0], v[1], v[2]); };
  const ::nanovdb::Vec3d origin = grid.worldToIndex(vec(world_ray.origin));
  const ::nanovdb::Vec3d direction = grid.worldToIndexDir(vec(world_ray.direction));
  for (int a = 0; a < 3; ++a) {
    index.origin[a] = static_cast<T>(origin[a]);
    index.direction[a] = static_cast<T>(direction[a]);
  }
  index.t0 = world_ray.t0;
  index.t1 = world_ray.t1;
  return true;
}

}  // namespace celldda::nano
