// The brute-force reference for tree queries: the oracle's own exact level-0 traversal of the
// ray, filtered by the grid's isValueOn read through OpenVDB, and the spans, first active
// voxel and visited nodes derived from that list. It shares nothing with the library's
// stepping or tree walking: the ray is looked at only near each leaf and active tile (their
// boxes from OpenVDB's own iterators, each clipped in exact rationals, traced by the oracle
// over that exact range), so that far-apart nodes cost their own size, not the space between.
//
// Times are exact rationals; rounded() gives them in the ray's precision.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <vector>

#include <CGAL/Exact_rational.h>
#include <openvdb/openvdb.h>

#include "celldda/ray.hpp"
#include "celldda_oracle/box_range.hpp"
#include "celldda_oracle/exact_range.hpp"
#include "celldda_oracle/oracle.hpp"
#include "celldda_oracle/rounding.hpp"

namespace celldda::oracle::trees {

using Rational = CGAL::Exact_rational;

/// A maximal run of consecutive active entries of the flat list: its exact ends.
struct ExactSpan {
  Rational t_enter;
  Rational t_exit;
};

/// A block of one tree level on the flat list at that level, where a tree walk reaches it:
/// its origin, exact times and what OpenVDB holds there.
struct ExactNode {
  ExactEntry entry;
  unsigned level;     ///< log2 of the block's edge in voxels
  int state;          ///< 0 inactive, 1 active tile, 2 child (tree::NodeState's order)
};

/// The reference zero crossing (contract section 9) of one ray, values read through OpenVDB.
template <class Value>
struct ExactCrossing {
  bool started = false;  ///< the ray meets the tree's bounds
  ExactEntry start;      ///< the first entry of the clipped list (its t_enter: where it starts)
  Value start_value{};   ///< v0, active or not
  bool found = false;    ///< an active entry with the sign opposite to v0's
  ExactEntry crossing;
  Value value{};
  bool has_before = false;  ///< the last active entry before it with v0's sign
  ExactEntry before;
  Value before_value{};
};

/// The reference answers for one ray (a line and [t0, t1], both finite) through one tree, in
/// index space or, given a WorldMap, in world space (the line then in world coordinates, the
/// oracle's exact index-space line (o - T) / s + t d / s traced).
template <class TreeT>
class TreeReference {
  using RootT = typename TreeT::RootNodeType;
  static constexpr int depth = static_cast<int>(RootT::LEVEL);

 public:
  TreeReference(const TreeT& tree, const Line& line, double t0, double t1, Convention convention,
                const WorldMap& map = WorldMap{})
      : tree_(tree), line_(line), map_(map), t0_(t0), t1_(t1), convention_(convention) {
    for (int a = 0; a < 3; ++a) {
      origin_[a] = (Rational(line[a]) - Rational(map.translation[a])) / Rational(map.scale[a]);
      direction_[a] = Rational(line[3 + a]) / Rational(map.scale[a]);
    }
    // A box around the segment's index-space points, for a quick "cannot meet" test before the
    // exact clip: each end is exact, and its conversion to double is within 2^-52 of it
    // relative, so a margin of 2^-50 of it plus one voxel holds every exact point.
    for (int a = 0; a < 3; ++a) {
      double ends[2];
      double margin = 1;
      for (int i = 0; i < 2; ++i) {
        const Rational& t = i == 0 ? t0_ : t1_;
        ends[i] = CGAL::to_double(Rational(origin_[a] + t * direction_[a]));
        margin += std::fabs(ends[i]) * 0x1p-50;
      }
      reach_lo_[a] = std::min(ends[0], ends[1]) - margin;
      reach_hi_[a] = std::max(ends[0], ends[1]) + margin;
    }
  }

