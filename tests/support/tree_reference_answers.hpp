// Test support: the oracle's brute force for an OpenVDB tree (oracle/trees' TreeReference: the
// oracle's own exact voxel list near each leaf and active tile, filtered by OpenVDB's isValueOn)
// as a TreeAnswers (tree_answers.hpp), so that any view's answers compare with it query by
// query through query_difference. The whole tiles come from OpenVDB's getValueDepth, never from
// the library. Include only where OpenVDB and the oracle are linked.
#pragma once

#include <algorithm>
#include <array>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <vector>

#include <openvdb/openvdb.h>

#include "celldda/ray.hpp"
#include "celldda/validate.hpp"
#include "celldda_oracle_trees/tree_reference.hpp"
#include "support/tree_answers.hpp"

namespace celldda::testing {

/// The tree reference for `ray`: index space, or world space through `map`. An infinite t0 or
/// t1 counts as T's lowest or largest finite value, as the library takes it (contract section 9).
template <class TreeT, class T>
oracle::trees::TreeReference<TreeT> tree_reference(const TreeT& tree, const Ray<T>& ray,
                                                   Convention convention,
                                                   const oracle::WorldMap& map = oracle::WorldMap{}) {
  constexpr T largest = std::numeric_limits<T>::max();
  return oracle::trees::TreeReference<TreeT>(
      tree,
      {ray.origin[0], ray.origin[1], ray.origin[2], ray.direction[0], ray.direction[1], ray.direction[2]},
      std::clamp<double>(ray.t0, -largest, largest), std::clamp<double>(ray.t1, -largest, largest), convention,
      map);
}

/// Every query's reference answer for `ray` through `tree`, from `reference` (made by
/// tree_reference for that ray) and its `active` list (reference.active_voxels()). A level's
/// node list longer than `node_cap` entries is not derived (nodes_known false).
template <class T, class TreeT>
TreeAnswers<T, static_cast<int>(TreeT::RootNodeType::LEVEL)> reference_answers(
    const TreeT& tree, const oracle::trees::TreeReference<TreeT>& reference,
    const std::vector<oracle::ExactEntry>& active, std::size_t node_cap) {
  using oracle::trees::rounded;
  using Reference = oracle::trees::TreeReference<TreeT>;
  constexpr int depth = static_cast<int>(TreeT::RootNodeType::LEVEL);
  TreeAnswers<T, depth> answers;
  for (const oracle::ExactEntry& e : active)
    answers.active.push_back({e.ijk, rounded<T>(e.t_enter), rounded<T>(e.t_exit), 0});
  if (!answers.active.empty()) answers.first = answers.active.front();
  answers.calls_before_stop = answers.active.empty() ? 0 : 1;
  answers.stopped = !answers.active.empty();

  // Tiles whole: consecutive voxels of one tile (a voxel whose value OpenVDB holds above the
  // leaves, at depth k, is in a tile of level k) joined into one entry. A line leaves a box
  // once, so a tile's voxels are consecutive in the list.
  bool last_in_tile = false;
  for (std::size_t i = 0; i < active.size(); ++i) {
    const Index3& v = active[i].ijk;
    const tree::ActiveEntry<T>& voxel = answers.active[i];
    const int value_depth = tree.getValueDepth(::openvdb::Coord(v[0], v[1], v[2]));
    if (value_depth >= depth) {
      answers.whole.push_back(voxel);
      last_in_tile = false;
      continue;
    }
    const unsigned level = Reference::block_log2(value_depth);
    Index3 origin{};
    for (int a = 0; a < 3; ++a)
      origin[a] = static_cast<std::int32_t>(block_of(v[a], level) * (std::int64_t{1} << level));
    if (last_in_tile && answers.whole.back().ijk == origin && answers.whole.back().level == level)
      answers.whole.back().t_exit = voxel.t_exit;
    else
      answers.whole.push_back({origin, voxel.t_enter, voxel.t_exit, level});
    last_in_tile = true;
  }

  for (const oracle::trees::ExactSpan& s : reference.spans(active))
    answers.spans.push_back({rounded<T>(s.t_enter), rounded<T>(s.t_exit)});

  std::array<std::vector<oracle::trees::ExactNode>, depth> levels;
  answers.nodes_known = reference.nodes(levels, node_cap);
  if (!answers.nodes_known) return answers;
  for (int k = 0; k < depth; ++k)
    for (const oracle::trees::ExactNode& n : levels[k])
      answers.nodes[k].push_back({n.entry.ijk, rounded<T>(n.entry.t_enter), rounded<T>(n.entry.t_exit), n.level,
                                  static_cast<tree::NodeState>(n.state)});
  return answers;
}

/// reference_answers for `ray` through `tree`: index space, or world space through `map`.
template <class T, class TreeT>
TreeAnswers<T, static_cast<int>(TreeT::RootNodeType::LEVEL)> reference_answers(
    const TreeT& tree, const Ray<T>& ray, Convention convention, std::size_t node_cap,
    const oracle::WorldMap& map = oracle::WorldMap{}) {
  const auto reference = tree_reference(tree, ray, convention, map);
  return reference_answers<T>(tree, reference, reference.active_voxels(), node_cap);
}

}  // namespace celldda::testing
