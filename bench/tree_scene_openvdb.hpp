// A tree scene's OpenVDB grid (tree_scenes.hpp).
#pragma once

#include <openvdb/openvdb.h>

#include "tree_scenes.hpp"

namespace celldda::bench {

/// The scene's float grid; its transform is not used (the rays are in index space).
struct OpenVdbScene {
  openvdb::FloatGrid::Ptr grid;
};

}  // namespace celldda::bench
