// Embree's sphere points (RTC_GEOMETRY_TYPE_SPHERE_POINT) as a points benchmark baseline: its
// own translation unit, so that Embree's headers stay apart from OpenVDB's.
#pragma once

#include <array>
#include <cstdint>
#include <memory>
#include <vector>

#include "celldda/ray.hpp"

namespace celldda::bench {

/// A built Embree scene of balls (float: Embree's precision), with its build time and the
/// bytes its device holds.
class EmbreeSpheres {
 public:
  /// Builds the BVH over `centers` and `radii` (converted to float).
  EmbreeSpheres(const std::vector<std::array<double, 3>>& centers, const std::vector<double>& radii);
  ~EmbreeSpheres();
  EmbreeSpheres(const EmbreeSpheres&) = delete;
  EmbreeSpheres& operator=(const EmbreeSpheres&) = delete;

  double build_seconds() const { return build_seconds_; }
  std::int64_t bytes() const { return bytes_; }

  /// The nearest ball hit (its index), or -1; the ray converted to float.
  std::int64_t first_hit(const Ray<double>& ray) const;
  /// Whether some ball is hit.
  bool any_hit(const Ray<double>& ray) const;

 private:
  struct State;
  std::unique_ptr<State> state_;
  double build_seconds_ = 0;
  std::int64_t bytes_ = 0;
};

}  // namespace celldda::bench
