// NanoVDB's DDA<Ray<T>, Coord, 1> and HDDA<Ray<T>, Coord> at dim 1, through the shared peer
// drivers (peers/include/celldda_peers/nanovdb_dda.hpp). The only benchmark translation unit
// that includes NanoVDB.
#include <benchmark/benchmark.h>

#include "celldda_peers/nanovdb_dda.hpp"
#include "implementation_of.hpp"

namespace celldda::bench {
namespace {

struct NanoVdbDda {
  using Peer = peers::NanoVdbDda;
  static constexpr const char* name = Peer::name;

  template <class T, class Sink>
  static Outcome trace(const Ray<T>& ray, Convention convention, std::uint64_t cap, Sink&& sink) {
    const peers::Driven driven = Peer::trace(ray, convention, cap, sink);
    return {driven.entries, driven.truncated};
  }

  template <class T>
  static void set_up(const Ray<T>& ray, Convention convention) {
    Peer::Dda<T> dda(peers::nano_ray(ray, convention));
    benchmark::DoNotOptimize(dda);
  }
};

struct NanoVdbHdda {
  using Peer = peers::NanoVdbHdda;
  static constexpr const char* name = Peer::name;

  template <class T, class Sink>
  static Outcome trace(const Ray<T>& ray, Convention convention, std::uint64_t cap, Sink&& sink) {
    const peers::Driven driven = Peer::trace(ray, convention, 0, cap, sink);
    return {driven.entries, driven.truncated};
  }

  template <class T>
  static void set_up(const Ray<T>& ray, Convention convention) {
    Peer::Dda<T> hdda(peers::nano_ray(ray, convention), 1);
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
