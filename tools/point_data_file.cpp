#include "point_data_file.hpp"

#include "grid_file.hpp"

namespace celldda::tool {

bool load_point_data_grid(const std::string& path, const std::optional<std::string>& name,
                          PointDataFile& file, std::string& error) {
  LoadedGrid loaded;
  if (!load_grid(path, name, loaded, error)) return false;
  file.name = loaded.name;
  file.grid = loaded.openvdb_grid ? ::openvdb::GridBase::grid<::openvdb::points::PointDataGrid>(loaded.openvdb_grid)
                                  : nullptr;
  if (file.grid) return true;
  const std::string type = loaded.openvdb_grid ? loaded.openvdb_grid->type() : "a NanoVDB grid";
  error = path + ": the grid '" + loaded.name + "' is " + type +
          ", not a PointDataGrid (a PointIndexGrid's points come with --points)";
  return false;
}

}  // namespace celldda::tool
