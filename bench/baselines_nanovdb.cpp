// NanoVDB's DDA<Ray<T>, Coord, 1> and HDDA<Ray<T>, Coord> at dim 1, the way its ray marchers
// use them: a nanovdb::Ray over [t0, t1], the DDA constructed from it, then step().
// The only translation unit that includes NanoVDB.
#include <benchmark/benchmark.h>
#include <nanovdb/util/HDDA.h>
#include <nanovdb/util/Ray.h>

#include "implementation_of.hpp"
#include "node_dda_driver.hpp"

namespace celldda::bench {
namespace {

template <class T>
using NanoRay = nanovdb::Ray<T>;

// In cell convention the origin is offset by 1/2 in T, as the seed's recipe does.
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

  template <class T, class Sink>
  static Outcome trace(const Ray<T>& ray, Convention convention, std::uint64_t cap, Sink&& sink) {
    nanovdb::DDA<NanoRay<T>, nanovdb::Coord, 1> dda(nano_ray(ray, convention));
    return drive_node_dda(dda, ray.t0, ray.t1, cap, sink);
  }

  template <class T>
  static void set_up(const Ray<T>& ray, Convention convention) {
    nanovdb::DDA<NanoRay<T>, nanovdb::Coord, 1> dda(nano_ray(ray, convention));
    benchmark::DoNotOptimize(dda);
  }
};

struct NanoVdbHdda {
  static constexpr const char* name = "nanovdb-hdda";

  template <class T, class Sink>
  static Outcome trace(const Ray<T>& ray, Convention convention, std::uint64_t cap, Sink&& sink) {
    nanovdb::HDDA<NanoRay<T>, nanovdb::Coord> hdda(nano_ray(ray, convention), 1);
    return drive_node_dda(hdda, ray.t0, ray.t1, cap, sink);
  }

  template <class T>
  static void set_up(const Ray<T>& ray, Convention convention) {
    nanovdb::HDDA<NanoRay<T>, nanovdb::Coord> hdda(nano_ray(ray, convention), 1);
    benchmark::DoNotOptimize(hdda);
  }
};

}  // namespace

template <class T>
std::vector<Implementation<T>> nanovdb_baselines() {
  return {implementation_of<NanoVdbDda, T>(), implementation_of<NanoVdbHdda, T>()};
}

template std::vector<Implementation<float>> nanovdb_baselines();
template std::vector<Implementation<double>> nanovdb_baselines();

}  // namespace celldda::bench
