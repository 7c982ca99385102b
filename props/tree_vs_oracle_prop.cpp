// Every tree query (celldda/tree/tree_queries.hpp) equals the brute force of
// tests/support/set_tree_reference.hpp: the oracle's own exact voxel list near each leaf and
// active tile, filtered by the tree's sets (contract section 9): active voxels with tiles
// expanded and whole, the first active voxel, the spans, the nodes of every level and an early
// stop; on small random set-held trees (tree_generators.hpp) and rays aimed at their
// boundaries, both conventions, float and double.
#include <gtest/gtest.h>
#include <rapidcheck/gtest.h>

#include <cmath>
#include <string>

#include "show.hpp"
#include "support/set_tree_reference.hpp"
#include "support/tree_answers.hpp"
#include "tree_generators.hpp"

namespace celldda::props {
namespace {

// A level's node list is not derived past this many entries (a ray that crosses a tree
// spread over 2^10 top blocks meets a few thousand; the cap only bounds the rare longer ones).
constexpr std::size_t node_cap = 20000;

template <class T>
void tree_queries_match_reference() {
  const TreeCase tree_case = *small_tree();
  const Convention convention = *rc::gen::element(Convention::cell, Convention::node);
  const Ray<T> ray = *tree_ray<T>(tree_case, convention);
  const testing::SetTree<3> tree = build(tree_case);
  const auto expected = testing::reference_answers(tree, ray, convention, node_cap);
  const auto got = testing::library_answers(tree, ray, convention);
  bool tile = false, zero_length = false;
  for (const auto& e : expected.whole) tile = tile || e.level > 0;
  for (const auto& e : expected.active) zero_length = zero_length || e.t_enter == e.t_exit;
  RC_CLASSIFY(expected.active.empty(), "meets no active voxel");
  RC_CLASSIFY(tile, "meets an active tile");
  RC_CLASSIFY(zero_length, "with a zero-length active entry");
  RC_CLASSIFY(std::isinf(ray.t0) || std::isinf(ray.t1), "semi-infinite");
  RC_CLASSIFY(!expected.nodes_known, "nodes not compared");
  const std::string difference = testing::first_difference(got, expected);
  if (!difference.empty())
    RC_FAIL(std::string(convention == Convention::cell ? "--convention cell: " : "--convention node: ") +
            difference);
}

RC_GTEST_PROP(TreeVsOracle, Double, ()) { tree_queries_match_reference<double>(); }
RC_GTEST_PROP(TreeVsOracle, Float, ()) { tree_queries_match_reference<float>(); }

}  // namespace
}  // namespace celldda::props
