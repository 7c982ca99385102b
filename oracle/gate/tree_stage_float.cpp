// The tree stage's check of FloatGrid scenes (fog, near-empty, level-set sphere), with the zero
// crossing: its own translation unit, the heaviest instantiation.
#include "tree_stage_check.hpp"

namespace celldda::gate {

void check_tree_grid(const openvdb::FloatGrid& grid, const TreeGridJob& job, const TreeStageOptions& options,
                     TreeStageResult& result) {
  tree_check::check_any_grid(grid, job, options, result);
}

}  // namespace celldda::gate
