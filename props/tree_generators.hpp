// RapidCheck generators for the tree properties: small sparse trees (a few leaves in one to
// three clusters, active tiles at every level, clusters up to 2^10 top-level blocks apart,
// near the origin, at negative coordinates or against either end of int32; OpenVDB's block
// sizes, small ones, random ones) and rays through them aimed at what matters: the corners,
// faces and middles of voxels, leaves and tiles, axis-parallel rays along their faces,
// lattice-to-lattice rays (ties at edges and corners), semi-infinite rays, rays that miss.
// Everything shrinks toward the origin of its cluster and toward fewer leaves and tiles.
#pragma once

#include <rapidcheck.h>

#include <array>
#include <ostream>
#include <utility>
#include <vector>

#include "celldda/ray.hpp"
#include "support/set_tree.hpp"

namespace celldda::props {

/// A tree as what is added to it: block sizes (log2 of the edges, top first), active voxels
/// (with their leaves and the children above them), then active tiles as (level k, a voxel
/// the tile holds). A tile the tree refuses (its block is a child, or its parent is none) is
/// not in the tree built from it.
struct TreeCase {
  std::array<unsigned, 3> log2{};
  std::vector<Index3> voxels;
  std::vector<std::pair<int, Index3>> tiles;
};

/// The set-held tree of a case.
testing::SetTree<3> build(const TreeCase& tree_case);

/// How RapidCheck prints a case: block sizes, voxels, and the tiles the tree holds.
void showValue(const TreeCase& tree_case, std::ostream& os);

/// Block sizes: OpenVDB's 12-7-3, 4-2-1, 5-3-1, or random ones with a leaf edge of 2 to 8
/// and a top edge of at most 2^12.
rc::Gen<std::array<unsigned, 3>> block_sizes();

/// A small tree: one to three clusters of one to five voxels, zero to two tile attempts per
/// level near the clusters.
rc::Gen<TreeCase> small_tree();

/// A ray through `tree_case` aimed at the boundaries of `convention`: aimed from one point of
/// a voxel, leaf or tile to another, axis-parallel, in a random direction, or away from the
/// tree; t0 sometimes -inf and t1 sometimes +inf.
template <class T>
rc::Gen<Ray<T>> tree_ray(const TreeCase& tree_case, Convention convention);

}  // namespace celldda::props
