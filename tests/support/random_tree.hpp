// Test support: seeded random sparse trees and rays through them. A tree is a recipe (active
// voxels in a few clusters, active tiles at every level) that a test builds into whatever tree
// it checks (test/set_tree.hpp's, an OpenVDB grid); rays are aimed from near one cluster
// at a voxel of another, so that they pass leaves, tiles and the empty space between.
#pragma once

#include <array>
#include <cmath>
#include <cstdint>
#include <random>
#include <utility>
#include <vector>

#include "celldda/ray.hpp"

namespace celldda::testing {

/// What a random tree holds: active voxels, and active tiles as (level index k, a voxel the
/// tile holds); a tile is added only where the tree allows one (SetTree::add_tile).
struct TreeRecipe {
  std::vector<Index3> voxels;
  std::vector<std::pair<int, Index3>> tiles;
  std::vector<Index3> centres;  ///< the clusters' centres, for aiming rays
};

/// Draws a tree of `clusters` clusters of voxels within `radius` of their centres, centres
/// drawn by `centre(random)`, and `tiles_per_level` tile attempts per level near the centres
/// (`tile_radius[k]` voxels from them).
template <int Depth, class Centre>
TreeRecipe random_tree(std::mt19937_64& random, int clusters, int voxels_per_cluster, int radius,
                       int tiles_per_level, const std::array<int, Depth>& tile_radius,
                       Centre&& centre) {
  TreeRecipe recipe;
  const auto near = [&](const Index3& c, int r) {
    std::uniform_int_distribution<int> offset(-r, r);
    Index3 v{};
    for (int a = 0; a < 3; ++a)
      v[a] = static_cast<std::int32_t>(
          std::clamp<std::int64_t>(std::int64_t{c[a]} + offset(random), INT32_MIN, INT32_MAX));
    return v;
  };
  for (int i = 0; i < clusters; ++i) {
    const Index3 c = centre(random);
    recipe.centres.push_back(c);
    for (int j = 0; j < voxels_per_cluster; ++j) recipe.voxels.push_back(near(c, radius));
  }
  std::uniform_int_distribution<int> which(0, clusters - 1);
  for (int k = 0; k < Depth; ++k)
    for (int j = 0; j < tiles_per_level; ++j)
      recipe.tiles.push_back({k, near(recipe.centres[which(random)], tile_radius[k])});
  return recipe;
}

/// A ray from near one centre towards near another (or the same), in T: the direction the
/// difference (sometimes snapped to small integers, through edges and corners), t in
/// [t0, t1] around [0, 1]; origins sometimes on the half-integer lattice.
template <class T>
Ray<T> aimed_ray(std::mt19937_64& random, const TreeRecipe& recipe, int spread) {
  std::uniform_int_distribution<std::size_t> which(0, recipe.centres.size() - 1);
  std::uniform_real_distribution<double> jitter(-spread, spread);
  std::uniform_int_distribution<int> pick(0, 3);
  const Index3& from = recipe.centres[which(random)];
  const Index3& to = recipe.centres[which(random)];
  Ray<T> ray;
  const bool lattice = pick(random) == 0;
  for (int a = 0; a < 3; ++a) {
    double o = from[a] + jitter(random);
    if (lattice) o = std::round(o * 2) / 2;
    const double target = to[a] + jitter(random);
    ray.origin[a] = static_cast<T>(o);
    ray.direction[a] = static_cast<T>(target - static_cast<double>(ray.origin[a]));
  }
  if (pick(random) == 0) {  // a lattice direction: small integers, zeros included
    std::uniform_int_distribution<int> small(-2, 2);
    for (int a = 0; a < 3; ++a) ray.direction[a] = static_cast<T>(small(random) * spread);
  }
  if (ray.direction[0] == 0 && ray.direction[1] == 0 && ray.direction[2] == 0) ray.direction[0] = 1;
  ray.t0 = pick(random) == 0 ? T(0) : static_cast<T>(std::uniform_real_distribution<double>(-0.25, 0.5)(random));
  ray.t1 = pick(random) == 0 ? ray.t0 : static_cast<T>(ray.t0 + std::uniform_real_distribution<double>(0, 1.5)(random));
  return ray;
}

}  // namespace celldda::testing
