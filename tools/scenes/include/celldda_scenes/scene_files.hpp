// Writes a scene's grids to a file, byte for byte the same for the same grids and seed.
#pragma once

#include <cstdint>
#include <string>

#include <openvdb/openvdb.h>

namespace celldda::scenes {

/// Writes `grids` to an OpenVDB file (io::File, active-mask compression only). OpenVDB draws
/// the file's UUID at random (from std::random_device and the clock); it is replaced by one
/// derived from `seed`, so that the same grids and seed give the same bytes. Throws
/// std::runtime_error (or OpenVDB's exceptions) when the file cannot be written.
void write_vdb(const std::string& path, const openvdb::GridPtrVec& grids, std::uint64_t seed);

/// Writes `grids` to a NanoVDB file: each converted with nanovdb::openToNanoVDB (point grids
/// become NanoVDB's uint32 point grids, their points in blind data), written uncompressed with
/// nanovdb::io::writeGrids. Throws std::runtime_error when the file cannot be written or a
/// grid's type has no NanoVDB counterpart.
void write_nvdb(const std::string& path, const openvdb::GridPtrVec& grids);

}  // namespace celldda::scenes
