#include "case_files.hpp"

#include <algorithm>
#include <filesystem>
#include <fstream>

namespace celldda::gate {

namespace {

bool load_file(const std::string& path, std::vector<CorpusRay>& rays, std::string& error) {
  std::ifstream in(path);
  if (!in) {
    error = "cannot read " + path;
    return false;
  }
  std::string line;
  for (int number = 1; std::getline(in, line); ++number) {
    for (text::Precision precision : {text::Precision::float64, text::Precision::float32}) {
      CorpusRay ray;
      ray.category = Category::case_file;
      ray.precision = precision;
      const text::LineKind kind = text::parse_line(line.c_str(), precision, ray.values);
      if (kind == text::LineKind::skip) break;
      if (kind == text::LineKind::unreadable) {
        error = path + ":" + std::to_string(number) + ": not a ray";
        return false;
      }
      for (Convention convention : {Convention::cell, Convention::node})
        for (unsigned level : {0u, 3u, 7u}) {
          ray.grid = {convention, level};
          rays.push_back(ray);
        }
    }
  }
  return true;
}

}  // namespace

bool load_case_rays(const std::vector<std::string>& paths, std::vector<CorpusRay>& rays, std::string& error) {
  for (const std::string& path : paths) {
    std::vector<std::string> files;
    if (std::filesystem::is_directory(path)) {
      for (const auto& entry : std::filesystem::directory_iterator(path))
        if (entry.path().extension() == ".txt") files.push_back(entry.path().string());
      std::sort(files.begin(), files.end());  // a fixed order, so ray numbers repeat
    } else {
      files.push_back(path);
    }
    for (const std::string& file : files)
      if (!load_file(file, rays, error)) return false;
  }
  return true;
}

}  // namespace celldda::gate
