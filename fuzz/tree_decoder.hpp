// The tree fuzz target's byte decoder, beside ray_decoder.hpp (whose ByteReader and value
// encodings it reuses): any bytes become a small sparse tree and a few rays through it,
// never failing (bytes past the end read as zero).
//
// Layout (integers little-endian, int8 two's complement):
//   byte 0   bit 0 convention (0 cell, 1 node), bit 1 precision (0 double, 1 float), bits 2-3
//            block sizes: 0 12-7-3 (OpenVDB's), 1 4-2-1, 2 5-3-1, 3 from byte 1
//   byte 1   sizes for choice 3: leaf 1 + b % 3, node leaf + 1 + (b / 3) % 4,
//            top node + 1 + (b / 12) % 5 (log2 of the edges)
//   byte 2   where: anchor (0, -(2^20 + 3), INT32_MAX, INT32_MIN)[b % 4] on every axis; the
//            clusters' scale 2^s, s = max(0, top + (b / 4) % 11 - 7)
//   byte 3   clusters 1 + b % 3; byte 4 voxels 1 + b % 16; byte 5 tiles b % 8; byte 6 rays
//            1 + b % 4
//   3 clusters  3 int8 k each: centre = anchor + k 2^s per axis, clamped to int32
//   voxels      byte c (cluster c % clusters), 3 int8 k: centre + k
//   tiles       byte b (level b % 3, cluster (b / 3) % clusters), 3 int8 k:
//               centre + k 2^max(0, log2[level] - 4), the tile holding that voxel
//   rays        byte r, then: when r & 1, byte c and 3 values (ray_decoder.hpp's encodings):
//               origin = centre c + values (in double, rounded once to T), else 3 values;
//               when r & 2, byte c and 3 values: direction = centre c + values - origin,
//               else 3 values; t0 = -inf when r & 4, else a value; t1 = +inf when r & 8,
//               else a value
// fuzz/make_seed_corpus.py writes this layout.
#pragma once

#include <algorithm>
#include <array>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <string>
#include <utility>
#include <vector>

#include "celldda/ray.hpp"
#include "ray_decoder.hpp"

namespace celldda::fuzz {

/// A decoded tree: block sizes (log2 of the edges, top first), active voxels, then active
/// tiles as (level k, a voxel the tile holds); the tree refuses a tile whose block is a child
/// or whose parent is none.
struct TreeInput {
  bool float_precision = false;
  Convention convention = Convention::cell;
  std::array<unsigned, 3> log2{};
  std::vector<Index3> voxels;
  std::vector<std::pair<int, Index3>> tiles;
};

namespace detail {

inline std::int32_t clamp_to_int32(std::int64_t v) {
  return static_cast<std::int32_t>(std::clamp<std::int64_t>(
      v, std::numeric_limits<std::int32_t>::min(), std::numeric_limits<std::int32_t>::max()));
}

inline Index3 offset_by(const Index3& centre, ByteReader& in, int scale_log2) {
  Index3 v{};
  for (int a = 0; a < 3; ++a)
    v[a] = clamp_to_int32(centre[a] + std::int64_t{in.signed8()} * (std::int64_t{1} << scale_log2));
  return v;
}

template <class T>
std::array<T, 3> point(ByteReader& in, const std::vector<Index3>& centres, bool relative) {
  const Index3 centre = relative ? centres[in.byte() % centres.size()] : Index3{};
  std::array<double, 3> values{};
  for (double& v : values) v = static_cast<double>(read_value<T>(in));
  std::array<T, 3> p{};
  for (int a = 0; a < 3; ++a) p[a] = static_cast<T>(centre[a] + values[a]);
  return p;
}

}  // namespace detail

/// Decodes the tree and calls `visit(const TreeInput&, const Ray<T>&)` for each ray, with T
/// the chosen precision.
template <class Visitor>
void decode_tree(const std::uint8_t* data, std::size_t size, Visitor&& visit) {
  ByteReader in(data, size);
  TreeInput tree;
  const unsigned flags = in.byte(), sizes = in.byte(), where = in.byte();
  tree.convention = flags & 1u ? Convention::node : Convention::cell;
  tree.float_precision = (flags & 2u) != 0;
  constexpr std::array<std::array<unsigned, 3>, 3> fixed{{{12, 7, 3}, {4, 2, 1}, {5, 3, 1}}};
  if ((flags >> 2 & 3u) < 3) {
    tree.log2 = fixed[flags >> 2 & 3u];
  } else {
    const unsigned leaf = 1 + sizes % 3, node = leaf + 1 + sizes / 3 % 4;
    tree.log2 = {node + 1 + sizes / 12 % 5, node, leaf};
  }
  constexpr std::array<std::int64_t, 4> anchors{0, -(std::int64_t{1} << 20) - 3,
                                                std::numeric_limits<std::int32_t>::max(),
                                                std::numeric_limits<std::int32_t>::min()};
  const std::int32_t anchor = detail::clamp_to_int32(anchors[where % 4]);
  const int scale = std::max(0, static_cast<int>(tree.log2[0] + where / 4 % 11) - 7);
  const unsigned clusters = 1 + in.byte() % 3, voxels = 1 + in.byte() % 16, tiles = in.byte() % 8,
                 rays = 1 + in.byte() % 4;
  std::vector<Index3> centres;
  for (unsigned c = 0; c < 3; ++c) {
    const Index3 centre = detail::offset_by({anchor, anchor, anchor}, in, scale);
    if (c < clusters) centres.push_back(centre);
  }
  for (unsigned i = 0; i < voxels; ++i) {
    const Index3& centre = centres[in.byte() % clusters];
    tree.voxels.push_back(detail::offset_by(centre, in, 0));
  }
  for (unsigned i = 0; i < tiles; ++i) {
    const unsigned b = in.byte(), k = b % 3;
    const Index3& centre = centres[b / 3 % clusters];
    tree.tiles.push_back(
        {static_cast<int>(k), detail::offset_by(centre, in, std::max(0, static_cast<int>(tree.log2[k]) - 4))});
  }
  const auto ray_of = [&](auto zero) {
    using T = decltype(zero);
    const unsigned r = in.byte();
    Ray<T> ray;
    ray.origin = detail::point<T>(in, centres, r & 1u);
    const std::array<T, 3> d = detail::point<T>(in, centres, r & 2u);
    for (int a = 0; a < 3; ++a)
      ray.direction[a] = r & 2u ? static_cast<T>(static_cast<double>(d[a]) - ray.origin[a]) : d[a];
    ray.t0 = r & 4u ? -std::numeric_limits<T>::infinity() : read_value<T>(in);
    ray.t1 = r & 8u ? std::numeric_limits<T>::infinity() : read_value<T>(in);
    return ray;
  };
  for (unsigned i = 0; i < rays; ++i) {
    if (tree.float_precision)
      visit(tree, ray_of(0.0f));
    else
      visit(tree, ray_of(0.0));
  }
}

}  // namespace celldda::fuzz
