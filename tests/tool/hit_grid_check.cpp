// The independent side of the `celldda hit --grid` tests: reads a PointDataGrid from an OpenVDB
// file itself (through OpenVDB, tests/support/point_data_reference.hpp, never through the
// library's adapter), forms every ball about T + s (v + w) exactly with the CORE reference of
// oracle/points, and checks the tool's answers for the rays against a brute force
// over every ball:
//   celldda_hit_grid_check FILE GRID RADIUS first|all RAYS OUTPUT
// RAYS: the rays the tool read, 'ox oy oz dx dy dz t0 t1' a line ('#' lines skipped), world
// space. Exit status 0 when every answer is the brute force's (ids in order, each t correctly
// rounded) and exactly the rays with an infinite t were refused, 1 on a difference (printed),
// 2 on bad input.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

#include <openvdb/openvdb.h>
#include <openvdb/points/PointDataGrid.h>

#include "celldda/ray.hpp"
#include "celldda_oracle_points/sphere_reference.hpp"
#include "support/point_data_reference.hpp"

namespace {

namespace points = celldda::oracle::points;

struct Answer {
  std::uint64_t id;
  double t;
};

}  // namespace

int main(int argc, char** argv) {
  if (argc != 7) {
    std::fprintf(stderr, "usage: celldda_hit_grid_check FILE GRID RADIUS first|all RAYS OUTPUT\n");
    return 2;
  }
  const std::string query = argv[4];
  const double radius = std::strtod(argv[3], nullptr);
  openvdb::initialize();
  openvdb::io::File file(argv[1]);
  file.open(false);
  const auto grid = openvdb::GridBase::grid<openvdb::points::PointDataGrid>(file.readGrid(argv[2]));
  if (!grid || (query != "first" && query != "all")) {
    std::fprintf(stderr, "no PointDataGrid '%s' in %s, or a query other than first, all\n", argv[2], argv[1]);
    return 2;
  }
  const std::vector<points::Ball> balls = celldda::testing::point_data_reference_balls(*grid, radius);
  std::ifstream ray_file(argv[5]), output_file(argv[6]);
  std::vector<std::vector<Answer>> answers;  // per ray, the tool's hits
  std::vector<bool> refused;                 // per ray, answered 'error'
  std::string line;
  while (std::getline(output_file, line)) {
    std::istringstream words(line);
    std::string kind;
    std::uint64_t n = 0;
    words >> kind >> n;
    if (answers.size() <= n) answers.resize(n + 1);
    if (kind == "hit") {
      std::uint64_t id = 0;
      std::string t;
      words >> id >> t;
      answers[n].push_back({id, std::strtod(t.c_str(), nullptr)});
    } else if (kind == "error") {
      refused.resize(answers.size());
      refused[n] = true;
    } else if (kind != "miss") {
      std::printf("output line '%s' is neither hit nor miss\n", line.c_str());
      return 1;
    }
  }
  std::uint64_t rays = 0, hits = 0, rays_hit = 0;
  std::uint64_t rays_refused = 0;
  while (std::getline(ray_file, line)) {
    if (line.empty() || line[0] == '#') continue;
    celldda::Ray<double> ray;
    std::string fields[8];
    std::istringstream words(line);
    for (std::string& field : fields) words >> field;
    double* values[8] = {&ray.origin[0],    &ray.origin[1],    &ray.origin[2], &ray.direction[0],
                         &ray.direction[1], &ray.direction[2], &ray.t0,        &ray.t1};
    for (int i = 0; i < 8; ++i) *values[i] = std::strtod(fields[i].c_str(), nullptr);
    // Section 13 refuses a ray with an infinite t (and only such rays are in these files).
    const bool must_refuse = !std::isfinite(ray.t0) || !std::isfinite(ray.t1);
    const bool was_refused = rays < refused.size() && refused[rays];
    if (must_refuse || was_refused) {
      if (must_refuse != was_refused) {
        std::printf("ray %llu (%s): %s\n", static_cast<unsigned long long>(rays), line.c_str(),
                    must_refuse ? "not refused" : "refused");
        return 1;
      }
      ++rays;
      ++rays_refused;
      continue;
    }
    std::vector<std::uint64_t> expected;
    for (std::uint64_t id = 0; id < balls.size(); ++id)
      if (points::ball_meets_segment(ray, balls[id])) expected.push_back(id);
    std::stable_sort(expected.begin(), expected.end(), [&](std::uint64_t a, std::uint64_t b) {
      return points::compare_entry_times(ray, balls[a], balls[b]) < 0;
    });
    if (query == "first" && expected.size() > 1) expected.resize(1);
    const std::vector<Answer> got = rays < answers.size() ? answers[rays] : std::vector<Answer>{};
    bool same = got.size() == expected.size();
    for (std::size_t i = 0; same && i < got.size(); ++i)
      same = got[i].id == expected[i] && points::is_rounded_entry_time(ray, balls[expected[i]], got[i].t);
    if (!same) {
      std::printf("ray %llu (%s): the tool gives", static_cast<unsigned long long>(rays), line.c_str());
      for (const Answer& a : got) std::printf(" %llu@%a", static_cast<unsigned long long>(a.id), a.t);
      std::printf("; the brute force");
      for (std::uint64_t id : expected)
        std::printf(" %llu@%a", static_cast<unsigned long long>(id), points::approximate_entry_time(ray, balls[id]));
      std::printf("\n");
      return 1;
    }
    ++rays;
    hits += expected.size();
    rays_hit += !expected.empty();
  }
  if (answers.size() > rays) {
    std::printf("the tool answered %zu rays, the file holds %llu\n", answers.size(),
                static_cast<unsigned long long>(rays));
    return 1;
  }
  std::printf("%llu rays (%llu refused: infinite t), %llu hit, %llu hits, %zu points: all the brute force's\n",
              static_cast<unsigned long long>(rays), static_cast<unsigned long long>(rays_refused),
              static_cast<unsigned long long>(rays_hit), static_cast<unsigned long long>(hits), balls.size());
  return rays_hit > 0 ? 0 : 1;  // rays that hit nothing would check nothing
}
