#include "point_file.hpp"

#include <cstdlib>
#include <string>

#include "line_reader.hpp"

namespace celldda::tool {

namespace {

// Up to 5 numbers of one line into `values`; the count, or -1 when a token is not a number.
int parse_numbers(const char* text, double (&values)[5]) {
  int count = 0;
  for (;;) {
    while (*text == ' ' || *text == '\t' || *text == '\r') ++text;
    if (*text == '\0' || *text == '#') return count;
    if (count == 5) return -1;
    char* end = nullptr;
    values[count] = std::strtod(text, &end);
    if (end == text || (*end != '\0' && *end != ' ' && *end != '\t' && *end != '\r' && *end != '#'))
      return -1;
    ++count;
    text = end;
  }
}

}  // namespace

bool read_point_file(const std::string& path, bool has_default, double default_radius,
                     PointFile& points, std::string& error) {
  LineReader reader(path);
  if (!reader.ok()) {
    error = "cannot open " + path;
    return false;
  }
  std::string line;
  bool any_radius = false;
  for (std::uint64_t number = 1; reader.next(line); ++number) {
    double v[5];
    const int count = parse_numbers(line.c_str(), v);
    if (count == 0) continue;
    if (count != 3 && count != 4) {
      error = path + " line " + std::to_string(number) + ": expected 'x y z [radius]'";
      return false;
    }
    if (count == 3 && !has_default) {
      error = path + " line " + std::to_string(number) + ": no radius, and no --radius given";
      return false;
    }
    points.positions.push_back(::openvdb::Vec3R(v[0], v[1], v[2]));
    points.radii.push_back(count == 4 ? v[3] : default_radius);
    any_radius = any_radius || count == 4;
  }
  if (!any_radius) points.radii.clear();
  return true;
}

}  // namespace celldda::tool
