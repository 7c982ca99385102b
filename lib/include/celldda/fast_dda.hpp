// Fast mode: the exact set-up (start and end cells, crossing counts) with each crossing time
// recomputed from its boundary by the inverse direction, and no exact fallback.
//
// What it trades, and by how much:
//  - times: t = fl(fl(B - o) * fl(1 / d)), three roundings in double (relative error below
//    3.01 * 2^-53, so at most 2 ulps in double), clamped into [t0, t1]. The error does not
//    grow with the number of steps: no accumulation of tMax += tDelta.
//  - order: crossings are ordered by those double times, in float too (each is rounded to
//    float only when reported: at most 1 ulp off the correctly rounded time, and monotone, so
//    the list stays ordered and contiguous). Crossings of different axes closer in time than
//    the double errors may come out in the wrong order, listing a neighbour cell the exact
//    list does not have (or missing one); exact ties whose double times differ lose their
//    zero-length entry or diagonal jump, and near-ties whose double times coincide gain one.
//    Float's own rounding turns no near-tie into a tie: crossings whose double times differ
//    but round to the same float list the cell between them with zero length.
//  - never: a wrong start or end cell, a wrong number of steps per axis, a hang.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>

#include "celldda/run_length_dda.hpp"

namespace celldda {

/// The fast Crossings policy for RunLengthDDA.
template <class T>
class FastCrossings {
 public:
  explicit FastCrossings(const Ray<T>& ray) : t0_(ray.t0), t1_(ray.t1) {
    for (int a = 0; a < 3; ++a) {
      origin_[a] = ray.origin[a];
      direction_[a] = ray.direction[a];
      inverse_[a] = 1.0 / direction_[a];
    }
  }

  /// A crossing is its approximate time alone, in double whatever T is.
  struct Crossing {
    double time;
  };

  Crossing crossing(int a, double boundary) const {
    const double distance = boundary - origin_[a];
    // 1 / d overflows for |d| < 2^-1024 (then divide); 0 * inf never arises: an axis with
    // d == 0 has no crossings and is never asked.
    const double t = std::isfinite(inverse_[a]) ? distance * inverse_[a] : distance / direction_[a];
    return {std::clamp(t, t0_, t1_)};
  }

  /// Equal double times are taken as a tie.
  int compare(int, const Crossing&, int, const Crossing&) const { return 0; }

 private:
  std::array<double, 3> origin_{};
  std::array<double, 3> direction_{};
  std::array<double, 3> inverse_{};
  double t0_;  // the ray's t0 and t1, widened exactly
  double t1_;
};

/// The fast traversal iterator, set up like ExactDDA.
template <class T>
using FastDDA = RunLengthDDA<T, FastCrossings<T>>;

}  // namespace celldda
