// The flat exact traversal of a world-space ray through an axis-aligned map (contract section
// 10): RunLengthDDA walks the index lattice as it does in index space (its boundaries are the
// index-space boundaries m), and this Crossings policy times each crossing at the world
// boundary W(m) = T + s m, exactly rounded (world_exact.hpp). Index space is the identity map,
// but it keeps its own faster policy (exact_dda.hpp); this one is for world rays.
#pragma once

#include <array>
#include <cstdint>

#include "celldda/exact/path_counts.hpp"
#include "celldda/ray.hpp"
#include "celldda/ray_error.hpp"
#include "celldda/run_length_dda.hpp"
#include "celldda/trace.hpp"
#include "celldda/validate.hpp"
#include "celldda/world/axis_map.hpp"
#include "celldda/world/world_exact.hpp"

namespace celldda::world {

/// The ray's three axes with the map's, in double.
template <class T>
std::array<WorldAxis, 3> axes_of(const Ray<T>& ray, const AxisMap& map) {
  std::array<WorldAxis, 3> axes;
  for (int a = 0; a < 3; ++a)
    axes[a] = WorldAxis::of(ray.origin[a], ray.direction[a], map.translation()[a], map.scale()[a]);
  return axes;
}

/// The exact Crossings policy for RunLengthDDA in world space.
template <class T>
class WorldCrossings {
 public:
  /// A crossing: its correctly rounded time and the index-space boundary m it crosses.
  struct Crossing {
    T time;
    double boundary = 0;
  };

  WorldCrossings(const Ray<T>& ray, const AxisMap& map) : axes_(axes_of(ray, map)) {
    for (int a = 0; a < 3; ++a) inverse_[a] = 1.0 / axes_[a].direction;
  }

  /// Axis a's crossing of index-space boundary m: RN_T((T + s m - o) / d).
  CELLDDA_HOT_INLINE Crossing crossing(int a, double m) {
    return {round_crossing<T>(axes_[a], m, inverse_[a], counts_), m};
  }

  /// sign(t_x - t_y), exactly (asked only when the rounded times are equal).
  int compare(int a, const Crossing& x, int b, const Crossing& y) {
    ++counts_.tie_checks;
    ++counts_.tie_fallbacks;
    return compare_crossings(axes_[a], x.boundary, axes_[b], y.boundary);
  }

  /// How often each exact decision needed its fallback.
  const exact::PathCounts& path_counts() const { return counts_; }

 private:
  std::array<WorldAxis, 3> axes_{};
  std::array<double, 3> inverse_{};  // fl(1 / d), for the rounding's correction term
  exact::PathCounts counts_;
};

/// The exact world traversal iterator: `WorldDDA<T> dda(ray, grid, span, WorldCrossings<T>(ray,
/// map));` with `span` from validate_world(), then `while (dda.next(entry))`.
template <class T>
using WorldDDA = RunLengthDDA<T, WorldCrossings<T>>;

/// validate() for a world ray: the same checks in the same order, the end voxels located in
/// world space exactly (world::locate), index_out_of_range when one leaves int32.
template <class T>
RayError validate_world(const Ray<T>& ray, const AxisMap& map, Convention convention,
                        VoxelSpan& span, exact::PathCounts& counts) {
  const RayError error = validate(ray, convention, span, counts, Ends::finite);
  if (error != RayError::none) return error;
  const double h = index_offset(convention);
  const std::array<WorldAxis, 3> axes = axes_of(ray, map);
  for (int a = 0; a < 3; ++a) {
    const exact::Located first = locate(axes[a], ray.t0, h, counts);
    const exact::Located last = ray.t1 == ray.t0 ? first : locate(axes[a], ray.t1, h, counts);
    if (!first.in_range || !last.in_range) return RayError::index_out_of_range;
    span.first[a] = first.index;
    span.last[a] = last.index;
  }
  return RayError::none;
}

/// trace() in exact mode for a ray in world coordinates: the entries are index-space cells
/// (or blocks) with the times at which the world ray enters and leaves their world boxes,
/// correctly rounded. Same cap, rejections and guarantees as trace().
template <class T, class Sink>
TraceResult trace_world(const Ray<T>& ray, const AxisMap& map, Grid grid,
                        std::uint64_t max_entries, Sink&& sink) {
  TraceResult result;
  if (grid.level > max_level) {
    result.error = RayError::level_out_of_range;
    return result;
  }
  VoxelSpan span;
  result.error = validate_world(ray, map, grid.convention, span, result.path_counts);
  if (result.error != RayError::none) return result;
  WorldDDA<T> dda(ray, grid, span, WorldCrossings<T>(ray, map));
  Entry<T> entry;
  std::uint64_t entries = 0;  // a local, as in trace(): kept in a register whatever the sink does
  while (dda.next(entry)) {
    if (entries == max_entries) {
      result.truncated = true;
      break;
    }
    sink(static_cast<const Entry<T>&>(entry));
    ++entries;
  }
  result.entries = entries;
  result.path_counts += dda.crossings().path_counts();
  return result;
}

}  // namespace celldda::world
