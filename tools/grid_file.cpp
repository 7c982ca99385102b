#include "grid_file.hpp"

#include <cerrno>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <exception>
#include <vector>

#include <nanovdb/util/IO.h>

namespace celldda::tool {

namespace {

std::string name_list(const std::vector<std::string>& names) {
  std::string list;
  for (const std::string& n : names) list += (list.empty() ? "'" : ", '") + n + "'";
  return list;
}

// Chooses `wanted` among `names` (the only one when no name is wanted).
bool choose(const std::string& path, const std::vector<std::string>& names,
            const std::optional<std::string>& wanted, std::string& chosen, std::string& error) {
  if (names.empty()) {
    error = path + " holds no grid";
    return false;
  }
  if (!wanted) {
    if (names.size() == 1) {
      chosen = names[0];
      return true;
    }
    error = path + " holds " + std::to_string(names.size()) + " grids (" + name_list(names) +
            "): choose one with --grid-name";
    return false;
  }
  for (const std::string& n : names)
    if (n == *wanted) {
      chosen = n;
      return true;
    }
  error = path + " holds no grid named '" + *wanted + "'; its grids: " + name_list(names);
  return false;
}

bool load_openvdb(const std::string& path, const std::optional<std::string>& name, LoadedGrid& grid,
                 std::string& error) {
  openvdb::io::File file(path);
  file.open(/*delayLoad=*/false);
  std::vector<std::string> names;
  for (auto n = file.beginName(); n != file.endName(); ++n) names.push_back(n.gridName());
  if (!choose(path, names, name, grid.name, error)) return false;
  grid.openvdb_grid = file.readGrid(grid.name);
  file.close();
  return true;
}

bool load_nanovdb(const std::string& path, const std::optional<std::string>& name, LoadedGrid& grid,
                 std::string& error) {
  std::vector<std::string> names;
  for (const auto& meta : nanovdb::io::readGridMetaData(path)) names.push_back(meta.gridName);
  if (!choose(path, names, name, grid.name, error)) return false;
  grid.nanovdb_grid = nanovdb::io::readGrid<nanovdb::HostBuffer>(path, grid.name);
  if (!grid.nanovdb_grid) {
    error = path + ": cannot read the grid '" + grid.name + "'";
    return false;
  }
  return true;
}

}  // namespace

bool load_grid(const std::string& path, const std::optional<std::string>& name, LoadedGrid& grid,
               std::string& error) {
  std::FILE* file = std::fopen(path.c_str(), "rb");
  if (file == nullptr) {
    error = "cannot open " + path + ": " + std::strerror(errno);
    return false;
  }
  std::uint64_t magic = 0;
  const bool has_magic = std::fread(&magic, sizeof magic, 1, file) == 1;
  std::fclose(file);
  try {
    if (has_magic && magic == NANOVDB_MAGIC_NUMBER) return load_nanovdb(path, name, grid, error);
    openvdb::initialize();
    return load_openvdb(path, name, grid, error);
  } catch (const std::exception& e) {
    error = "cannot read " + path + " as an OpenVDB or NanoVDB file: " + e.what();
    return false;
  }
}

}  // namespace celldda::tool
