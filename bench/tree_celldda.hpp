// celldda's hierarchical queries on a tree view, as the tree benchmarks run them: the public
// queries (tree_queries.hpp) timed, and, untimed, their answers and what a TreeDDA run of the
// same query examines: nodes are the blocks it visits above the voxels (NodeVisit: children it
// descends into, active tiles, inactive or absent blocks it passes over whole), voxels the
// voxel entries it steps inside leaves and expanded tiles, active or not.
#pragma once

#include <cstdint>

#include "celldda/tree/tree_dda.hpp"
#include "celldda/tree/tree_queries.hpp"
#include "consume.hpp"
#include "tree_implementations.hpp"

namespace celldda::bench {

/// Grids: `static constexpr const char* name`, `using View`, `static View view_of(const
/// TreeScene&)`.
template <class Grids, TreeQuery Q>
class CellddaTree {
 public:
  static constexpr const char* name = Grids::name;
  static constexpr TreeQuery query = Q;
  static constexpr bool double_times = false;

  explicit CellddaTree(const TreeScene& scene) : view_(Grids::view_of(scene)) {}

  std::uint64_t run(const Ray<float>& ray) {
    if constexpr (Q == TreeQuery::first) {
      const auto first = tree::first_active(view_, ray, Convention::node);
      benchmark::DoNotOptimize(first);
      return first.has_value();
    } else {
      std::uint64_t spans = 0;
      tree::for_each_span(view_, ray, Convention::node, [&](const tree::Span<float>& span) {
        benchmark::DoNotOptimize(span);
        ++spans;
        return true;
      });
      return spans > 0;
    }
  }

  TreeAnswer trace(const Ray<float>& ray) {
    TreeAnswer answer;
    if constexpr (Q == TreeQuery::first) {
      if (const auto first = tree::first_active(view_, ray, Convention::node)) {
        answer.found = true;
        answer.ijk = first->ijk;
        answer.t_enter = first->t_enter;
      }
    } else {
      tree::for_each_span(view_, ray, Convention::node, [&](const tree::Span<float>& span) {
        answer.spans.push_back({span.t_enter, span.t_exit});
        return true;
      });
    }
    // What the query examines: first_active walks with tiles expanded and stops at the first
    // active entry; for_each_span walks with tiles whole, to the end; both clip to the active
    // voxels' box.
    Counter counter;
    tree::TreeDDA<float, typename Grids::View> dda(
        view_, ray, Convention::node, Q == TreeQuery::first ? tree::Tiles::expanded : tree::Tiles::whole,
        tree::Clip::active_bounds);
    dda.run(counter);
    answer.nodes = counter.nodes;
    answer.voxels = counter.active_voxels + counter.gaps - counter.inactive_nodes;
    return answer;
  }

 private:
  // TreeDDA reports gap() after every inactive block's node() and for every inactive voxel,
  // so the inactive voxels are the gaps less the inactive blocks.
  struct Counter {
    std::uint64_t nodes = 0, inactive_nodes = 0, gaps = 0, active_voxels = 0;
    bool node(const tree::NodeVisit<float>& visit) {
      ++nodes;
      inactive_nodes += visit.state == tree::NodeState::inactive;
      return true;
    }
    bool active(const tree::ActiveEntry<float>& entry) {
      active_voxels += entry.level == 0;
      return Q != TreeQuery::first;
    }
    bool gap() {
      ++gaps;
      return true;
    }
  };

  typename Grids::View view_;
};

}  // namespace celldda::bench
