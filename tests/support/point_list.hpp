// Test support: OpenVDB's PointArray concept (size(), getPos) over a vector of world positions,
// what tools::createPointIndexGrid and the point adapters read.
#pragma once

#include <cstddef>
#include <vector>

#include <openvdb/openvdb.h>

namespace celldda::testing {

struct PointList {
  using PosType = ::openvdb::Vec3R;
  using value_type = ::openvdb::Vec3R;
  std::vector<::openvdb::Vec3R> positions;
  std::size_t size() const { return positions.size(); }
  void getPos(std::size_t n, ::openvdb::Vec3R& xyz) const { xyz = positions[n]; }
};

}  // namespace celldda::testing
