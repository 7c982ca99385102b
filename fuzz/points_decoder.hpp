// The points fuzz target's byte decoder, beside ray_decoder.hpp (whose ByteReader and value
// encodings it reuses): any bytes become a small point set, concentrated on cell boundaries
// and half-integers, in the cells of an axis-aligned map, and a few world rays near it, never
// failing (bytes past the end read as zero).
//
// Layout:
//   byte 0   the map: scale (1, 0.5, 0.1, 3, 0.25)[b % 5] on every axis, translation
//            (0, 0.5, -1.25, 2^20 + 0.375)[(b / 5) % 4] on every axis; (b / 20) odd: grid
//            points (below)
//   byte 1   points 1 + b % 24; bit 7: each point has its own radius, else one for all
//   byte 2   the uniform radius: radius_voxels[b % 8] voxels
//   points   per axis a byte k (kind k % 4) and its data, the index coordinate u:
//              0: int8 m, u = m / 2 (a cell boundary when m is odd)
//              1: int8 m and byte s, u = m / 2 moved (s % 9) - 4 doubles away
//              2: int8 m and byte s, u = m / 2 +- 2^-(20 + s % 30)
//              3: int8 m and byte f, u = m / 2 + f / 256
//            world = RN(T + s u), or, for grid points, as a PointDataGrid stores it: voxel
//            v = floor(u + 1/2) (exactly) and float offset w = RN_float(u - v), the centre T + s (v + w)
//            exactly (points/grid_point_center.hpp); then, with per-point radii, a byte:
//            radius_voxels[b % 8]
//   byte     rays 1 + b % 4; each: byte r, then
//              origin: r & 1: byte c, 3 int8 q: point c + q / 8 voxels (rounded);
//                      else 3 values (ray_decoder.hpp's encodings, any double)
//              direction: r & 2: byte c, 3 int8 q: point c + q / 16 voxels - origin;
//                      else 3 values
//              t0 = 0 when r & 4, else a value; t1 = 64 when r & 8, else a value
// A set with a ball outside the sphere domain (a subnormal coordinate, say) decodes as any other;
// the target skips it, as the adapters refuse it at set-up.
// fuzz/make_seed_corpus.py writes this layout.
#pragma once

#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <vector>

#include "celldda/points/grid_point_center.hpp"
#include "celldda/points/sphere_hit.hpp"
#include "celldda/ray.hpp"
#include "celldda/world/axis_map.hpp"
#include "ray_decoder.hpp"

namespace celldda::fuzz {

/// Radii in voxels: zero, tiny, within a cell, reaching the neighbours and beyond.
inline constexpr double radius_voxels[8] = {0, 0x1p-30, 0.1, 0.5, 1, 2.5, 0.4999999999999999, 1.5};

/// A decoded point set and its map. For grid points, point n lies in voxel voxels[n] at the
/// float offset offsets[n] (its ball's centre T + s (v + w), with a tail).
struct PointsInput {
  world::AxisMap map;
  std::vector<points::Sphere> balls;
  bool grid_points = false;
  std::vector<std::array<std::int32_t, 3>> voxels;
  std::vector<std::array<float, 3>> offsets;
};

namespace detail {

inline double index_coordinate(ByteReader& in) {
  const unsigned kind = in.byte() % 4;
  double u = in.signed8() / 2.0;
  switch (kind) {
    case 1: {
      const int steps = static_cast<int>(in.byte() % 9) - 4;
      const double toward = steps < 0 ? -INFINITY : INFINITY;
      for (int i = steps < 0 ? -steps : steps; i > 0; --i) u = std::nextafter(u, toward);
      return u;
    }
    case 2: {
      const unsigned s = in.byte();
      return u + (s & 0x80u ? -1 : 1) * std::ldexp(1.0, -(20 + static_cast<int>(s % 30)));
    }
    case 3: return u + in.byte() / 256.0;
    default: return u;
  }
}

}  // namespace detail

/// Decodes the point set and calls `visit(const PointsInput&, const Ray<double>&)` per ray.
template <class Visitor>
void decode_points(const std::uint8_t* data, std::size_t size, Visitor&& visit) {
  ByteReader in(data, size);
  const unsigned map_byte = in.byte(), count_byte = in.byte(), radius_byte = in.byte();
  constexpr double scales[5] = {1, 0.5, 0.1, 3, 0.25};
  constexpr double translations[4] = {0, 0.5, -1.25, 0x1p20 + 0.375};
  const double s = scales[map_byte % 5], T = translations[(map_byte / 5) % 4];
  PointsInput input;
  world::AxisMap::make({T, T, T}, {s, s, s}, input.map);  // valid by construction
  const int count = 1 + static_cast<int>(count_byte % 24);
  const bool per_point = (count_byte & 0x80u) != 0;
  input.grid_points = (map_byte / 20) % 2 == 1;
  for (int n = 0; n < count; ++n) {
    std::array<double, 3> u{};
    for (double& x : u) x = detail::index_coordinate(in);
    const double radius = s * radius_voxels[(per_point ? in.byte() : radius_byte) % 8];
    if (!input.grid_points) {
      points::Sphere ball;
      for (int a = 0; a < 3; ++a) ball.center[a] = std::fma(s, u[a], T);
      ball.radius = radius;
      input.balls.push_back(ball);
      continue;
    }
    std::array<std::int32_t, 3> v{};
    std::array<float, 3> w{};
    for (int a = 0; a < 3; ++a) {
      // floor(u + 1/2) without rounding u + 1/2 (u = 0.5 - 2^-54 would round up to 1):
      // the fraction u - floor(u) is exact.
      const double below = std::floor(u[a]);
      const double cell = below + (u[a] - below >= 0.5 ? 1 : 0);
      v[a] = static_cast<std::int32_t>(cell);
      w[a] = static_cast<float>(u[a] - cell);
    }
    input.voxels.push_back(v);
    input.offsets.push_back(w);
    input.balls.push_back(points::grid_point_ball(input.map, v, w, radius));
  }
  const int rays = 1 + in.byte() % 4;
  for (int r = 0; r < rays; ++r) {
    const unsigned kind = in.byte();
    Ray<double> ray;
    const auto near_point = [&](double scale) {
      const points::Sphere& ball = input.balls[in.byte() % input.balls.size()];
      std::array<double, 3> p{};
      for (int a = 0; a < 3; ++a) p[a] = ball.center[a] + s * in.signed8() * scale;
      return p;
    };
    if (kind & 1u) ray.origin = near_point(1.0 / 8);
    else for (double& o : ray.origin) o = read_value<double>(in);
    if (kind & 2u) {
      const std::array<double, 3> target = near_point(1.0 / 16);
      for (int a = 0; a < 3; ++a) ray.direction[a] = target[a] - ray.origin[a];
    } else {
      for (double& d : ray.direction) d = read_value<double>(in);
    }
    ray.t0 = kind & 4u ? 0 : read_value<double>(in);
    ray.t1 = kind & 8u ? 64 : read_value<double>(in);
    visit(static_cast<const PointsInput&>(input), static_cast<const Ray<double>&>(ray));
  }
}

}  // namespace celldda::fuzz
