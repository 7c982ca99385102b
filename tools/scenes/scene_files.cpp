#include "celldda_scenes/scene_files.hpp"

#include <cstdio>
#include <stdexcept>
#include <vector>

#include <nanovdb/util/IO.h>
#include <nanovdb/util/OpenToNanoVDB.h>

namespace celldda::scenes {

namespace {

// Where io::File writes its UUID: after the magic number (int64), the file format version
// (uint32), the library's major and minor version (uint32 each) and the "has grid offsets"
// flag (char), as 36 characters 8-4-4-4-12 of hex digits and dashes (io/Archive.cc,
// Archive::writeHeader).
constexpr long uuid_offset = 8 + 4 + 4 + 4 + 1;
constexpr int uuid_length = 36;

bool looks_like_uuid(const char* text) {
  for (int n = 0; n < uuid_length; ++n) {
    const char c = text[n];
    const bool dash = n == 8 || n == 13 || n == 18 || n == 23;
    const bool hex = (c >= '0' && c <= '9') || (c >= 'a' && c <= 'f') || (c >= 'A' && c <= 'F');
    if (dash ? c != '-' : !hex) return false;
  }
  return true;
}

// The UUID text for `seed`: its 16 bytes from two SplitMix64 steps of the seed.
std::string uuid_for(std::uint64_t seed) {
  std::uint64_t words[2];
  for (std::uint64_t& w : words) {
    std::uint64_t z = (seed += 0x9e3779b97f4a7c15ull);
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
    w = z ^ (z >> 31);
  }
  char text[40];
  std::snprintf(text, sizeof text, "%08llx-%04llx-%04llx-%04llx-%012llx",
                static_cast<unsigned long long>(words[0] >> 32),
                static_cast<unsigned long long>((words[0] >> 16) & 0xffff),
                static_cast<unsigned long long>(words[0] & 0xffff),
                static_cast<unsigned long long>(words[1] >> 48),
                static_cast<unsigned long long>(words[1] & 0xffffffffffffull));
  return text;
}

void replace_uuid(const std::string& path, std::uint64_t seed) {
  std::FILE* file = std::fopen(path.c_str(), "r+b");
  if (file == nullptr) throw std::runtime_error("cannot reopen " + path + " to fix its UUID");
  char found[uuid_length];
  const bool read = std::fseek(file, uuid_offset, SEEK_SET) == 0 &&
                    std::fread(found, 1, uuid_length, file) == uuid_length;
  if (!read || !looks_like_uuid(found)) {
    std::fclose(file);
    throw std::runtime_error(path + ": no UUID where this OpenVDB version should write it");
  }
  const std::string uuid = uuid_for(seed);
  const bool written = std::fseek(file, uuid_offset, SEEK_SET) == 0 &&
                       std::fwrite(uuid.data(), 1, uuid_length, file) == uuid_length;
  if (std::fclose(file) != 0 || !written) throw std::runtime_error("cannot write the UUID of " + path);
}

}  // namespace

void write_vdb(const std::string& path, const openvdb::GridPtrVec& grids, std::uint64_t seed) {
  openvdb::io::File file(path);
  file.setCompression(openvdb::io::COMPRESS_ACTIVE_MASK);
  file.write(grids);
  file.close();
  replace_uuid(path, seed);
}

void write_nvdb(const std::string& path, const openvdb::GridPtrVec& grids) {
  std::vector<nanovdb::GridHandle<nanovdb::HostBuffer>> handles;
  for (const openvdb::GridBase::Ptr& grid : grids) handles.push_back(nanovdb::openToNanoVDB(grid));
  nanovdb::io::writeGrids(path, handles, nanovdb::io::Codec::NONE);
}

}  // namespace celldda::scenes