  /// Every active voxel the ray passes, in order, with its exact times.
  std::vector<ExactEntry> active_voxels() const {
    std::vector<ExactEntry> list;
    const auto keep = [&](const ::openvdb::CoordBBox& box) {
      for (ExactEntry& e : trace_box(box, 0, no_cap)) {
        if (tree_.isValueOn(::openvdb::Coord(e.ijk[0], e.ijk[1], e.ijk[2]))) list.push_back(std::move(e));
      }
    };
    for (auto leaf = tree_.cbeginLeaf(); leaf; ++leaf) keep(leaf->getNodeBoundingBox());
    auto tile = tree_.cbeginValueOn();
    tile.setMaxDepth(tile.getLeafDepth() - 1);  // tiles only, at every level
    for (; tile; ++tile) keep(tile.getBoundingBox());
    std::sort(list.begin(), list.end(), [](const ExactEntry& a, const ExactEntry& b) {
      return a.t_enter != b.t_enter ? a.t_enter < b.t_enter : a.t_exit < b.t_exit;
    });
    return list;
  }

  /// The spans of a list from active_voxels(): consecutive active entries A, B are one span
  /// when B enters where A exits and nothing comes between, that is, c at that instant is A's
  /// voxel or B's (otherwise a zero-length entry of an inactive voxel lies between them).
  std::vector<ExactSpan> spans(const std::vector<ExactEntry>& active) const {
    std::vector<ExactSpan> list;
    for (std::size_t i = 0; i < active.size(); ++i) {
      const ExactEntry& e = active[i];
      if (i > 0 && list.back().t_exit == e.t_enter) {
        const Index3 between = cell_at(line_, map_, {convention_, 0}, e.t_enter);
        if (between == active[i - 1].ijk || between == e.ijk) {
          list.back().t_exit = e.t_exit;
          continue;
        }
      }
      list.push_back({e.t_enter, e.t_exit});
    }
    return list;
  }

  /// The zero crossing, from a list from active_voxels(): v0 at the first entry of the ray
  /// clipped to the box of the root's children and active tiles (OpenVDB's getValue, active or
  /// not), then the first active entry whose value is > 0 where v0 < 0 or < 0 where v0 > 0
  /// (none for v0 = +-0 or NaN), and the last one before it with v0's strict sign.
  template <class Value = typename TreeT::ValueType>
  ExactCrossing<Value> zero_crossing(const std::vector<ExactEntry>& active) const {
    ExactCrossing<Value> result;
    const auto bounds = root_bounds();
    if (!bounds) return result;
    std::vector<ExactEntry> head = trace_box(*bounds, 0, 2);
    if (head.empty()) return result;
    result.started = true;
    result.start = head.front();
    const auto value = [&](const Index3& ijk) { return tree_.getValue(::openvdb::Coord(ijk[0], ijk[1], ijk[2])); };
    result.start_value = value(result.start.ijk);
    const Value v0 = result.start_value;
    if (!(v0 > 0 || v0 < 0)) return result;
    for (const ExactEntry& e : active) {
      const Value v = value(e.ijk);
      if ((v0 > 0 && v < 0) || (v0 < 0 && v > 0)) {
        result.found = true;
        result.crossing = e;
        result.value = v;
        return result;
      }
      if ((v0 > 0 && v > 0) || (v0 < 0 && v < 0)) {
        result.has_before = true;
        result.before = e;
        result.before_value = v;
      }
    }
    return result;
  }

  /// The blocks a walk examines at each level k (0: the root's children), each level's list in
  /// order: the flat list at that level's block size inside the root's bounds (k = 0) or inside
  /// each child node of level k - 1. False when some region's list was cut at `cap` entries
  /// (the lists are then incomplete and compare nothing).
  bool nodes(std::array<std::vector<ExactNode>, depth>& levels, std::size_t cap) const {
    bool whole = true;
    for (auto& level : levels) level.clear();
    // Level 0: the box of the root's children and active tiles.
    const std::optional<::openvdb::CoordBBox> bounds = root_bounds();
    if (bounds) whole = add_nodes(levels[0], *bounds, 0, cap) && whole;
    // Level k > 0: inside every node of OpenVDB level depth - k (the parents).
    for (auto node = tree_.cbeginNode(); node; ++node) {
      const int openvdb_level = static_cast<int>(node.getLevel());
      const int k = depth - openvdb_level;
      if (k < 1 || k >= depth) continue;
      ::openvdb::CoordBBox box;
      node.getBoundingBox(box);
      whole = add_nodes(levels[k], box, k, cap) && whole;
    }
    for (auto& level : levels)
      std::sort(level.begin(), level.end(), [](const ExactNode& a, const ExactNode& b) {
        return a.entry.t_enter != b.entry.t_enter ? a.entry.t_enter < b.entry.t_enter
                                                  : a.entry.t_exit < b.entry.t_exit;
      });
    return whole;
  }

