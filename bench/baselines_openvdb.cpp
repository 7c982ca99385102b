// OpenVDB's voxel DDA, math::DDA<math::Ray<T>, 0>, through the shared peer driver
// (peers/include/celldda_peers/openvdb_dda.hpp). The only benchmark translation unit that
// includes OpenVDB.
#include <benchmark/benchmark.h>

#include "celldda_peers/openvdb_dda.hpp"
#include "implementation_of.hpp"

namespace celldda::bench {
namespace {

struct OpenVdbDda {
  using Peer = peers::OpenVdbDda;
  static constexpr const char* name = Peer::name;

  template <class T, class Sink>
  static Outcome trace(const Ray<T>& ray, Convention convention, std::uint64_t cap, Sink&& sink) {
    const peers::Driven driven = Peer::trace(ray, convention, cap, sink);
    return {driven.entries, driven.truncated};
  }

  template <class T>
  static void set_up(const Ray<T>& ray, Convention convention) {
    Peer::Dda<T> dda(Peer::ray_of(ray, convention));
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
