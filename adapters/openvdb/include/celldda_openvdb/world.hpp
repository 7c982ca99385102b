// World space for OpenVDB grids (contract section 10): what a grid's transform offers a ray in
// world coordinates.
//
// - ScaleMap, UniformScaleMap, ScaleTranslateMap, UniformScaleTranslateMap, TranslationMap, and
//   an AffineMap whose 3x3 part is diagonal: world_of() gives the exact AxisMap, and the tree
//   queries' world overloads (celldda/world/world_tree.hpp) are exact for the world ray itself.
// - Any other linear map (rotation, shear: AffineMap, UnitaryMap, ...): world_of() says
//   MapError::not_axis_aligned; index_ray() transforms the ray to index space as OpenVDB does,
//   origin' = map.applyInverseMap(origin), direction' = map.applyInverseJacobian(direction),
//   t0 and t1 kept (not normalised: the same t means the same point), each component computed
//   by OpenVDB in double and rounded once to T. Exactness then holds for that index-space ray.
// - A non-linear map (NonlinearFrustumMap): MapError::not_linear from both; no answer at all.
#pragma once

#include <array>

#include <openvdb/openvdb.h>

#include "celldda/ray.hpp"
#include "celldda/world/axis_map.hpp"

namespace celldda::vdb {

/// A grid's world space: the exact map when `error` is none.
struct World {
  world::MapError error = world::MapError::none;
  world::AxisMap map;  ///< the identity unless error is none
};

/// The axis-aligned map of a transform, or why there is none.
inline World world_of(const ::openvdb::math::Transform& transform) {
  namespace math = ::openvdb::math;
  const math::MapBase::ConstPtr map = transform.baseMap();
  World world;
  if (!map->isLinear()) {
    world.error = world::MapError::not_linear;
    return world;
  }
  std::array<double, 3> translation{0, 0, 0}, scale{1, 1, 1};
  const auto take = [](const math::Vec3d& v, std::array<double, 3>& out) {
    out = {v[0], v[1], v[2]};
  };
  if (map->isType<math::ScaleMap>() || map->isType<math::UniformScaleMap>()) {
    take(static_cast<const math::ScaleMap&>(*map).getScale(), scale);
  } else if (map->isType<math::ScaleTranslateMap>() ||
             map->isType<math::UniformScaleTranslateMap>()) {
    const auto& st = static_cast<const math::ScaleTranslateMap&>(*map);
    take(st.getScale(), scale);
    take(st.getTranslation(), translation);
  } else if (map->isType<math::TranslationMap>()) {
    take(static_cast<const math::TranslationMap&>(*map).getTranslation(), translation);
  } else if (map->isType<math::AffineMap>() &&
             static_cast<const math::AffineMap&>(*map).isScaleTranslate()) {
    // OpenVDB's row-vector convention: x' = x m[0][0] + m[3][0] when the 3x3 part is diagonal
    // (the zero products add nothing), so the map is exactly T + s u.
    const math::Mat4d m = static_cast<const math::AffineMap&>(*map).getMat4();
    for (int a = 0; a < 3; ++a) {
      scale[a] = m(a, a);
      translation[a] = m(3, a);
    }
  } else {
    world.error = world::MapError::not_axis_aligned;
    return world;
  }
  world.error = world::AxisMap::make(translation, scale, world.map);
  return world;
}

/// world_of() of a grid's transform.
inline World world_of(const ::openvdb::GridBase& grid) { return world_of(grid.transform()); }

/// The index-space ray of a world ray through a linear transform, as OpenVDB computes it (the
/// header's formula); false, `index` untouched, for a non-linear one.
template <class T>
bool index_ray(const ::openvdb::math::Transform& transform, const Ray<T>& world_ray,
               Ray<T>& index) {
  const ::openvdb::math::MapBase::ConstPtr map = transform.baseMap();
  if (!map->isLinear()) return false;
  const auto vec = [](const std::array<T, 3>& v) { return ::openvdb::math::Vec3d(v[0], v[1], v[2]); };
  const ::openvdb::math::Vec3d origin = map->applyInverseMap(vec(world_ray.origin));
  const ::openvdb::math::Vec3d direction = map->applyInverseJacobian(vec(world_ray.direction));
  for (int a = 0; a < 3; ++a) {
    index.origin[a] = static_cast<T>(origin[a]);
    index.direction[a] = static_cast<T>(direction[a]);
  }
  index.t0 = world_ray.t0;
  index.t1 = world_ray.t1;
  return true;
}

}  // namespace celldda::vdb
