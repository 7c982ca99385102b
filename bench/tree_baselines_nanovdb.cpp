// NanoVDB's answers to "the first active voxel" on the scenes' NanoVDB grids, each with a
// ReadAccessor held across rays (a renderer's thread keeps one):
//   nanovdb-first-active  nanovdb::firstActive (util/HDDA.h), as it is;
//   nanovdb-hdda          nanovdb::HDDA driven by hand the way firstActive drives it (clip to
//                         the root's bounding box, getDim from the accessor at each step), but
//                         probing the HDDA's own voxel instead of a point nudged 1.0001 past
//                         the step, and settling the dimension until the accessor agrees.
// Both step inside NanoVDB: their steps are counted through an accessor wrapper, every
// isActive() a step (a node when the last getDim() was above 1, else a voxel).
#include <benchmark/benchmark.h>

#include <nanovdb/util/HDDA.h>
#include <nanovdb/util/Ray.h>

#include "tree_implementations.hpp"
#include "tree_scene_nanovdb.hpp"

namespace celldda::bench {
namespace {

using Accessor = typename nanovdb::NanoGrid<float>::AccessorType;
using NanoRay = nanovdb::Ray<float>;

// What the timed runs pass: the accessor itself, nothing counted.
struct Uncounted {
  void step(std::uint32_t) {}
};

// The accessor as the HDDA functions use it, counting each isActive() at the last dimension
// getDim() returned.
template <class Count>
struct SteppedAccessor {
  const Accessor& accessor;
  Count& count;
  std::uint32_t dim = 1;
  const auto& root() const { return accessor.root(); }
  std::uint32_t getDim(const nanovdb::Coord& ijk, const NanoRay& ray) {
    dim = accessor.getDim(ijk, ray);
    return dim;
  }
  bool isActive(const nanovdb::Coord& ijk) {
    count.step(dim);
    return accessor.isActive(ijk);
  }
};

struct Counted {
  std::uint64_t nodes = 0, voxels = 0;
  void step(std::uint32_t dim) { ++(dim > 1 ? nodes : voxels); }
};

NanoRay nano_ray(const Ray<float>& ray) {
  return NanoRay(nanovdb::Vec3f(ray.origin[0], ray.origin[1], ray.origin[2]),
                 nanovdb::Vec3f(ray.direction[0], ray.direction[1], ray.direction[2]), ray.t0, ray.t1);
}

// The hand-driven HDDA (see the top of this file).
template <class A>
bool hdda_first_active(NanoRay ray, A& accessor, nanovdb::Coord& ijk, float& t) {
  if (!ray.clip(accessor.root().bbox()) || ray.t1() > 1e20f) return false;  // as firstActive
  ijk = nanovdb::RoundDown<nanovdb::Coord>(ray.start());
  nanovdb::HDDA<NanoRay, nanovdb::Coord> hdda(ray, static_cast<int>(accessor.getDim(ijk, ray)));
  // A tree has four levels of dimension: three updates reach the one that holds the voxel.
  const auto settle = [&] {
    for (int n = 0; n < 3 && hdda.update(ray, static_cast<int>(accessor.getDim(hdda.voxel(), ray))); ++n) {
    }
  };
  for (;;) {
    if (accessor.isActive(hdda.voxel())) {
      ijk = hdda.dim() == 1 ? hdda.voxel() : nanovdb::RoundDown<nanovdb::Coord>(ray(hdda.time()));
      t = hdda.time();
      return true;
    }
    if (!hdda.step()) return false;
    settle();
  }
}

template <bool hand_driven>
class NanoFirst {
 public:
  static constexpr const char* name = hand_driven ? "nanovdb-hdda" : "nanovdb-first-active";
  static constexpr TreeQuery query = TreeQuery::first;
  static constexpr bool double_times = false;

  explicit NanoFirst(const TreeScene& scene) : accessor_(scene.nanovdb->grid->getAccessor()) {}

  std::uint64_t run(const Ray<float>& ray) {
    Uncounted none;
    nanovdb::Coord ijk;
    float t = 0;
    const bool found = answer(ray, none, ijk, t);
    benchmark::DoNotOptimize(ijk);
    benchmark::DoNotOptimize(t);
    return found;
  }

  TreeAnswer trace(const Ray<float>& ray) {
    Counted counted;
    nanovdb::Coord ijk;
    float t = 0;
    TreeAnswer result;
    result.found = answer(ray, counted, ijk, t);
    if (result.found) {
      result.ijk = {ijk[0], ijk[1], ijk[2]};
      result.t_enter = t;
    }
    result.nodes = counted.nodes;
    result.voxels = counted.voxels;
    return result;
  }

 private:
  template <class Count>
  bool answer(const Ray<float>& ray, Count& count, nanovdb::Coord& ijk, float& t) {
    SteppedAccessor<Count> accessor{accessor_, count};
    NanoRay r = nano_ray(ray);
    if constexpr (hand_driven) {
      return hdda_first_active(r, accessor, ijk, t);
    } else {
      return nanovdb::firstActive(r, accessor, ijk, t);
    }
  }

  Accessor accessor_;
};

}  // namespace

std::vector<TreeImplementation> nanovdb_tree_baselines() {
  return {tree_implementation_of<NanoFirst<false>>(), tree_implementation_of<NanoFirst<true>>()};
}

}  // namespace celldda::bench
