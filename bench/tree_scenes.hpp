// The tree benchmarks' scenes: celldda_scenes' generated scenes (tools/scenes), built in memory
// from a seed, each as one float grid (OpenVDB, and its NanoVDB copy) and a seeded set of
// index-space float rays, the same for every implementation. This header includes neither
// library: the grids are behind tree_scene_openvdb.hpp and tree_scene_nanovdb.hpp, so that
// each translation unit includes only the library it runs.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "celldda/ray.hpp"

namespace celldda::bench {

struct OpenVdbScene;  // tree_scene_openvdb.hpp
struct NanoVdbScene;  // tree_scene_nanovdb.hpp

/// One scene: its grid in both libraries and its rays.
struct TreeScene {
  std::string name;           ///< celldda_scenes' kind name: fog, near-empty, ...
  std::string grid;           ///< what the float grid is (the scene's grid, or its topology)
  std::vector<Ray<float>> rays;
  /// The inclusive box of the active voxels, tiles included (OpenVDB's
  /// evalActiveVoxelBoundingBox; NanoVDB's bounding box may leave tiles out).
  Index3 active_lo{}, active_hi{};
  std::shared_ptr<const OpenVdbScene> openvdb;
  std::shared_ptr<const NanoVdbScene> nanovdb;
};

/// How many rays a scene gets: the near-empty scene fewer, since the flat traversal crosses
/// millions of voxels a ray there.
std::size_t tree_ray_count(const std::string& scene, bool quick);

/// Every scene kind of celldda_scenes at its default size, scene seed `seed`, unit voxels;
/// rays drawn from `seed` too (tree_scenes.cpp says how).
std::vector<TreeScene> make_tree_scenes(std::uint64_t seed, bool quick);

}  // namespace celldda::bench
