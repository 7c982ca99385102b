// The tree stage's per-grid check, one overload per grid type the scenes hold, each defined in
// its own translation unit (tree_stage_float.cpp, tree_stage_points.cpp) so that the heavy
// instantiations build in parallel. Carries OpenVDB: include only from the tree stage's files.
#pragma once

#include <cstddef>
#include <string>

#include <openvdb/openvdb.h>
#include <openvdb/points/PointDataGrid.h>
#include <openvdb/tools/PointIndexGrid.h>

#include "celldda_oracle/exact_range.hpp"
#include "tree_stage.hpp"

namespace celldda::gate {

/// One grid of a built-in scene, as the tree stage checks it.
struct TreeGridJob {
  std::string kind;          ///< the scene kind's name (celldda scene --kind)
  std::string label;         ///< "kind/grid name"
  std::size_t number = 0;    ///< fixed per kind and grid (not by --tree-kinds): part of its rays' seed
  oracle::WorldMap asked;    ///< the voxel size and translation the scene was built with
  oracle::WorldMap map;      ///< the grid's map as OpenVDB holds it: what the oracle takes
  bool zero_crossing = false;  ///< also compare first_zero_crossing (index space)
};

/// Checks every query on `options.rays` rays a space through `grid` and adds the rows, the
/// first differences and any set-up error to `result`.
void check_tree_grid(const openvdb::FloatGrid& grid, const TreeGridJob& job, const TreeStageOptions& options,
                     TreeStageResult& result);
void check_tree_grid(const openvdb::points::PointDataGrid& grid, const TreeGridJob& job,
                     const TreeStageOptions& options, TreeStageResult& result);
void check_tree_grid(const openvdb::tools::PointIndexGrid& grid, const TreeGridJob& job,
                     const TreeStageOptions& options, TreeStageResult& result);

}  // namespace celldda::gate
