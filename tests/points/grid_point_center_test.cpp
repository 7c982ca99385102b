// grid_point_center.hpp: a grid point's ball about T + s (v + w), exactly, and sphere_hit.hpp's
// decisions on such a centre (a double plus a tail), against the CORE reference of
// oracle/points, which forms T + s (v + w) itself. Maps, voxels and offsets are those that make
// the centre need a tail: voxel sizes that are not powers of two, translations, far voxels,
// offsets of every float magnitude and the fixed-point codecs' steps. The ball's cell box
// (grid_point_cell_box) on faces and against world::locate of its extreme points.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <random>
#include <string>

#include "celldda/points/grid_point_center.hpp"
#include "celldda/points/sphere_hit.hpp"
#include "celldda/world/axis_map.hpp"
#include "celldda/world/world_exact.hpp"
#include "celldda_oracle_points/sphere_reference.hpp"

namespace celldda::points {
namespace {

world::AxisMap make_map(const std::array<double, 3>& translation, const std::array<double, 3>& scale) {
  world::AxisMap map;
  EXPECT_EQ(world::AxisMap::make(translation, scale, map), world::MapError::none);
  return map;
}

oracle::points::Ball reference_of(const world::AxisMap& map, const std::array<std::int32_t, 3>& voxel,
                                  const std::array<float, 3>& offset, double radius) {
  oracle::points::Ball ball;
  ball.center = map.translation();
  ball.scale = map.scale();
  ball.radius = radius;
  for (int a = 0; a < 3; ++a) {
    ball.voxel[a] = voxel[a];
    ball.offset[a] = offset[a];
  }
  return ball;
}

std::string describe(const Ray<double>& ray, const world::AxisMap& map,
                     const std::array<std::int32_t, 3>& v, const std::array<float, 3>& w, double r) {
  char text[512];
  std::snprintf(text, sizeof text,
                "ray o (%a %a %a) d (%a %a %a) t [%a %a]; T (%a %a %a) s (%a %a %a) v (%d %d %d) "
                "w (%a %a %a) r %a",
                ray.origin[0], ray.origin[1], ray.origin[2], ray.direction[0], ray.direction[1],
                ray.direction[2], ray.t0, ray.t1, map.translation()[0], map.translation()[1],
                map.translation()[2], map.scale()[0], map.scale()[1], map.scale()[2], v[0], v[1],
                v[2], static_cast<double>(w[0]), static_cast<double>(w[1]),
                static_cast<double>(w[2]), r);
  return text;
}

TEST(GridPointCenter, ADoubleCentreHasNoTail) {
  const world::AxisMap unit = make_map({0, 0, 0}, {1, 1, 1});
  const Sphere ball = grid_point_ball(unit, {3, -4, 5}, {0.25f, -0.5f, 0.0f}, 0.5);
  EXPECT_FALSE(has_center_tail(ball));
  EXPECT_EQ(ball.center, (std::array<double, 3>{3.25, -4.5, 5}));
  EXPECT_EQ(ball.radius, 0.5);
}

TEST(GridPointCenter, TheTailHoldsWhatTheDoubleCannot) {
  // 0.1 * (1000 + 0.3f) is no double: the centre is its double part plus a tail.
  const world::AxisMap map = make_map({0.05, 0, 0}, {0.1, 0.1, 0.1});
  const Sphere ball = grid_point_ball(map, {1000, 0, 0}, {0.3f, 0, 0}, 0.01);
  EXPECT_TRUE(has_center_tail(ball));
  EXPECT_NE(ball.center_tail[0][0], 0.0);
  EXPECT_EQ(check_sphere_query(Ray<double>{{0, 0, 0}, {1, 0, 0}, 0, 1}, ball), SphereError::none);
  // The largest part is within 2^-52 of the centre, and the tail below it.
  EXPECT_LE(std::fabs(ball.center_tail[0][0]), 0x1p-52 * std::fabs(ball.center[0]));
}

TEST(GridPointCenter, ACentreWithBitsBelowTwoToTheMinus112IsRefused) {
  // s = 0.1 has its lowest bit near 2^-56 and w = 2^-100 (a float) its only bit at 2^-100: the
  // product's lowest bit lies near 2^-156.
  const world::AxisMap map = make_map({0, 0, 0}, {0.1, 0.1, 0.1});
  const Sphere ball = grid_point_ball(map, {7, 0, 0}, {0x1p-100f, 0, 0}, 0.5);
  EXPECT_EQ(check_sphere_query(Ray<double>{{0, 0, 0}, {1, 0, 0}, 0, 1}, ball), SphereError::center_tail);
  EXPECT_EQ(sphere_entry(Ray<double>{{0, 0, 0}, {1, 0, 0}, 0, 1}, ball).error, SphereError::center_tail);
}

TEST(GridPointCenter, ATailAboveTwoToTheMinus52TimesTheCentreIsRefused) {
  Sphere ball;
  ball.center = {1, 0, 0};
  ball.center_tail[0][0] = 0x1p-51;  // overlaps the centre: not an expansion's tail
  ball.radius = 1;
  EXPECT_EQ(check_sphere_query(Ray<double>{{0, 0, 0}, {1, 0, 0}, 0, 1}, ball), SphereError::center_tail);
}

// A tail with a zero before a nonzero component (not grid_point_center.hpp's order) means
// the same centre: it is checked, widens the box and enters the polynomials all the same.
// (Before, a leading zero hid the rest: the ball was decided about `center` alone.)
TEST(GridPointCenter, ATailsZerosAnywhereAreIgnored) {
  const world::AxisMap map = make_map({0.05, 0, 0}, {0.1, 0.1, 0.1});
  const Sphere canonical = grid_point_ball(map, {1000, 0, 0}, {0.3f, 0, 0}, 0.01);
  ASSERT_TRUE(has_center_tail(canonical));
  Sphere shuffled = canonical;
  shuffled.center_tail[0] = {0, canonical.center_tail[0][0], 0, canonical.center_tail[0][1]};
  EXPECT_TRUE(has_center_tail(shuffled));
  const oracle::points::Ball reference = reference_of(map, {1000, 0, 0}, {0.3f, 0, 0}, 0.01);
  // Rays along x tangent-close to the ball's ends: the entry depends on the tail's bits.
  for (double y : {0.0, 0.005, 0.00999999}) {
    const Ray<double> ray{{90, y, 0}, {1, 0, 0}, 0, 20};
    const SphereEntry a = sphere_entry(ray, canonical), b = sphere_entry(ray, shuffled);
    ASSERT_EQ(a.hit, oracle::points::ball_meets_segment(ray, reference)) << y;
    EXPECT_EQ(b.hit, a.hit) << y;
    if (a.hit) {
      EXPECT_TRUE(oracle::points::is_rounded_entry_time(ray, reference, b.t)) << y;
      EXPECT_EQ(b.t, a.t) << y;
    }
  }
}

float random_offset(std::mt19937_64& random) {
  std::uniform_int_distribution<int> kind(0, 4), exponent(-40, -1), step(0, 255), step16(0, 65535);
  std::uniform_real_distribution<float> anywhere(-0.5f, 0.5f);
  switch (kind(random)) {
    case 0: return anywhere(random);                                    // the float codec
    case 1: return static_cast<float>(step(random) / 256.0 - 0.5);      // 8-bit fixed point
    case 2: return static_cast<float>(step16(random) / 65536.0 - 0.5);  // 16-bit fixed point
    case 3: return (random() % 2 ? 1 : -1) * std::ldexp(1.0f + anywhere(random), exponent(random));
    default: return random() % 2 ? 0.5f : -0.5f;                      // the voxel's faces
  }
}

// Rays at the ball, tangent to it, or through its box's corners, from a point a few voxels
// away: entry times and hits agree with the reference exactly.
TEST(GridPointCenter, EntriesMatchTheReference) {
  const std::uint64_t seed = 20261218;
  std::printf("seed %llu\n", static_cast<unsigned long long>(seed));
  std::mt19937_64 random(seed);
  const std::array<std::array<double, 3>, 4> scales{
      {{1, 1, 1}, {0.1, 0.1, 0.1}, {0.3, 0.25, 0.7}, {0x1p-20, 3e-3, 17.0}}};
  const std::array<std::array<double, 3>, 3> translations{{{0, 0, 0}, {1.5, -2, 0.125}, {0.05, 1e3, -7.3}}};
  std::uniform_int_distribution<std::int32_t> near_voxel(-40, 40), far_voxel(-(1 << 24), 1 << 24);
  std::uniform_real_distribution<double> unit(-1, 1);
  std::uint64_t hits = 0, tails = 0, cases = 0;
  for (const auto& scale : scales)
    for (const auto& translation : translations) {
      const world::AxisMap map = make_map(translation, scale);
      for (int trial = 0; trial < 150; ++trial) {
        std::array<std::int32_t, 3> v{};
        std::array<float, 3> w{};
        for (int a = 0; a < 3; ++a) {
          v[a] = random() % 4 ? near_voxel(random) : far_voxel(random);
          w[a] = random_offset(random);
        }
        const double radius = std::ldexp(1.0 + unit(random) / 2, -static_cast<int>(random() % 4)) * scale[0];
        const Sphere ball = grid_point_ball(map, v, w, radius);
        const oracle::points::Ball reference = reference_of(map, v, w, radius);
        Ray<double> ray;
        for (int a = 0; a < 3; ++a) ray.origin[a] = ball.center[a] + 5 * scale[a] * unit(random);
        for (int a = 0; a < 3; ++a) {
          // Aimed at the centre, at the ball's surface beside it, or at its box's corner.
          const double aim = random() % 3 == 0 ? 0 : (random() % 2 ? radius : -radius);
          ray.direction[a] = ball.center[a] + (random() % 2 ? aim : 0) - ray.origin[a];
        }
        if (ray.direction == std::array<double, 3>{0, 0, 0}) ray.direction[0] = 1;
        ray.t0 = 0;
        ray.t1 = 4;
        if (check_sphere_query(ray, ball) != SphereError::none) continue;  // the tiny offsets
        ++cases;
        tails += has_center_tail(ball);
        const SphereEntry entry = sphere_entry(ray, ball);
        SCOPED_TRACE(describe(ray, map, v, w, radius));
        ASSERT_EQ(entry.hit, oracle::points::ball_meets_segment(ray, reference));
        if (!entry.hit) continue;
        ++hits;
        ASSERT_TRUE(oracle::points::is_rounded_entry_time(ray, reference, entry.t))
            << "t " << entry.t << " reference " << oracle::points::approximate_entry_time(ray, reference);
      }
    }
  std::printf("%llu cases, %llu with a tail, %llu hits\n", static_cast<unsigned long long>(cases),
              static_cast<unsigned long long>(tails), static_cast<unsigned long long>(hits));
  EXPECT_GT(tails, cases / 2);  // the tails are what this test is about
  EXPECT_GT(hits, cases / 4);
}

// The cell box's ends where they are known: an extreme coordinate on a face k - 1/2 belongs to
// cell k (cells are half-open in index space, whichever the scale's sign), and a coordinate
// just below it to cell k - 1. Voxel sizes 1, 0.5 and -0.25 keep every value exact.
TEST(GridPointCellBox, AnEndOnAFaceBelongsToTheCellAboveIt) {
  for (const double scale : {1.0, 0.5, -0.25}) {
    const world::AxisMap map = make_map({0.75, 0, -3}, {scale, scale, scale});
    const double s = std::fabs(scale);
    // Offset 0.25 and a radius of a quarter voxel: u spans [v, v + 1/2], so the upper end lies
    // on cell v + 1's lower face.
    CellBox box = grid_point_cell_box(map, {7, -7, 0}, {0.25f, 0.25f, 0.25f}, 0.25 * s);
    EXPECT_EQ(box.lo, (Index3{7, -7, 0})) << "scale " << scale;
    EXPECT_EQ(box.hi, (Index3{8, -6, 1})) << "scale " << scale;
    // A radius one step below reaches no further than cell v.
    box = grid_point_cell_box(map, {7, -7, 0}, {0.25f, 0.25f, 0.25f}, std::nextafter(0.25 * s, 0.0));
    EXPECT_EQ(box.hi, (Index3{7, -7, 0})) << "scale " << scale;
    // Offset -0.25 and radius 0.25 |s|: u spans [v - 1/2, v], the lower end on cell v's face.
    box = grid_point_cell_box(map, {7, -7, 0}, {-0.25f, -0.25f, -0.25f}, 0.25 * s);
    EXPECT_EQ(box.lo, (Index3{7, -7, 0})) << "scale " << scale;
    box = grid_point_cell_box(map, {7, -7, 0}, {-0.25f, -0.25f, -0.25f}, std::nextafter(0.25 * s, 1.0));
    EXPECT_EQ(box.lo, (Index3{6, -8, -1})) << "scale " << scale;
  }
}

// Where the centre is a double (a power-of-two voxel size, no translation, no tail), the box's
// ends are the exact cells of the extreme points c_a -+ r, which world::locate finds by
// another route (the world line c_a + t r at t = -+1).
TEST(GridPointCellBox, AgreesWithLocatingTheExtremePoints) {
  const std::uint64_t seed = 20261222;
  std::printf("seed %llu\n", static_cast<unsigned long long>(seed));
  std::mt19937_64 random(seed);
  std::uniform_int_distribution<std::int32_t> near(-40, 40);
  std::uniform_real_distribution<float> offset(-0.5f, 0.5f);
  std::uniform_real_distribution<double> radius(0, 3);
  exact::PathCounts counts;
  int compared = 0;
  for (int trial = 0; trial < 20000; ++trial) {
    const double scale = std::ldexp(random() % 2 ? 1.0 : -1.0, static_cast<int>(random() % 7) - 3);
    const world::AxisMap map = make_map({0, 0, 0}, {scale, scale, scale});
    std::array<std::int32_t, 3> voxel{near(random), near(random), near(random)};
    if (random() % 4 == 0) voxel[0] = static_cast<std::int32_t>(random() % 2 ? 0x7FFFFFF0 : -0x7FFFFFF0);
    std::array<float, 3> w{offset(random), offset(random), offset(random)};
    if (random() % 4 == 0) w[1] = 0.5f;  // the point on a face
    // Radii in voxels, often landing an end on a face: 1/2 - w apart.
    double r = radius(random) * std::fabs(scale);
    if (random() % 3 == 0) r = (0.5 + static_cast<double>(random() % 3) - w[2]) * std::fabs(scale);
    const Sphere ball = grid_point_ball(map, voxel, w, r);
    if (has_center_tail(ball)) continue;
    const CellBox box = grid_point_cell_box(map, voxel, w, r);
    for (int a = 0; a < 3; ++a) {
      const world::WorldAxis axis = world::WorldAxis::of(ball.center[a], r, 0, scale);
      const double lower_end = scale > 0 ? -1 : 1;
      const exact::Located lo = world::locate(axis, lower_end, 0.5, counts);
      const exact::Located hi = world::locate(axis, -lower_end, 0.5, counts);
      ASSERT_TRUE(lo.in_range && hi.in_range);
      ASSERT_EQ(box.lo[a], lo.index) << "trial " << trial << " axis " << a << " voxel " << voxel[a]
                                     << " offset " << std::hexfloat << w[a] << " radius " << r << " scale " << scale;
      ASSERT_EQ(box.hi[a], hi.index) << "trial " << trial << " axis " << a << " voxel " << voxel[a]
                                     << " offset " << std::hexfloat << w[a] << " radius " << r << " scale " << scale;
    }
    ++compared;
  }
  EXPECT_GT(compared, 10000);
}

}  // namespace
}  // namespace celldda::points
