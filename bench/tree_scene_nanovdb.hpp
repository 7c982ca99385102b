// A tree scene's NanoVDB grid (tree_scenes.hpp).
#pragma once

#include <nanovdb/NanoVDB.h>
#include <nanovdb/util/GridHandle.h>
#include <nanovdb/util/HostBuffer.h>

#include "tree_scenes.hpp"

namespace celldda::bench {

/// nanovdb::openToNanoVDB's copy of the scene's OpenVDB float grid, with its bounding boxes
/// (StatsMode::BBox: NanoVDB's firstActive clips to the root's).
struct NanoVdbScene {
  nanovdb::GridHandle<nanovdb::HostBuffer> handle;
  const nanovdb::NanoGrid<float>* grid = nullptr;
};

}  // namespace celldda::bench
