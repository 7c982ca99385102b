// Finds the first active voxel of a NanoVDB grid through the installed adapter; exits 0 when
// it is the hand-worked answer: node convention, o = (0.5, 0.5, 0.5), d = (1, 0, 0), voxel
// (2, 0, 0) the only active one, entered at t = 1.5.
#include <celldda_nanovdb/tree_view.hpp>
#include <nanovdb/util/GridBuilder.h>

#include <cstdio>

int main() {
  nanovdb::GridBuilder<float> builder(0.0f);
  builder.getAccessor().setValue(nanovdb::Coord(2, 0, 0), 1.0f);
  const auto handle = builder.getHandle<>();
  const auto view = celldda::nano::view_of(*handle.grid<float>());
  const celldda::Ray<double> ray{{0.5, 0.5, 0.5}, {1, 0, 0}, 0, 10};
  const auto first = celldda::tree::first_active(view, ray, celldda::Convention::node);
  const bool ok = first && first->ijk == celldda::Index3{2, 0, 0} && first->t_enter == 1.5;
  std::printf("%s\n", ok ? "ok" : "wrong");
  return ok ? 0 : 1;
}
