// OpenVDB's node DDA, math::DDA<math::Ray<T>, Log2Dim>, the way its ray marchers use it: a
// math::Ray over [t0, t1] (which computes the inverse direction), DDA::init from it, then
// step(), turned into entries by drive_node_dda. Includes OpenVDB: only the translation units
// that drive it include this header (bench/baselines_openvdb.cpp, peers/src/openvdb_peer.cpp).
#pragma once

#include <openvdb/math/DDA.h>
#include <openvdb/math/Ray.h>

#include "celldda_peers/node_dda_driver.hpp"

namespace celldda::peers {

struct OpenVdbDda {
  static constexpr const char* name = "openvdb-dda";

  template <class T>
  using VdbRay = openvdb::math::Ray<T>;
  template <class T, int Log2Dim = 0>
  using Dda = openvdb::math::DDA<VdbRay<T>, Log2Dim>;

  /// The ray as OpenVDB gets it. In cell convention the origin is offset by 1/2 in T, as the
  /// seed's recipe does; in node convention it is the ray as it is.
  template <class T>
  static VdbRay<T> ray_of(const Ray<T>& ray, Convention convention) {
    using Vec3 = typename VdbRay<T>::Vec3Type;
    const T offset = convention == Convention::cell ? T(0.5) : T(0);
    const Vec3 eye(ray.origin[0] + offset, ray.origin[1] + offset, ray.origin[2] + offset);
    const Vec3 direction(ray.direction[0], ray.direction[1], ray.direction[2]);
    return VdbRay<T>(eye, direction, ray.t0, ray.t1);
  }

  /// The entries of `ray` in blocks of 2^Log2Dim voxels, at most `cap`.
  template <int Log2Dim = 0, class T, class Sink>
  static Driven trace(const Ray<T>& ray, Convention convention, std::uint64_t cap, Sink&& sink) {
    Dda<T, Log2Dim> dda(ray_of(ray, convention));
    return drive_node_dda(dda, ray.t0, ray.t1, cap, sink);
  }
};

}  // namespace celldda::peers
