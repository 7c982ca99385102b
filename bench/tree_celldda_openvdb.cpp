// celldda's hierarchical queries on the scenes' OpenVDB grids (celldda::vdb's tree view).
#include "celldda_openvdb/tree_view.hpp"
#include "tree_celldda.hpp"
#include "tree_scene_openvdb.hpp"

namespace celldda::bench {
namespace {

struct OpenVdbGrids {
  static constexpr const char* name = "celldda-tree-openvdb";
  using View = vdb::TreeView<openvdb::FloatTree>;
  static View view_of(const TreeScene& scene) { return vdb::view_of(*scene.openvdb->grid); }
};

}  // namespace

std::vector<TreeImplementation> celldda_tree_openvdb() {
  return {tree_implementation_of<CellddaTree<OpenVdbGrids, TreeQuery::first>>(),
          tree_implementation_of<CellddaTree<OpenVdbGrids, TreeQuery::spans>>()};
}

}  // namespace celldda::bench
