// celldda's hierarchical queries on the scenes' NanoVDB grids (celldda::nano's tree view).
#include "celldda_nanovdb/tree_view.hpp"
#include "tree_celldda.hpp"
#include "tree_scene_nanovdb.hpp"

namespace celldda::bench {
namespace {

struct NanoVdbGrids {
  static constexpr const char* name = "celldda-tree-nanovdb";
  using View = nano::TreeView<nanovdb::NanoTree<float>>;
  static View view_of(const TreeScene& scene) { return nano::view_of(*scene.nanovdb->grid); }
};

}  // namespace

std::vector<TreeImplementation> celldda_tree_nanovdb() {
  return {tree_implementation_of<CellddaTree<NanoVdbGrids, TreeQuery::first>>(),
          tree_implementation_of<CellddaTree<NanoVdbGrids, TreeQuery::spans>>()};
}

}  // namespace celldda::bench
