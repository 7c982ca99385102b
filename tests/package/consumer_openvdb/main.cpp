// Finds the first active voxel of an OpenVDB grid through the installed adapter; exits 0 when
// it is the hand-worked answer: node convention, o = (0.5, 0.5, 0.5), d = (1, 0, 0), voxel
// (2, 0, 0) the only active one, entered at t = 1.5.
#include <celldda_openvdb/tree_view.hpp>

#include <cstdio>

int main() {
  openvdb::initialize();
  openvdb::FloatGrid grid;
  grid.tree().setValueOn(openvdb::Coord(2, 0, 0), 1.0f);
  const auto view = celldda::vdb::view_of(grid);
  const celldda::Ray<double> ray{{0.5, 0.5, 0.5}, {1, 0, 0}, 0, 10};
  const auto first = celldda::tree::first_active(view, ray, celldda::Convention::node);
  const bool ok = first && first->ijk == celldda::Index3{2, 0, 0} && first->t_enter == 1.5;
  std::printf("%s\n", ok ? "ok" : "wrong");
  return ok ? 0 : 1;
}
