// libFuzzer target: ray hits on points against the brute force. The input decodes to a small
// point set in the cells of an axis-aligned map (world points, or grid points stored as a voxel
// and a float offset, as a PointDataGrid holds them) and a few world rays (points_decoder.hpp);
// the set is bucketed by tests/support/set_point_scene.hpp and walked by the library's point
// queries. For each ray: a ray outside the sphere domain (contract section 12) must be refused
// and anything else answered; then every hit in order (ties by index), the first hit and any
// hit must agree with oracle/points's CORE reference over every point, each reported time
// must be the entry time correctly rounded, and no point may be tested twice. A difference
// aborts after printing the set, the ray in %a and the difference.
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <optional>
#include <string>
#include <vector>

#include "celldda/points/point_hits.hpp"
#include "points_decoder.hpp"
#include "support/point_hits_check.hpp"
#include "support/set_point_scene.hpp"

namespace {

namespace points = celldda::points;
using celldda::Ray;

[[noreturn]] void fail(const celldda::fuzz::PointsInput& input, const Ray<double>& ray,
                       const std::string& what) {
  std::fprintf(stderr, "map: translation %a scale %a on every axis\npoints:\n",
               input.map.translation()[0], input.map.scale()[0]);
  for (std::size_t n = 0; n < input.balls.size(); ++n) {
    const points::Sphere& b = input.balls[n];
    if (input.grid_points)
      std::fprintf(stderr, "voxel %d %d %d offset %a %a %a radius %a\n", input.voxels[n][0], input.voxels[n][1],
                   input.voxels[n][2], static_cast<double>(input.offsets[n][0]),
                   static_cast<double>(input.offsets[n][1]), static_cast<double>(input.offsets[n][2]), b.radius);
    else
      std::fprintf(stderr, "%a %a %a %a\n", b.center[0], b.center[1], b.center[2], b.radius);
  }
  std::fprintf(stderr, "ray: %a %a %a %a %a %a %a %a\n%s\n", ray.origin[0], ray.origin[1],
               ray.origin[2], ray.direction[0], ray.direction[1], ray.direction[2], ray.t0,
               ray.t1, what.c_str());
  std::abort();
}

// Section 12's domain for the ray, written out again here rather than taken from the library.
bool ray_in_domain(const Ray<double>& ray) {
  const auto fits = [](double x) {
    const double m = std::fabs(x);
    return std::isfinite(x) && (m == 0 || (m >= 0x1p-60 && m <= 0x1p60));
  };
  bool moving = false;
  for (int a = 0; a < 3; ++a) {
    if (!fits(ray.origin[a]) || !fits(ray.direction[a])) return false;
    moving = moving || ray.direction[a] != 0;
  }
  return moving && fits(ray.t0) && fits(ray.t1) && ray.t0 <= ray.t1;
}

// The reference's balls: for grid points formed from the voxel and offset by the reference
// itself (T + s (v + w) in CORE::Expr), not from the library's centre and tail.
std::vector<celldda::oracle::points::Ball> reference_balls(const celldda::fuzz::PointsInput& input) {
  if (!input.grid_points) return celldda::testing::reference_balls(input.balls);
  std::vector<celldda::oracle::points::Ball> balls;
  for (std::size_t n = 0; n < input.balls.size(); ++n) {
    celldda::oracle::points::Ball ball;
    ball.center = input.map.translation();
    ball.scale = input.map.scale();
    ball.radius = input.balls[n].radius;
    for (int a = 0; a < 3; ++a) {
      ball.voxel[a] = input.voxels[n][a];
      ball.offset[a] = input.offsets[n][a];
    }
    balls.push_back(ball);
  }
  return balls;
}

void check(const celldda::fuzz::PointsInput& input, const celldda::testing::SetPointScene& set,
           const Ray<double>& ray) {
  if (!ray_in_domain(ray)) {
    points::PointQueryStatus status;
    const std::optional<points::PointHit> hit = points::first_hit(set.scene(), ray, &status);
    if (status.ray_error == points::SphereError::none || hit)
      fail(input, ray, "a ray outside the domain was not refused");
    return;
  }
  const celldda::testing::PointHitsCheck result =
      celldda::testing::check_point_hits(set.scene(), reference_balls(input), ray);
  if (!result.difference.empty()) fail(input, ray, result.difference);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  std::optional<celldda::testing::SetPointScene> set;
  bool usable = true;
  celldda::fuzz::decode_points(data, size, [&](const celldda::fuzz::PointsInput& input, const Ray<double>& ray) {
    if (!set) {
      set.emplace();
      usable = input.grid_points ? set->build_grid_points(input.balls, input.voxels, input.offsets, input.map)
                                 : set->build(input.balls, input.map);
    }
    if (usable) check(input, *set, ray);
  });
  return 0;
}
