// OpenVDB's answers to "the spans" on the scenes' OpenVDB grids, the float ray given exactly
// as a math::Ray<double> (their default; index space):
//   openvdb-volume-ray-intersector  tools::VolumeRayIntersector (no dilation): setIndexRay,
//                                   then march(t0, t1) until it returns false;
//   openvdb-volume-hdda             math::VolumeHDDA<FloatTree, Ray<double>, 2> as a user
//                                   drives it: the ray clipped to the box the intersector clips
//                                   to, hits() into a list kept across rays, with a
//                                   ValueAccessor held across rays.
// Both report runs of leaf nodes and active tiles, not of voxels (what they are for: a leaf
// holds inactive voxels too), so their spans differ from the exact ones by design; the error
// columns say how often. VolumeHDDA's steps are counted through an accessor wrapper (every
// probeConstNode() a DDA step at some node level; it never looks at voxels); the
// intersector's accessor is its own, and its steps are not counted.
#include <benchmark/benchmark.h>

#include <vector>

#include <openvdb/math/DDA.h>
#include <openvdb/math/Ray.h>
#include <openvdb/tools/RayIntersector.h>

#include "tree_implementations.hpp"
#include "tree_scene_openvdb.hpp"

namespace celldda::bench {
namespace {

using RayD = openvdb::math::Ray<double>;

RayD ray_of(const Ray<float>& ray) {
  return RayD(openvdb::Vec3d(ray.origin[0], ray.origin[1], ray.origin[2]),
              openvdb::Vec3d(ray.direction[0], ray.direction[1], ray.direction[2]), ray.t0, ray.t1);
}

class Intersector {
 public:
  static constexpr const char* name = "openvdb-volume-ray-intersector";
  static constexpr TreeQuery query = TreeQuery::spans;
  static constexpr bool double_times = true;

  explicit Intersector(const TreeScene& scene) : intersector_(*scene.openvdb->grid) {}

  std::uint64_t run(const Ray<float>& ray) {
    std::uint64_t spans = 0;
    march(ray, [&](double t0, double t1) {
      benchmark::DoNotOptimize(t0);
      benchmark::DoNotOptimize(t1);
      ++spans;
    });
    return spans > 0;
  }

  TreeAnswer trace(const Ray<float>& ray) {
    TreeAnswer answer;
    answer.counted = false;
    march(ray, [&](double t0, double t1) { answer.spans.push_back({t0, t1}); });
    return answer;
  }

 private:
  template <class Sink>
  void march(const Ray<float>& ray, Sink&& sink) {
    if (!intersector_.setIndexRay(ray_of(ray))) return;
    double t0 = 0, t1 = 0;
    while (intersector_.march(t0, t1)) sink(t0, t1);
  }

  openvdb::tools::VolumeRayIntersector<openvdb::FloatGrid> intersector_;
};

// The accessor as VolumeHDDA uses it, counting its DDA steps.
struct SteppedAccessor {
  openvdb::FloatGrid::ConstAccessor& accessor;
  std::uint64_t* steps;  // null: not counted
  template <class NodeT>
  const NodeT* probeConstNode(const openvdb::Coord& xyz) {
    if (steps != nullptr) ++*steps;
    return accessor.template probeConstNode<NodeT>(xyz);
  }
  bool isValueOn(const openvdb::Coord& xyz) { return accessor.isValueOn(xyz); }
};

class VolumeHdda {
 public:
  static constexpr const char* name = "openvdb-volume-hdda";
  static constexpr TreeQuery query = TreeQuery::spans;
  static constexpr bool double_times = true;

  // The box VolumeRayIntersector's constructor clips to: the active nodes' bounds, one past.
  explicit VolumeHdda(const TreeScene& scene) : accessor_(scene.openvdb->grid->getConstAccessor()) {
    scene.openvdb->grid->tree().root().evalActiveBoundingBox(box_, false);
    box_.max().offset(1);
  }

  std::uint64_t run(const Ray<float>& ray) {
    hits(ray, nullptr);
    for (const auto& span : times_) benchmark::DoNotOptimize(span);
    return !times_.empty();
  }

  TreeAnswer trace(const Ray<float>& ray) {
    TreeAnswer answer;
    hits(ray, &answer.nodes);
    for (const auto& span : times_) answer.spans.push_back({span.t0, span.t1});
    return answer;
  }

 private:
  void hits(const Ray<float>& ray, std::uint64_t* steps) {
    times_.clear();
    RayD r = ray_of(ray);
    if (!r.clip(box_)) return;
    SteppedAccessor accessor{accessor_, steps};
    hdda_.hits(r, accessor, times_);
  }

  openvdb::FloatGrid::ConstAccessor accessor_;
  openvdb::math::CoordBBox box_;
  openvdb::math::VolumeHDDA<openvdb::FloatTree, RayD, openvdb::FloatTree::RootNodeType::ChildNodeType::LEVEL> hdda_;
  std::vector<RayD::TimeSpan> times_;
};

}  // namespace

std::vector<TreeImplementation> openvdb_tree_baselines() {
  return {tree_implementation_of<Intersector>(), tree_implementation_of<VolumeHdda>()};
}

}  // namespace celldda::bench
