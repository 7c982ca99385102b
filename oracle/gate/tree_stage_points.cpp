// The tree stage's check of the point scenes' grids (PointDataGrid, PointIndexGrid): their own
// translation unit, built beside tree_stage_float.cpp.
#include "tree_stage_check.hpp"

namespace celldda::gate {

void check_tree_grid(const openvdb::points::PointDataGrid& grid, const TreeGridJob& job,
                     const TreeStageOptions& options, TreeStageResult& result) {
  tree_check::check_any_grid(grid, job, options, result);
}

void check_tree_grid(const openvdb::tools::PointIndexGrid& grid, const TreeGridJob& job,
                     const TreeStageOptions& options, TreeStageResult& result) {
  tree_check::check_any_grid(grid, job, options, result);
}

}  // namespace celldda::gate