  /// log2 of the edge of level k's blocks, from OpenVDB's node types (chain index depth-1-k).
  static unsigned block_log2(int k) {
    std::array<unsigned, depth> totals{};
    fill_totals<0>(totals);
    return totals[depth - 1 - k];
  }

 private:
  static constexpr std::size_t no_cap = static_cast<std::size_t>(-1);

  // The box of the root's children and active tiles (their whole blocks), if any.
  std::optional<::openvdb::CoordBBox> root_bounds() const {
    std::optional<::openvdb::CoordBBox> bounds;
    const auto include = [&](const ::openvdb::Coord& origin) {
      const ::openvdb::CoordBBox box(origin, origin.offsetBy(RootT::ChildNodeType::DIM - 1));
      if (bounds) bounds->expand(box); else bounds = box;
    };
    for (auto child = tree_.root().cbeginChildOn(); child; ++child) include(child->origin());
    for (auto tile = tree_.root().cbeginValueOn(); tile; ++tile) include(tile.getCoord());
    return bounds;
  }

  template <int N>
  static void fill_totals(std::array<unsigned, depth>& totals) {
    if constexpr (N < depth) {
      totals[N] = RootT::NodeChainType::template Get<N>::TOTAL;
      fill_totals<N + 1>(totals);
    }
  }

  // The oracle's list at block level `level` over the exact times the ray is in `box`
  // (box_range.hpp, through the world map), after a quick test that the segment cannot meet it.
  std::vector<ExactEntry> trace_box(const ::openvdb::CoordBBox& box, unsigned level,
                                    std::size_t cap, bool* truncated = nullptr) const {
    for (int a = 0; a < 3; ++a)
      if (box.max()[a] + 1.0 < reach_lo_[a] || box.min()[a] - 1.0 > reach_hi_[a]) return {};
    const VoxelBox voxels{{box.min()[0], box.min()[1], box.min()[2]},
                          {box.max()[0], box.max()[1], box.max()[2]}};
    return trace_in_box(line_, convention_, level, t0_, t1_, voxels, cap, truncated, map_);
  }

  bool add_nodes(std::vector<ExactNode>& out, const ::openvdb::CoordBBox& box, int k,
                 std::size_t cap) const {
    bool cut = false;
    const unsigned level = block_log2(k);
    for (ExactEntry& e : trace_box(box, level, cap, &cut)) {
      const ::openvdb::Coord xyz(e.ijk[0], e.ijk[1], e.ijk[2]);
      // The depth (0 = root) of the node that holds this block's value: deeper than the
      // block's parent (depth k) means the block is a child; at k, a tile.
      const int value_depth = tree_.getValueDepth(xyz);
      int state = 0;
      if (value_depth > k) state = 2;
      else if (value_depth == k && tree_.isValueOn(xyz)) state = 1;
      out.push_back({std::move(e), level, state});
    }
    return !cut;
  }

  const TreeT& tree_;
  Line line_;
  WorldMap map_;
  std::array<Rational, 3> origin_;     // the exact index-space line
  std::array<Rational, 3> direction_;
  Rational t0_;
  Rational t1_;
  Convention convention_;
  std::array<double, 3> reach_lo_{};  // the segment lies inside [reach_lo_, reach_hi_]
  std::array<double, 3> reach_hi_{};
};

/// An exact time in the ray's precision (contract section 4).
template <class T>
T rounded(const Rational& t) {
  if constexpr (sizeof(T) == 4) return round_to_float(t);
  else return round_to_double(t);
}

}  // namespace celldda::oracle::trees
