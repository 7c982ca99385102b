// The tree benchmarks' scenes and rays (tree_scenes.hpp). Each scene kind of celldda_scenes is
// built at its default size from the seed; its first grid becomes the float grid every
// implementation traces: the scene's own FloatGrid (fog, near-empty, level-set-sphere), or, for
// the point grids, a FloatGrid with their topology (NanoVDB's firstActive and OpenVDB's
// VolumeRayIntersector want one grid type for all; only the active states matter here).
//
// Rays (index space, float, t0 = 0): three in four aim at a uniform point of a uniformly
// chosen active value's box (a voxel or a tile), the others at a uniform point of the active
// bounding box grown by 8 voxels (most of which miss a sparse scene); each comes from a
// uniform direction at a distance larger than the box's diagonal, so it starts outside the
// tree, and runs twice that far, through and out of the whole scene.
#include "tree_scenes.hpp"

#include <array>
#include <cmath>
#include <stdexcept>

#include <nanovdb/util/OpenToNanoVDB.h>
#include <openvdb/openvdb.h>

#include "celldda_scenes/scenes.hpp"
#include "random.hpp"
#include "tree_scene_nanovdb.hpp"
#include "tree_scene_openvdb.hpp"

namespace celldda::bench {
namespace {

// The float grid every implementation traces (see the top of this file).
openvdb::FloatGrid::Ptr float_grid_of(const openvdb::GridBase::Ptr& grid, std::string& what) {
  if (auto floats = openvdb::gridPtrCast<openvdb::FloatGrid>(grid)) {
    what = "its FloatGrid '" + grid->getName() + "'";
    return floats;
  }
  openvdb::FloatGrid::Ptr topology;
  if (auto points = openvdb::gridPtrCast<openvdb::points::PointDataGrid>(grid)) {
    topology = openvdb::FloatGrid::create(
        std::make_shared<openvdb::FloatTree>(points->tree(), 0.0f, 1.0f, openvdb::TopologyCopy()));
  } else if (auto index = openvdb::gridPtrCast<openvdb::tools::PointIndexGrid>(grid)) {
    topology = openvdb::FloatGrid::create(
        std::make_shared<openvdb::FloatTree>(index->tree(), 0.0f, 1.0f, openvdb::TopologyCopy()));
  } else {
    throw std::logic_error("tree benchmarks: a scene grid of an unexpected type: " + grid->type());
  }
  what = "the topology of its " + grid->type() + " '" + grid->getName() + "' as a FloatGrid";
  return topology;
}

std::array<double, 3> unit_direction(Random& random) {
  for (;;) {
    const std::array<double, 3> d{random.uniform(-1, 1), random.uniform(-1, 1), random.uniform(-1, 1)};
    const double norm = std::sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
    if (norm <= 1 && norm > 1e-2) return {d[0] / norm, d[1] / norm, d[2] / norm};
  }
}

std::vector<Ray<float>> aimed_rays(const openvdb::FloatTree& tree, std::size_t count, Random& random) {
  std::vector<openvdb::CoordBBox> targets;
  for (auto value = tree.cbeginValueOn(); value; ++value) targets.push_back(value.getBoundingBox());
  openvdb::CoordBBox box;
  tree.evalActiveVoxelBoundingBox(box);
  const openvdb::Vec3d lo = box.min().asVec3d() - openvdb::Vec3d(8), hi = box.max().asVec3d() + openvdb::Vec3d(9);
  const double distance = (hi - lo).length() + 16;
  std::vector<Ray<float>> rays;
  rays.reserve(count);
  for (std::size_t i = 0; i < count; ++i) {
    std::array<double, 3> target{};
    if (random.chance(0.75)) {
      const openvdb::CoordBBox& b = targets[static_cast<std::size_t>(random.integer(0, static_cast<int>(targets.size()) - 1))];
      for (int a = 0; a < 3; ++a) target[a] = random.uniform(b.min()[a], b.max()[a] + 1.0);
    } else {
      for (int a = 0; a < 3; ++a) target[a] = random.uniform(lo[a], hi[a]);
    }
    const std::array<double, 3> d = unit_direction(random);
    Ray<float> ray;
    for (int a = 0; a < 3; ++a) {
      ray.origin[a] = static_cast<float>(target[a] - distance * d[a]);
      ray.direction[a] = static_cast<float>(d[a]);
    }
    ray.t0 = 0;
    ray.t1 = static_cast<float>(2 * distance);
    rays.push_back(ray);
  }
  return rays;
}

}  // namespace

std::size_t tree_ray_count(const std::string& scene, bool quick) {
  if (scene == "near-empty") return quick ? 16 : 64;
  return quick ? 64 : 512;
}

std::vector<TreeScene> make_tree_scenes(std::uint64_t seed, bool quick) {
  openvdb::initialize();
  std::vector<TreeScene> scenes;
  std::uint64_t stream = 0;
  for (scenes::SceneKind kind : scenes::all_kinds) {
    scenes::SceneOptions options;
    options.seed = seed;
    TreeScene scene;
    scene.name = scenes::kind_name(kind);
    auto openvdb_scene = std::make_shared<OpenVdbScene>();
    openvdb_scene->grid = float_grid_of(scenes::make_scene(kind, options).front(), scene.grid);
    auto nanovdb_scene = std::make_shared<NanoVdbScene>();
    nanovdb_scene->handle = nanovdb::openToNanoVDB<nanovdb::HostBuffer, openvdb::FloatTree, float>(
        *openvdb_scene->grid, nanovdb::StatsMode::BBox);
    nanovdb_scene->grid = nanovdb_scene->handle.grid<float>();
    if (nanovdb_scene->grid == nullptr) throw std::logic_error("tree benchmarks: openToNanoVDB made no float grid");
    // Each scene's rays from their own stream of the seed, so that a scene's rays do not
    // depend on which scenes come before it.
    Random random(seed ^ (0x9e3779b97f4a7c15u * ++stream));
    scene.rays = aimed_rays(openvdb_scene->grid->tree(), tree_ray_count(scene.name, quick), random);
    openvdb::CoordBBox box;
    openvdb_scene->grid->tree().evalActiveVoxelBoundingBox(box);
    scene.active_lo = {box.min()[0], box.min()[1], box.min()[2]};
    scene.active_hi = {box.max()[0], box.max()[1], box.max()[2]};
    scene.openvdb = std::move(openvdb_scene);
    scene.nanovdb = std::move(nanovdb_scene);
    scenes.push_back(std::move(scene));
  }
  return scenes;
}

}  // namespace celldda::bench
