// libFuzzer target: the tree queries against the brute force. The input decodes to a small
// set-held tree and a few rays (tree_decoder.hpp); for each ray every query (active voxels
// with tiles expanded and whole, first active voxel, spans, nodes of every level, an early
// stop) through the library must equal tests/support/set_tree_reference.hpp's answers (the
// oracle's exact voxel list near each leaf and tile, filtered by the tree's sets), and an
// invalid ray must be rejected for the oracle's reason with nothing reported. A difference
// aborts after printing the tree, the ray in %a and the first difference.
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <optional>
#include <string>

#include "celldda/ray.hpp"
#include "celldda_oracle/oracle.hpp"
#include "support/set_tree.hpp"
#include "support/set_tree_reference.hpp"
#include "support/tree_answers.hpp"
#include "tree_decoder.hpp"

namespace {

using celldda::Convention;
using celldda::Index3;
using celldda::Ray;

// A level's node list is not derived past this many entries: the decoder's trees span at
// most 127 2^15 voxels per axis, a few thousand top-level blocks for a ray across them.
constexpr std::size_t node_cap = 20000;

celldda::testing::SetTree<3> build(const celldda::fuzz::TreeInput& input) {
  celldda::testing::SetTree<3> tree(input.log2);
  for (const Index3& v : input.voxels) tree.add_voxel(v);
  for (const auto& [k, v] : input.tiles) tree.add_tile(k, v);
  return tree;
}

template <class T>
[[noreturn]] void fail(const celldda::fuzz::TreeInput& input,
                       const celldda::testing::SetTree<3>& tree, const Ray<T>& ray,
                       const std::string& what) {
  std::fprintf(stderr, "tree: block log2 %u-%u-%u, --convention %s --precision %s\n",
               input.log2[0], input.log2[1], input.log2[2],
               input.convention == Convention::cell ? "cell" : "node",
               sizeof(T) == 4 ? "float" : "double");
  std::fprintf(stderr, "active voxels:");
  for (const Index3& v : input.voxels) std::fprintf(stderr, " (%d %d %d)", v[0], v[1], v[2]);
  std::fprintf(stderr, "\nactive tiles (level k: origin):");
  for (int k = 0; k < 3; ++k)
    for (const Index3& b : tree.tiles(k)) std::fprintf(stderr, " %d: (%d %d %d)", k, b[0], b[1], b[2]);
  std::fprintf(stderr, "\nray: %a %a %a %a %a %a %a %a\n%s\n", double(ray.origin[0]),
               double(ray.origin[1]), double(ray.origin[2]), double(ray.direction[0]),
               double(ray.direction[1]), double(ray.direction[2]), double(ray.t0),
               double(ray.t1), what.c_str());
  std::abort();
}

// Section 9's rejections are section 2's with t0 = -inf and t1 = +inf allowed (a t0 of +inf or
// a t1 of -inf is non-finite input, the first reason): the oracle's reason for the ray with
// those infinite ends moved to T's largest finite values, none when valid.
template <class T>
celldda::RayError rejection(const Ray<T>& ray) {
  constexpr T inf = std::numeric_limits<T>::infinity();
  if (ray.t0 == inf || ray.t1 == -inf) return celldda::RayError::non_finite;
  bool finite = true, moving = false;
  for (int a = 0; a < 3; ++a) {
    finite = finite && std::isfinite(ray.origin[a]) && std::isfinite(ray.direction[a]);
    moving = moving || ray.direction[a] != 0;
  }
  if (finite && moving && !std::isnan(ray.t0) && !std::isnan(ray.t1) && ray.t0 <= ray.t1)
    return celldda::RayError::none;
  constexpr T largest = std::numeric_limits<T>::max();
  Ray<T> clamped = ray;
  if (std::isinf(clamped.t0)) clamped.t0 = std::copysign(largest, clamped.t0);
  if (std::isinf(clamped.t1)) clamped.t1 = std::copysign(largest, clamped.t1);
  return celldda::oracle::trace(clamped, {Convention::cell, 0}, 1).error;
}

template <class T>
void check(const celldda::fuzz::TreeInput& input, const celldda::testing::SetTree<3>& tree,
           const Ray<T>& ray) {
  const auto got = celldda::testing::library_answers(tree, ray, input.convention);
  celldda::testing::TreeAnswers<T, 3> expected;
  expected.error = rejection(ray);
  if (expected.error == celldda::RayError::none)
    expected = celldda::testing::reference_answers(tree, ray, input.convention, node_cap);
  const std::string difference = celldda::testing::first_difference(got, expected);
  if (!difference.empty()) fail(input, tree, ray, difference);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  std::optional<celldda::testing::SetTree<3>> tree;
  celldda::fuzz::decode_tree(data, size, [&](const celldda::fuzz::TreeInput& input, const auto& ray) {
    if (!tree) tree = build(input);
    check(input, *tree, ray);
  });
  return 0;
}
