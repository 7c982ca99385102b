// Test support: the brute-force answers to every tree query for a tree held in sets
// (set_tree.hpp), from the oracle's own exact traversal and the sets' own membership, never
// from the library's stepping or tree walking. The ray is traced by the oracle only inside
// each leaf and active tile (oracle/include/celldda_oracle/box_range.hpp: clipped in exact
// rationals), each voxel kept when the sets say it is active; the whole tiles, first active
// voxel and spans are derived from that list; the nodes of level k are the oracle's list at
// level k's block size inside the tree's bounds (k = 0) or inside each child of level k - 1,
// with the state the sets give. Exact times are rounded once to T (contract section 4).
#pragma once

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <vector>

#include <CGAL/Exact_rational.h>

#include "celldda/ray.hpp"
#include "celldda/tree/tree_view.hpp"
#include "celldda_oracle/box_range.hpp"
#include "celldda_oracle/exact_range.hpp"
#include "celldda_oracle/rounding.hpp"
#include "support/set_tree.hpp"
#include "support/tree_answers.hpp"

namespace celldda::testing {

namespace detail {

template <class T>
T round_exact(const CGAL::Exact_rational& t) {
  if constexpr (sizeof(T) == 4)
    return oracle::round_to_float(t);
  else
    return oracle::round_to_double(t);
}

// The origin of the block of edge 2^log2 holding index i: floor division in int64.
inline std::int32_t origin_of(std::int32_t i, unsigned log2) {
  const std::int64_t edge = std::int64_t{1} << log2, v = i;
  const std::int64_t q = v >= 0 ? v / edge : -((-v - 1) / edge) - 1;
  return static_cast<std::int32_t>(q * edge);
}

inline oracle::VoxelBox block_box(const Index3& origin, unsigned log2) {
  oracle::VoxelBox box{origin, origin};
  for (int a = 0; a < 3; ++a)
    box.hi[a] = static_cast<std::int32_t>(origin[a] + ((std::int64_t{1} << log2) - 1));
  return box;
}

inline bool by_time(const oracle::ExactEntry& a, const oracle::ExactEntry& b) {
  return a.t_enter != b.t_enter ? a.t_enter < b.t_enter : a.t_exit < b.t_exit;
}

}  // namespace detail

/// The reference answers for `ray` (valid, but t0 and t1 may be infinite: an infinite end
/// counts as T's lowest or largest finite value, as section 9 says) through `tree`. A level's node list
/// longer than `node_cap` entries is not derived (`nodes_known` false).
template <class T, int Depth>
TreeAnswers<T, Depth> reference_answers(const SetTree<Depth>& tree, const Ray<T>& ray,
                                        Convention convention, std::size_t node_cap) {
  using Rational = CGAL::Exact_rational;
  using detail::round_exact;
  constexpr T largest = std::numeric_limits<T>::max();
  const oracle::Line line{ray.origin[0],    ray.origin[1],    ray.origin[2],
                          ray.direction[0], ray.direction[1], ray.direction[2]};
  const Rational t0 = std::clamp<double>(ray.t0, -largest, largest),
                 t1 = std::clamp<double>(ray.t1, -largest, largest);
  constexpr std::size_t no_cap = std::numeric_limits<std::size_t>::max();
  TreeAnswers<T, Depth> answers;

  // Active voxels: inside each leaf and each active tile, kept where the sets say active.
  std::vector<oracle::ExactEntry> active;
  const auto keep = [&](const Index3& origin, unsigned log2) {
    for (oracle::ExactEntry& e : oracle::trace_in_box(line, convention, 0, t0, t1,
                                                      detail::block_box(origin, log2), no_cap))
      if (tree.is_active(e.ijk)) active.push_back(std::move(e));
  };
  for (const Index3& leaf : tree.children(Depth - 1)) keep(leaf, tree.block_log2(Depth - 1));
  for (int k = 0; k < Depth; ++k)
    for (const Index3& tile : tree.tiles(k)) keep(tile, tree.block_log2(k));
  std::sort(active.begin(), active.end(), detail::by_time);
  for (const oracle::ExactEntry& e : active)
    answers.active.push_back({e.ijk, round_exact<T>(e.t_enter), round_exact<T>(e.t_exit), 0});
  if (!answers.active.empty()) answers.first = answers.active.front();
  answers.calls_before_stop = answers.active.empty() ? 0 : 1;
  answers.stopped = !answers.active.empty();

  // Whole tiles: consecutive voxels of one tile (its block a tile of the sets at level k) as
  // one entry. A line leaves a box once, so a tile's voxels are consecutive in the flat list.
  bool last_in_tile = false;
  for (std::size_t i = 0; i < active.size(); ++i) {
    const Index3& v = active[i].ijk;
    int tile_k = -1;
    Index3 origin{};
    for (int k = 0; k < Depth && tile_k < 0; ++k) {
      for (int a = 0; a < 3; ++a) origin[a] = detail::origin_of(v[a], tree.block_log2(k));
      if (tree.tiles(k).count(origin)) tile_k = k;
    }
    const tree::ActiveEntry<T>& voxel = answers.active[i];
    if (tile_k < 0) {
      answers.whole.push_back(voxel);
      last_in_tile = false;
      continue;
    }
    const unsigned level = tree.block_log2(tile_k);
    if (last_in_tile && answers.whole.back().ijk == origin && answers.whole.back().level == level)
      answers.whole.back().t_exit = voxel.t_exit;
    else
      answers.whole.push_back({origin, voxel.t_enter, voxel.t_exit, level});
    last_in_tile = true;
  }

  // Spans: consecutive active entries A, B are one span when B enters where A exits and
  // nothing comes between, that is, c at that instant is A's voxel or B's (otherwise a
  // zero-length entry of an inactive voxel lies between them).
  for (std::size_t i = 0; i < active.size(); ++i) {
    const oracle::ExactEntry& e = active[i];
    if (i > 0 && active[i - 1].t_exit == e.t_enter) {
      const Index3 between = oracle::cell_at(line, {convention, 0}, e.t_enter);
      if (between == active[i - 1].ijk || between == e.ijk) {
        answers.spans.back().t_exit = round_exact<T>(e.t_exit);
        continue;
      }
    }
    answers.spans.push_back({round_exact<T>(e.t_enter), round_exact<T>(e.t_exit)});
  }

  // Nodes: level 0 inside the box of the top-level children and tiles, level k inside every
  // child of level k - 1.
  std::array<std::vector<oracle::ExactEntry>, Depth> levels;
  const auto add_nodes = [&](int k, const oracle::VoxelBox& box) {
    bool cut = false;
    for (oracle::ExactEntry& e :
         oracle::trace_in_box(line, convention, tree.block_log2(k), t0, t1, box, node_cap, &cut))
      levels[k].push_back(std::move(e));
    answers.nodes_known = answers.nodes_known && !cut && levels[k].size() <= node_cap;
  };
  bool any = false;
  oracle::VoxelBox bounds;
  for (const auto* blocks : {&tree.children(0), &tree.tiles(0)})
    for (const Index3& b : *blocks) {
      const oracle::VoxelBox box = detail::block_box(b, tree.block_log2(0));
      for (int a = 0; a < 3; ++a) {
        bounds.lo[a] = any ? std::min(bounds.lo[a], box.lo[a]) : box.lo[a];
        bounds.hi[a] = any ? std::max(bounds.hi[a], box.hi[a]) : box.hi[a];
      }
      any = true;
    }
  if (any) add_nodes(0, bounds);
  for (int k = 1; k < Depth && answers.nodes_known; ++k)
    for (const Index3& parent : tree.children(k - 1))
      if (answers.nodes_known) add_nodes(k, detail::block_box(parent, tree.block_log2(k - 1)));
  if (!answers.nodes_known) return answers;
  for (int k = 0; k < Depth; ++k) {
    std::sort(levels[k].begin(), levels[k].end(), detail::by_time);
    for (const oracle::ExactEntry& e : levels[k])
      answers.nodes[k].push_back({e.ijk, round_exact<T>(e.t_enter), round_exact<T>(e.t_exit),
                                  tree.block_log2(k), tree.state(k, e.ijk)});
  }
  return answers;
}

}  // namespace celldda::testing
