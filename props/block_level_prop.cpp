// A traversal at block level L is the voxel traversal with each voxel mapped to its block's
// origin and consecutive entries of the same block merged: c_L(t) = block(c_0(t)), so the
// runs of c_L are unions of consecutive runs of c_0, zero-length ones included.
#include <gtest/gtest.h>
#include <rapidcheck/gtest.h>

#include <cstdint>

#include "generators.hpp"
#include "oracle_list.hpp"
#include "require.hpp"

namespace celldda::props {
namespace {

// Long enough for every generated ray's voxel list: the merge needs it whole.
constexpr std::size_t voxel_cap = std::size_t{1} << 20;

// floor(v / 2^level) 2^level, in 64 bits: the block origin of voxel v.
std::int32_t block_origin(std::int32_t v, unsigned level) {
  const std::int64_t edge = std::int64_t{1} << level;
  const std::int64_t block = v >= 0 ? v / edge : -((-std::int64_t{v} - 1) / edge) - 1;
  return static_cast<std::int32_t>(block * edge);
}

template <class T>
List<T> merged_into_blocks(const List<T>& voxels, unsigned level) {
  List<T> blocks{voxels.error, voxels.truncated, {}};
  for (const Entry<T>& e : voxels.entries) {
    const Index3 origin{block_origin(e.ijk[0], level), block_origin(e.ijk[1], level),
                        block_origin(e.ijk[2], level)};
    if (!blocks.entries.empty() && blocks.entries.back().ijk == origin)
      blocks.entries.back().t_exit = e.t_exit;
    else
      blocks.entries.push_back({origin, e.t_enter, e.t_exit});
  }
  return blocks;
}

template <class T>
void block_list_is_merged_voxel_list() {
  const Ray<T> ray = *any_ray<T>();
  const Convention convention = *rc::gen::element(Convention::cell, Convention::node);
  const unsigned level = static_cast<unsigned>(
      *rc::gen::oneOf(rc::gen::element(1, 2, 3, 7, 12), rc::gen::inRange(1, 32)));
  const List<T> voxels = library_list(ray, Grid{convention, 0}, Mode::exact, voxel_cap);
  RC_PRE(!voxels.truncated);
  const Grid grid{convention, level};
  require_no_problem(grid, first_difference(library_list(ray, grid, Mode::exact, voxel_cap),
                                            merged_into_blocks(voxels, level)));
}

RC_GTEST_PROP(BlockLevel, Double, ()) { block_list_is_merged_voxel_list<double>(); }
RC_GTEST_PROP(BlockLevel, Float, ()) { block_list_is_merged_voxel_list<float>(); }

}  // namespace
}  // namespace celldda::props
