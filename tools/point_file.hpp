// `celldda hit --points FILE`: a text file of points, one a line 'x y z [radius]' (world
// coordinates, any strtod syntax; blank and '#' lines skipped).
#pragma once

#include <string>
#include <vector>

#include <openvdb/openvdb.h>

namespace celldda::tool {

/// The points of a file, in order (point n is the n-th point line), and their radii: every
/// point's when each line gave one, else none (the caller's uniform radius applies).
struct PointFile {
  using PosType = ::openvdb::Vec3R;  // OpenVDB's PointArray concept
  using value_type = ::openvdb::Vec3R;
  std::vector<::openvdb::Vec3R> positions;
  std::vector<double> radii;

  std::size_t size() const { return positions.size(); }
  void getPos(std::size_t n, ::openvdb::Vec3R& xyz) const { xyz = positions[n]; }
};

/// Reads `path` into `points`; a line without a radius takes `default_radius` when
/// `has_default` (else that is an error), and when no line gives one, `radii` stays empty.
/// False with `error` (naming the file and line) when the file cannot be read or a line is
/// not 3 or 4 numbers.
bool read_point_file(const std::string& path, bool has_default, double default_radius,
                     PointFile& points, std::string& error);

}  // namespace celldda::tool
