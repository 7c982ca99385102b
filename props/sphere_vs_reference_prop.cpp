// The ray/sphere decisions (celldda/points/sphere_hit.hpp) equal the CORE reference
// (oracle/points): whether the closed ball meets the segment, that the entry time is the
// exact one rounded to nearest, and the exact order of two balls' entries along one ray, on
// balls centred on cell and node boundaries with radii from 2^-60 to six voxels and rays
// built nearly tangent (sphere_generators.hpp).
#include <gtest/gtest.h>
#include <rapidcheck/gtest.h>

#include <cstdio>
#include <string>

#include "celldda/points/sphere_hit.hpp"
#include "celldda_oracle_points/sphere_reference.hpp"
#include "show.hpp"
#include "sphere_generators.hpp"

namespace celldda::props {
namespace {

using points::Sphere;
using points::SphereEntry;

oracle::points::Ball reference(const Sphere& s) { return {s.center, s.radius}; }

std::string hex(double x) {
  char buffer[40];
  std::snprintf(buffer, sizeof buffer, "%a", x);
  return buffer;
}

// The entry of `sphere`, checked against the reference.
SphereEntry checked_entry(const Ray<double>& ray, const Sphere& sphere) {
  const SphereEntry e = points::sphere_entry(ray, sphere);
  RC_ASSERT(e.error == points::SphereError::none);
  const bool meets = oracle::points::ball_meets_segment(ray, reference(sphere));
  if (e.hit != meets)
    RC_FAIL(std::string("hit ") + (e.hit ? "true" : "false") + ", reference " +
            (meets ? "true" : "false"));
  if (e.hit && !oracle::points::is_rounded_entry_time(ray, reference(sphere), e.t))
    RC_FAIL("entry " + hex(e.t) + ", reference " +
            hex(oracle::points::approximate_entry_time(ray, reference(sphere))));
  return e;
}

RC_GTEST_PROP(SphereVsReference, HitAndRoundedEntry, ()) {
  const Sphere sphere = *boundary_sphere();
  const Ray<double> ray = *ray_for_sphere(sphere);
  RC_PRE(points::check_sphere_query(ray, sphere) == points::SphereError::none);
  const SphereEntry e = checked_entry(ray, sphere);
  RC_CLASSIFY(e.hit, "hit");
  RC_CLASSIFY(e.inside_at_t0, "inside at t0");
}

RC_GTEST_PROP(SphereVsReference, EntryOrder, ()) {
  const Sphere first = *boundary_sphere();
  const Ray<double> ray = *ray_for_sphere(first);
  RC_PRE(points::check_sphere_query(ray, first) == points::SphereError::none);
  const SphereEntry a = checked_entry(ray, first);
  RC_PRE(a.hit);
  const Sphere second = *second_sphere(ray, first);
  RC_PRE(points::check_sphere_query(ray, second) == points::SphereError::none);
  const SphereEntry b = checked_entry(ray, second);
  if (!b.hit) return;  // a ball about a point of the ray can miss when tiny: hit checked above
  const int expected =
      oracle::points::compare_entry_times(ray, reference(first), reference(second));
  const int order = points::compare_entries(ray, first, a, second, b);
  if (order != expected)
    RC_FAIL("order " + std::to_string(order) + ", reference " + std::to_string(expected));
  RC_ASSERT(points::compare_entries(ray, second, b, first, a) == -order);
  RC_CLASSIFY(expected == 0, "tie");
  RC_CLASSIFY(a.t == b.t, "equal rounded entries");
}

}  // namespace
}  // namespace celldda::props
