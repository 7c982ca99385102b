// Test support: the reference's balls of a PointDataGrid's points, read with OpenVDB's own API
// (each voxel's points, "P" decoded by an AttributeHandle), never through the library's
// adapter: per axis the centre T + s (v + w) is left for oracle/points's CORE reference to form
// exactly. Point n is the n-th in the grid's order (leaves in tree order, each leaf's points in
// attribute order). Shared by the adapter's tests, the `celldda hit --grid` checker and the
// gate's points stage.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include <openvdb/openvdb.h>
#include <openvdb/points/PointDataGrid.h>

#include "celldda_oracle_points/sphere_reference.hpp"

namespace celldda::testing {

/// Every point's ball: of radius `uniform`, or of its float attribute `radius_attribute` when
/// that is not empty. T and s are the grid's own: index 0's world position and the voxel size,
/// read through OpenVDB (which may store a scale one ulp from the one it was given: it does
/// for 0.3). The grid's map must be a positive axis-aligned scale and translation.
inline std::vector<oracle::points::Ball> point_data_reference_balls(const ::openvdb::points::PointDataGrid& grid,
                                                                   double uniform,
                                                                   const std::string& radius_attribute = "") {
  namespace pts = ::openvdb::points;
  const ::openvdb::Vec3d origin = grid.transform().indexToWorld(::openvdb::Vec3d(0, 0, 0));
  const ::openvdb::Vec3d voxel_size = grid.voxelSize();
  std::vector<oracle::points::Ball> balls;
  for (auto leaf = grid.tree().cbeginLeaf(); leaf; ++leaf) {
    const pts::AttributeHandle<::openvdb::Vec3f> positions(leaf->constAttributeArray("P"));
    std::unique_ptr<pts::AttributeHandle<float>> radii;
    if (!radius_attribute.empty())
      radii = std::make_unique<pts::AttributeHandle<float>>(leaf->constAttributeArray(radius_attribute));
    for (auto voxel = leaf->cbeginValueAll(); voxel; ++voxel) {
      const ::openvdb::Coord ijk = voxel.getCoord();
      for (auto point = leaf->beginIndexVoxel(ijk); point; ++point) {
        oracle::points::Ball ball;
        ball.center = {origin[0], origin[1], origin[2]};
        ball.scale = {voxel_size[0], voxel_size[1], voxel_size[2]};
        const ::openvdb::Vec3f w = positions.get(*point);
        for (int a = 0; a < 3; ++a) {
          ball.voxel[a] = ijk[a];
          ball.offset[a] = w[a];
        }
        ball.radius = radii ? radii->get(*point) : uniform;
        balls.push_back(ball);
      }
    }
  }
  return balls;
}

}  // namespace celldda::testing
