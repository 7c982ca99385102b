// Seed mode: the recipe the project started from, kept as the baseline that benchmarks and
// the correctness report compare against. In cell convention the origin is offset by +1/2 in
// the ray's precision (which rounds: contract section 3), then OpenVDB's math::DDA runs on
// nodes exactly as it is written: tMax += tDelta accumulated in T, the step axis from
// MinIndex's comparisons, so ties are broken by axis order, not by the contract.
//
// What it gets wrong: start cells near boundaries, drift of thousands of ulps on long rays,
// ties (a sliver entry on one axis order instead of a zero-length entry or a diagonal jump),
// cells missed or added at the ends. It stops when the accumulated time passes t1, which may
// never happen when tDelta is lost against t (t + tDelta == t): drive it through trace(),
// whose cap bounds every mode.
#pragma once

#include <array>
#include <cmath>
#include <cstdint>
#include <limits>

#include "celldda/ray.hpp"
#include "celldda/validate.hpp"

namespace celldda {

/// OpenVDB's math::DDA on the offset origin, emitting contract entries.
template <class T>
class SeedDDA {
 public:
  /// `ray` must be valid (validate()).
  SeedDDA(const Ray<T>& ray, Grid grid) : enter_(ray.t0), t1_(ray.t1) {
    const std::int64_t edge = std::int64_t{1} << grid.level;
    const T offset = grid.convention == Convention::cell ? T(0.5) : T(0);
    for (int a = 0; a < 3; ++a) {
      const T eye = ray.origin[a] + offset;                   // the rounding offset
      const T position = eye + ray.direction[a] * ray.t0;     // Ray::operator()(t0)
      // Rounding can put `position` far from the validated exact point when a huge origin
      // cancels against d t0; clamping keeps the integer conversion defined (and wrong).
      const T clamped = std::fmax(std::fmin(std::floor(position), T(0x1p40)), T(-0x1p40));
      voxel_[a] = block_of(static_cast<std::int64_t>(clamped), grid.level) * edge;
      const T inverse = T(1) / ray.direction[a];
      if (ray.direction[a] == 0) {
        step_[a] = 0;
        next_[a] = std::numeric_limits<T>::max();
        delta_[a] = std::numeric_limits<T>::max();
      } else if (inverse > 0) {
        step_[a] = edge;
        next_[a] = ray.t0 + (static_cast<T>(voxel_[a] + edge) - position) * inverse;
        delta_[a] = static_cast<T>(edge) * inverse;
      } else {
        step_[a] = -edge;
        next_[a] = ray.t0 + (static_cast<T>(voxel_[a]) - position) * inverse;
        delta_[a] = static_cast<T>(-edge) * inverse;
      }
    }
  }

  /// The next entry; false once the accumulated time passed t1.
  bool next(Entry<T>& entry) {
    if (finished_) return false;
    // A branch on the axis (predicted) with constant indices after it, as NanoVDB's DDA does:
    // the next step need not wait for this one's comparisons.
    switch (min_index()) {
      case 0: return step<0>(entry);
      case 1: return step<1>(entry);
      default: return step<2>(entry);
    }
  }

 private:
  template <int axis>
  bool step(Entry<T>& entry) {
    const T t = next_[axis];
    if (!(t <= t1_)) {  // NaN from 0 * inf in the recipe stops here too
      entry = {coordinates(), enter_, t1_};
      finished_ = true;
      return true;
    }
    entry = {coordinates(), enter_, t};
    next_[axis] += delta_[axis];
    voxel_[axis] += step_[axis];
    enter_ = t;
    return true;
  }

  // OpenVDB's math::MinIndex (10.0, Math.h): the last axis of the least next time. A NaN
  // (0 * inf, where an axis of subnormal direction starts on a boundary) loses every
  // comparison, so it is picked only as axis 0, as in OpenVDB.
  int min_index() const {
    int axis = 0;
    for (int i = 1; i < 3; ++i)
      if (next_[i] <= next_[axis]) axis = i;
    return axis;
  }

  // Drift can carry the seed outside int32 on a long ray; it is then wrong, not undefined.
  Index3 coordinates() const {
    return {static_cast<std::int32_t>(voxel_[0]), static_cast<std::int32_t>(voxel_[1]),
            static_cast<std::int32_t>(voxel_[2])};
  }

  std::array<std::int64_t, 3> voxel_{};
  std::array<std::int64_t, 3> step_{};
  std::array<T, 3> next_{};
  std::array<T, 3> delta_{};
  T enter_;
  T t1_;
  bool finished_ = false;
};

}  // namespace celldda
