// Opens the grid that `celldda trace --grid` traces: an OpenVDB file (.vdb, read with
// openvdb::io::File) or a NanoVDB file (.nvdb, read with nanovdb::io::readGrid), told apart
// by their first bytes (NanoVDB's magic number), not by the file name.
#pragma once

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

/// Reads the grid named `name` from `path` (any name when the file holds one grid). False,
/// with `error` saying why, when the file is missing or unreadable, holds no grid, holds
/// several and `name` is empty, or holds none of that name (the message lists the names).
bool load_grid(const std::string& path, const std::string& name, LoadedGrid& grid, std::string& error);

}  // namespace celldda::tool
