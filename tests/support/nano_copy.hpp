// Test support: a NanoVDB copy of an OpenVDB tree (nanovdb::openToNanoVDB) with a chosen build
// type and statistics mode. NanoVDB's and OpenVDB's headers: include only from tests using both.
#pragma once

#include <memory>

#include <nanovdb/util/OpenToNanoVDB.h>
#include <openvdb/openvdb.h>

namespace celldda::testing {

/// The NanoVDB build type openToNanoVDB makes from an OpenVDB tree of type OpenTreeT by default.
template <class OpenTreeT>
using NanoBuildOf = typename nanovdb::OpenToNanoType<typename OpenTreeT::BuildType>::Type;

/// A NanoVDB copy of an OpenVDB tree with build type BuildT, and the handle that owns its memory.
template <class BuildT>
struct NanoCopy {
  nanovdb::GridHandle<nanovdb::HostBuffer> handle;
  const nanovdb::NanoGrid<BuildT>* grid = nullptr;
  const nanovdb::NanoTree<BuildT>* tree = nullptr;
};

/// The copy. By default without statistics: NanoVDB 32.4's GridStats grows each bounding box by
/// one voxel, which overflows int32 for a leaf at its top end (UBSan: NanoVDB.h:1075), and the
/// traversal needs none of them. NanoVDB's own HDDA functions clip to the root's bounding box,
/// so a copy they run on needs StatsMode::BBox (and leaves away from the int32 ends).
template <class BuildT, class OpenTreeT>
NanoCopy<BuildT> nano_copy(const OpenTreeT& tree, nanovdb::StatsMode stats = nanovdb::StatsMode::Disable) {
  const openvdb::Grid<OpenTreeT> grid(std::make_shared<OpenTreeT>(tree));  // a copy: Grid shares its tree
  NanoCopy<BuildT> copy{nanovdb::openToNanoVDB<nanovdb::HostBuffer, OpenTreeT, BuildT>(grid, stats), nullptr, nullptr};
  copy.grid = copy.handle.template grid<BuildT>();
  if (copy.grid != nullptr) copy.tree = &copy.grid->tree();
  return copy;
}

}  // namespace celldda::testing
