// Opens the grid that `celldda trace --grid` traces: an OpenVDB file (.vdb, read with
// openvdb::io::File) or a NanoVDB file (.nvdb, read with nanovdb::io::readGrid), told apart
// by their first bytes (NanoVDB's magic number), not by the file name.
#pragma once

#include <optional>
#include <string>

#include <nanovdb/util/GridHandle.h>
#include <openvdb/openvdb.h>

namespace celldda::tool {

/// One grid read from a file: exactly one of the two is set.
struct LoadedGrid {
  openvdb::GridBase::Ptr openvdb_grid;
  nanovdb::GridHandle<nanovdb::HostBuffer> nanovdb_grid;
  std::string name;  ///< the grid's name in the file
};

/// Reads the grid named `name` from `path` (without a name, the file's only grid). False, with
/// `error` saying why, when the file is missing or unreadable, holds no grid, holds several and
/// no name is given, or holds none of that name (the message lists the names). An empty name is
/// a name like any other: a grid may be called "".
bool load_grid(const std::string& path, const std::optional<std::string>& name, LoadedGrid& grid,
               std::string& error);

}  // namespace celldda::tool
