#include "ray_file.hpp"

#include <fstream>
#include <stdexcept>

namespace celldda::oracle_test {
namespace {

std::ifstream open(const std::string& path) {
  std::ifstream file(path);
  if (!file) throw std::runtime_error("cannot open " + path);
  return file;
}

}  // namespace

std::vector<RayLine> read_ray_file(const std::string& path, text::Precision precision) {
  std::ifstream file = open(path);
  std::vector<RayLine> rays;
  std::string why;
  std::string line;
  while (std::getline(file, line)) {
    RayLine ray;
    switch (text::parse_line(line.c_str(), precision, ray.values)) {
      case text::LineKind::skip:
        if (line.rfind('#', 0) == 0) why = line;
        continue;
      case text::LineKind::ray: ray.readable = true; break;
      case text::LineKind::unreadable: break;
    }
    ray.why = why.empty() ? line : why + " | " + line;
    rays.push_back(ray);
  }
  return rays;
}

std::string read_without_comments(const std::string& path) {
  std::ifstream file = open(path);
  std::string text;
  std::string line;
  while (std::getline(file, line)) {
    if (line.rfind('#', 0) != 0) text += line + '\n';
  }
  return text;
}

}  // namespace celldda::oracle_test
