// celldda on the scenes' OpenVDB grids: the hierarchical queries (celldda::vdb's tree view),
// and the flat traversal they are measured against: the core's exact voxel iterator (ExactDDA,
// the contract's list) over the ray clipped to the active voxels' bounding box, tiles included
// (TreeScene::active_lo, active_hi), every voxel looked up with a ValueAccessor's isValueOn,
// the brute force's own test (with NanoVDB's ReadAccessor::isActive instead, it differed from
// the brute force on some fog rays, as NanoVDB's HDDA driven by hand does: not investigated).
// The flat traversal has no nodes; its voxels are the entries it steps.
#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <optional>

#include "celldda/exact_dda.hpp"
#include "celldda/validate.hpp"
#include "celldda_openvdb/tree_view.hpp"
#include "tree_celldda.hpp"
#include "tree_scene_openvdb.hpp"

namespace celldda::bench {
namespace {

struct OpenVdbGrids {
  static constexpr const char* name = "celldda-tree-openvdb";
  using View = vdb::TreeView<openvdb::FloatTree>;
  static View view_of(const TreeScene& scene) { return vdb::view_of(*scene.openvdb->grid); }
};

template <TreeQuery Q>
class CellddaFlat {
 public:
  static constexpr const char* name = "celldda-flat";
  static constexpr TreeQuery query = Q;
  static constexpr bool double_times = false;

  explicit CellddaFlat(const TreeScene& scene) : accessor_(scene.openvdb->grid->getConstAccessor()) {
    // One voxel more on every side (node convention: voxel i is [i, i + 1)); see clip().
    for (int a = 0; a < 3; ++a) {
      lower_[a] = scene.active_lo[a] - 1.0;
      upper_[a] = scene.active_hi[a] + 2.0;
    }
  }

  std::uint64_t run(const Ray<float>& ray) {
    std::uint64_t steps = 0;
    if constexpr (Q == TreeQuery::first) {
      const std::optional<Entry<float>> first = first_active(ray, steps);
      benchmark::DoNotOptimize(first);
      return first.has_value();
    } else {
      std::uint64_t spans = 0;
      for_each_span(ray, steps, [&](float t_enter, float t_exit) {
        benchmark::DoNotOptimize(t_enter);
        benchmark::DoNotOptimize(t_exit);
        ++spans;
      });
      return spans > 0;
    }
  }

  TreeAnswer trace(const Ray<float>& ray) {
    TreeAnswer answer;
    if constexpr (Q == TreeQuery::first) {
      if (const std::optional<Entry<float>> first = first_active(ray, answer.voxels)) {
        answer.found = true;
        answer.ijk = first->ijk;
        answer.t_enter = first->t_enter;
      }
    } else {
      for_each_span(ray, answer.voxels, [&](float t_enter, float t_exit) { answer.spans.push_back({t_enter, t_exit}); });
    }
    return answer;
  }

 private:
  // Calls visit(entry, active) for each entry of the clipped ray until it returns false.
  template <class Visit>
  void walk(const Ray<float>& ray, std::uint64_t& steps, Visit&& visit) {
    Ray<float> clipped = ray;
    VoxelSpan span;
    exact::PathCounts counts;
    if (!clip(clipped) || validate(clipped, Convention::node, span, counts) != RayError::none) return;
    ExactDDA<float> dda(clipped, Grid{Convention::node, 0}, span);
    Entry<float> entry;
    while (dda.next(entry)) {
      ++steps;
      if (!visit(entry, accessor_.isValueOn(openvdb::Coord(entry.ijk[0], entry.ijk[1], entry.ijk[2])))) return;
    }
  }

  std::optional<Entry<float>> first_active(const Ray<float>& ray, std::uint64_t& steps) {
    std::optional<Entry<float>> first;
    walk(ray, steps, [&](const Entry<float>& entry, bool active) {
      if (active) first = entry;
      return !active;
    });
    return first;
  }

  // A span: consecutive active entries of the list (an inactive entry, zero-length ones
  // included, ends it), as tree_view.hpp's Span defines it.
  template <class Sink>
  void for_each_span(const Ray<float>& ray, std::uint64_t& steps, Sink&& sink) {
    bool open = false;
    float t_enter = 0, t_exit = 0;
    walk(ray, steps, [&](const Entry<float>& entry, bool active) {
      if (active) {
        if (!open) t_enter = entry.t_enter;
        t_exit = entry.t_exit;
        open = true;
      } else if (open) {
        sink(t_enter, t_exit);
        open = false;
      }
      return true;
    });
    if (open) sink(t_enter, t_exit);
  }

  // Narrows [t0, t1] to the grown box [lower_, upper_). Every active voxel lies in the box one
  // voxel inside it, and on each axis the ray enters the grown slab 1 / |d_a| >= 1 (|d_a| <= 1:
  // unit directions) earlier and leaves it as much later than the inner one; the slab times are
  // computed in double from the float ray's exact values, within a few ulps of double of them
  // (|t| < 2^24 here: under 2^-26), and rounded outward to float. So the clipped range holds
  // every instant the ray is in an active voxel, strictly inside it unless that instant is the
  // ray's own t0 or t1, and every active voxel's entry has the times of the unclipped list.
  bool clip(Ray<float>& ray) const {
    double t0 = ray.t0, t1 = ray.t1;
    for (int a = 0; a < 3; ++a) {
      const double o = ray.origin[a], d = ray.direction[a];
      if (d == 0) {
        if (o < lower_[a] || o >= upper_[a]) return false;
        continue;
      }
      double enter = (lower_[a] - o) / d, leave = (upper_[a] - o) / d;
      if (enter > leave) std::swap(enter, leave);
      t0 = std::max(t0, enter);
      t1 = std::min(t1, leave);
    }
    if (t0 > t1) return false;
    float f0 = static_cast<float>(t0), f1 = static_cast<float>(t1);
    if (f0 > t0) f0 = std::nextafter(f0, -std::numeric_limits<float>::infinity());
    if (f1 < t1) f1 = std::nextafter(f1, std::numeric_limits<float>::infinity());
    ray.t0 = std::max(ray.t0, f0);
    ray.t1 = std::min(ray.t1, f1);
    return true;
  }

  openvdb::FloatGrid::ConstAccessor accessor_;
  std::array<double, 3> lower_{}, upper_{};
};

}  // namespace

std::vector<TreeImplementation> celldda_tree_openvdb() {
  return {tree_implementation_of<CellddaTree<OpenVdbGrids, TreeQuery::first>>(),
          tree_implementation_of<CellddaTree<OpenVdbGrids, TreeQuery::spans>>(),
          tree_implementation_of<CellddaFlat<TreeQuery::first>>(),
          tree_implementation_of<CellddaFlat<TreeQuery::spans>>()};
}

}  // namespace celldda::bench
