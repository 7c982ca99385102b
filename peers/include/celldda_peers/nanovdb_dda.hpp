// NanoVDB's DDA<Ray<T>, Coord, Dim> and HDDA<Ray<T>, Coord>, the way its ray marchers use
// them: a nanovdb::Ray over [t0, t1], the DDA constructed from it, then step(), turned into
// entries by drive_node_dda. Includes NanoVDB: only the translation units that drive it
// include this header (bench/baselines_nanovdb.cpp, peers/src/nanovdb_peer.cpp).
#pragma once

#include <nanovdb/util/HDDA.h>
#include <nanovdb/util/Ray.h>

#include "celldda_peers/node_dda_driver.hpp"

namespace celldda::peers {

template <class T>
using NanoRay = nanovdb::Ray<T>;

/// The ray as NanoVDB gets it. In cell convention the origin is offset by 1/2 in T, as the
/// seed's recipe does; in node convention it is the ray as it is.
template <class T>
NanoRay<T> nano_ray(const Ray<T>& ray, Convention convention) {
  using Vec3 = typename NanoRay<T>::Vec3Type;
  const T offset = convention == Convention::cell ? T(0.5) : T(0);
  const Vec3 eye(ray.origin[0] + offset, ray.origin[1] + offset, ray.origin[2] + offset);
  const Vec3 direction(ray.direction[0], ray.direction[1], ray.direction[2]);
  return NanoRay<T>(eye, direction, ray.t0, ray.t1);
}

struct NanoVdbDda {
  static constexpr const char* name = "nanovdb-dda";
  template <class T, int Log2Dim = 0>
  using Dda = nanovdb::DDA<NanoRay<T>, nanovdb::Coord, 1 << Log2Dim>;

  /// The entries of `ray` in blocks of 2^Log2Dim voxels, at most `cap`.
  template <int Log2Dim = 0, class T, class Sink>
  static Driven trace(const Ray<T>& ray, Convention convention, std::uint64_t cap, Sink&& sink) {
    Dda<T, Log2Dim> dda(nano_ray(ray, convention));
    return drive_node_dda(dda, ray.t0, ray.t1, cap, sink);
  }
};

struct NanoVdbHdda {
  static constexpr const char* name = "nanovdb-hdda";
  template <class T>
  using Dda = nanovdb::HDDA<NanoRay<T>, nanovdb::Coord>;

  /// The entries of `ray` in blocks of 2^level voxels (HDDA's dim is a run-time value), at
  /// most `cap`.
  template <class T, class Sink>
  static Driven trace(const Ray<T>& ray, Convention convention, unsigned level, std::uint64_t cap,
                      Sink&& sink) {
    Dda<T> hdda(nano_ray(ray, convention), 1 << level);
    return drive_node_dda(hdda, ray.t0, ray.t1, cap, sink);
  }
};

}  // namespace celldda::peers
