// OpenVDB's voxel DDA, math::DDA<math::Ray<T>, 0>, the way its ray marchers use it: a math::Ray
// over [t0, t1] (which computes the inverse direction), DDA::init from it, then step().
// The only translation unit that includes OpenVDB.
#include <benchmark/benchmark.h>
#include <openvdb/math/DDA.h>
#include <openvdb/math/Ray.h>

#include "implementation_of.hpp"
#include "node_dda_driver.hpp"

namespace celldda::bench {
namespace {

struct OpenVdbDda {
  static constexpr const char* name = "openvdb-dda";

  template <class T>
  using VdbRay = openvdb::math::Ray<T>;

  // In cell convention the origin is offset by 1/2 in T, as the seed's recipe does.
  template <class T>
  static VdbRay<T> ray_of(const Ray<T>& ray, Convention convention) {
    using Vec3 = typename VdbRay<T>::Vec3Type;
    const T offset = convention == Convention::cell ? T(0.5) : T(0);
    const Vec3 eye(ray.origin[0] + offset, ray.origin[1] + offset, ray.origin[2] + offset);
    const Vec3 direction(ray.direction[0], ray.direction[1], ray.direction[2]);
    return VdbRay<T>(eye, direction, ray.t0, ray.t1);
  }

  template <class T, class Sink>
  static Outcome trace(const Ray<T>& ray, Convention convention, std::uint64_t cap, Sink&& sink) {
    openvdb::math::DDA<VdbRay<T>, 0> dda(ray_of(ray, convention));
    return drive_node_dda(dda, ray.t0, ray.t1, cap, sink);
  }

  template <class T>
  static void set_up(const Ray<T>& ray, Convention convention) {
    openvdb::math::DDA<VdbRay<T>, 0> dda(ray_of(ray, convention));
    benchmark::DoNotOptimize(dda);
  }
};

}  // namespace

template <class T>
std::vector<Implementation<T>> openvdb_baselines() {
  return {implementation_of<OpenVdbDda, T>()};
}

template std::vector<Implementation<float>> openvdb_baselines();
template std::vector<Implementation<double>> openvdb_baselines();

}  // namespace celldda::bench
