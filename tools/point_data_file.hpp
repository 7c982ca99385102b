// What `celldda hit --grid` and `celldda render --grid` share: the PointDataGrid of a file, and
// a point set's refusal in words.
#pragma once

#include <optional>
#include <string>

#include <openvdb/points/PointDataGrid.h>

#include "celldda/world/axis_map.hpp"
#include "celldda_openvdb/point_set.hpp"

namespace celldda::tool {

/// A PointDataGrid read from an OpenVDB file.
struct PointDataFile {
  ::openvdb::points::PointDataGrid::Ptr grid;
  std::string name;  ///< the grid's name in the file
};

/// Reads the PointDataGrid named `name` from `path` (without a name, the file's only grid).
/// False, with `error` saying why, when load_grid refuses (grid_file.hpp) or the grid is of
/// another type.
bool load_point_data_grid(const std::string& path, const std::optional<std::string>& name,
                          PointDataFile& file, std::string& error);

/// Why a point adapter (PointIndexSpheres, PointDataSpheres) refused its set, in words.
template <class Spheres>
std::string point_set_refusal(const Spheres& spheres) {
  return spheres.error() == vdb::PointSetError::map_not_axis_aligned ? world::describe(spheres.map_error())
                                                                     : vdb::describe(spheres.error());
}

}  // namespace celldda::tool
