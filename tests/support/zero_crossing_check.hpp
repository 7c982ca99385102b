// Test support: one ray's zero crossing through any tree view with values, checked against the
// oracle's tree reference (its own exact voxel list, values read through OpenVDB; compared by
// crossing_difference.hpp), and its refined hit against the level-set sphere's exact distance
// within the bound refine_crossing states. Include only from tests that use OpenVDB and the oracle.
#pragma once

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <string>

#include "celldda/tree/zero_crossing.hpp"
#include "celldda/world/world_tree.hpp"
#include "celldda_oracle_trees/tree_reference.hpp"
#include "support/crossing_difference.hpp"
#include "support/level_set_spheres.hpp"
#include "support/trace_list.hpp"
#include "support/tree_reference_answers.hpp"

namespace celldda::testing {

/// What the checks met, for the tests' own "did the rays do anything" assertions.
struct CrossingTally {
  int rays = 0;
  int found = 0;
  int none = 0;
  int with_before = 0;
  int refined = 0;          // hits checked against the sphere's distance
  double worst_ratio = 0;   // the largest |distance| / (bound + value error) met
};

template <class T>
std::string crossing_label(const Ray<T>& ray, Convention convention) {
  return std::string(convention == Convention::cell ? "cell " : "node ") + (sizeof(T) == 4 ? "float " : "double ") +
         ray_text(ray);
}

/// The crossing through `view` against the reference over `tree` (the tree the view shows, or
/// its source), and, with a sphere, the refined hit against its distance. Returns the crossing.
/// With `map` the ray is a world ray through it (world_tree.hpp's overload; no refinement).
template <class T, class View, class TreeT>
tree::ZeroCrossing<T, typename View::Value> check_crossing(const View& view, const TreeT& tree,
                                                           const Sphere* sphere, const Ray<T>& ray,
                                                           Convention convention, CrossingTally& tally,
                                                           const world::AxisMap* map = nullptr) {
  using tree::CrossingOutcome;
  const std::string what = (map != nullptr ? "world " : "") + crossing_label(ray, convention);
  const auto got = map != nullptr ? tree::first_zero_crossing(view, *map, ray, convention)
                                  : tree::first_zero_crossing(view, ray, convention);
  ++tally.rays;
  const auto reference = tree_reference(
      tree, ray, convention,
      map != nullptr ? oracle::WorldMap{map->translation(), map->scale()} : oracle::WorldMap{});
  const auto want = reference.zero_crossing(reference.active_voxels());
  const std::string difference = crossing_difference(got, want);
  EXPECT_EQ(difference, "") << what;
  if (!difference.empty() || got.outcome == CrossingOutcome::missed) return got;
  if (got.outcome != CrossingOutcome::found) {
    ++tally.none;
    return got;
  }
  ++tally.found;
  tally.with_before += got.has_before;
  if (map != nullptr) return got;
  const tree::RefinedHit hit = tree::refine_crossing(got, ray, convention);
  const double s_b = std::clamp(0.5 * got.crossing.entry.t_enter + 0.5 * got.crossing.entry.t_exit,
                                static_cast<double>(got.crossing.entry.t_enter),
                                static_cast<double>(got.crossing.entry.t_exit));
  EXPECT_LE(hit.t, s_b) << what;
  EXPECT_GE(hit.t, static_cast<double>(got.has_before ? got.before.entry.t_enter : got.t_start)) << what;
  // The bound holds where both samples are samples of the distance: the before voxel is active
  // (in the narrow band); without one, the start value is +-background, no distance.
  if (sphere != nullptr && got.has_before) {
    std::array<double, 3> o{}, d{}, p{};
    for (int a = 0; a < 3; ++a) {
      o[a] = ray.origin[a];
      d[a] = ray.direction[a];
      p[a] = o[a] + hit.t * d[a];
    }
    const double distance = std::fabs(sphere->distance(p));
    const double allowed = hit.bound + sphere->value_error() + sphere->distance_rounding(o, d, hit.t);
    EXPECT_LE(distance, allowed) << what << ": refined t " << hit.t << ", bound " << hit.bound;
    ++tally.refined;
    tally.worst_ratio = std::max(tally.worst_ratio, distance / allowed);
  }
  return got;
}

}  // namespace celldda::testing
