// The tree stage: builds the built-in scenes in memory (celldda_scenes: the grids `celldda scene`
// writes with its default size and seed), each with a world transform of anisotropic voxel
// size (uniform where the kind needs it: check_options says which) and a translation that is
// not a power of two, and checks every grid (tree_stage_check.hpp).
#include <algorithm>
#include <array>
#include <chrono>
#include <exception>
#include <string>

#include <openvdb/openvdb.h>

#include "celldda_scenes/scenes.hpp"
#include "support/tree_answers.hpp"
#include "tree_stage.hpp"
#include "tree_stage_grids.hpp"

namespace celldda::gate {

namespace {

// The world transforms: voxel sizes and a translation that are not powers of two, so that
// (x - T) / s rounds and only an exact world traversal gets every time right.
constexpr std::array<double, 3> anisotropic_voxel{0.3, 0.45, 1.7};
constexpr std::array<double, 3> uniform_voxel{0.3, 0.3, 0.3};
constexpr std::array<double, 3> translation{0.3, -12.34, 5.7};

// The grid's map as OpenVDB holds it, read from its affine matrix (row vectors: x' = x m(a, a) +
// m(3, a) when the 3x3 part is diagonal), not through the adapters; false for another map.
// OpenVDB's Transform simplifies a linear map through that matrix (scale = (T + s) - T,
// rounded), so the voxel size it holds can be an ulp from the one asked for (1.7 becomes
// 1.7000000000000002 beside a translation of 5.7): the world rays' exact times follow the
// grid's own map.
bool held_map(const openvdb::math::Transform& transform, oracle::WorldMap& map) {
  const openvdb::math::Mat4d m = transform.baseMap()->getAffineMap()->getMat4();
  for (int row = 0; row < 3; ++row)
    for (int column = 0; column < 3; ++column)
      if (row != column && m(row, column) != 0) return false;
  for (int a = 0; a < 3; ++a) {
    map.scale[a] = m(a, a);
    map.translation[a] = m(3, a);
  }
  return true;
}

bool selected(const TreeStageOptions& o, scenes::SceneKind kind) {
  return o.kinds.empty() || std::find(o.kinds.begin(), o.kinds.end(), scenes::kind_name(kind)) != o.kinds.end();
}

// Checks one grid of a scene; a type the stage does not know is a set-up error.
void check_grid(const openvdb::GridBase& grid, const TreeGridJob& job, const TreeStageOptions& o,
                TreeStageResult& result) {
  if (const auto* f = dynamic_cast<const openvdb::FloatGrid*>(&grid)) check_tree_grid(*f, job, o, result);
  else if (const auto* d = dynamic_cast<const openvdb::points::PointDataGrid*>(&grid)) check_tree_grid(*d, job, o, result);
  else if (const auto* i = dynamic_cast<const openvdb::tools::PointIndexGrid*>(&grid)) check_tree_grid(*i, job, o, result);
  else result.setup_error = job.label + ": grid type " + grid.type() + " not checked by the tree stage";
}

}  // namespace

TreeStageResult run_tree_stage(const TreeStageOptions& o) {
  TreeStageResult result;
  result.built = true;
  const auto start = std::chrono::steady_clock::now();
  // The summary's query names are the comparisons' own (tree_answers.hpp), then the crossing.
  const std::vector<std::string>& names = tree_stage_queries();
  for (std::size_t q = 0; q < testing::all_queries.size(); ++q)
    if (names[q] != testing::query_name(testing::all_queries[q])) result.setup_error = "query names out of step";
  for (const std::string& name : o.kinds) {
    scenes::SceneKind kind;
    if (!scenes::parse_kind(name, kind)) result.setup_error = "no scene kind named '" + name + "'";
  }
  openvdb::initialize();
  for (std::size_t k = 0; k < scenes::all_kinds.size() && result.setup_error.empty(); ++k) {
    const scenes::SceneKind kind = scenes::all_kinds[k];
    if (!selected(o, kind)) continue;
    scenes::SceneOptions options;  // the kind's default size and seed
    options.voxel_size = anisotropic_voxel;
    options.translation = translation;
    if (!scenes::check_options(kind, options).empty()) options.voxel_size = uniform_voxel;
    openvdb::GridPtrVec grids;
    try {
      grids = scenes::make_scene(kind, options);
    } catch (const std::exception& e) {
      result.setup_error = std::string(scenes::kind_name(kind)) + ": " + e.what();
      break;
    }
    for (std::size_t g = 0; g < grids.size() && result.setup_error.empty(); ++g) {
      TreeGridJob job;
      job.kind = scenes::kind_name(kind);
      job.label = job.kind + "/" + grids[g]->getName();
      job.number = 4 * k + g;  // a scene has at most 4 grids
      job.asked = {options.translation, options.voxel_size};
      if (!held_map(grids[g]->transform(), job.map)) {
        result.setup_error = job.label + ": its map is not axis-aligned";
        break;
      }
      job.zero_crossing = kind == scenes::SceneKind::fog || kind == scenes::SceneKind::level_set_sphere;
      check_grid(*grids[g], job, o, result);
    }
  }
  result.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return result;
}

}  // namespace celldda::gate
