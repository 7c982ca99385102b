// Seed mode is OpenVDB's recipe bit for bit: on every ray, the same entries (cells, t_enter,
// t_exit, zero-length ones and ties included) as the real openvdb::math::DDA driven through
// the peers' adapter, on the origin + 1/2 in the ray's precision (cell convention) and on the
// ray as it is (node). On a slice of the gate's corpus (every category, both precisions, the
// corpus's levels) and on hand-made ties: edges and corners, same-sign and mixed-sign.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <vector>

#include "celldda/trace_text.hpp"
#include "celldda_peers/peers.hpp"
#include "gate_corpus.hpp"
#include "support/trace_list.hpp"

namespace celldda {
namespace {

constexpr std::uint64_t cap = 4096;

// OpenVDB's int32 Coord is undefined behaviour (a float-to-int conversion or a signed overflow)
// where the recipe's rounded start point is beyond int32, or could step past it within the
// cap; seed mode clamps there instead. Those rays compare nothing about the recipe.
template <class T>
bool openvdb_is_defined(const Ray<T>& ray, Grid grid) {
  const T offset = grid.convention == Convention::cell ? T(0.5) : T(0);
  // cap steps of at most 2^7 voxels each (the corpus's largest level): 2^19 of margin.
  const double limit = 0x1p31 - 0x1p20;
  for (int a = 0; a < 3; ++a) {
    const T position = (ray.origin[a] + offset) + ray.direction[a] * ray.t0;
    if (!std::isfinite(position) || std::fabs(static_cast<double>(position)) >= limit) return false;
  }
  return true;
}

template <class T>
bool rejected_ray(const Ray<T>& ray, Grid grid) {
  return testing::trace_list(ray, grid, Mode::seed, 1).result.error != RayError::none;
}

template <class T>
testing::TracedList<T> openvdb_list(const Ray<T>& ray, Grid grid) {
  testing::TracedList<T> list;
  list.result = peers::trace_peer_with(peers::Peer::openvdb_dda, ray, grid, cap,
                                       [&](const Entry<T>& e) { list.entries.push_back(e); });
  return list;
}

// Bitwise: -0 and +0 differ, NaN equals the same NaN.
template <class T>
bool same_bits(T a, T b) {
  return std::memcmp(&a, &b, sizeof a) == 0;
}

template <class T>
::testing::AssertionResult same_as_openvdb(const Ray<T>& ray, Grid grid) {
  const testing::TracedList<T> seed = testing::trace_list(ray, grid, Mode::seed, cap);
  const testing::TracedList<T> vdb = openvdb_list(ray, grid);
  bool same = seed.result.error == vdb.result.error && seed.result.truncated == vdb.result.truncated &&
              seed.entries.size() == vdb.entries.size();
  for (std::size_t i = 0; same && i < seed.entries.size(); ++i)
    same = seed.entries[i].ijk == vdb.entries[i].ijk && same_bits(seed.entries[i].t_enter, vdb.entries[i].t_enter) &&
           same_bits(seed.entries[i].t_exit, vdb.entries[i].t_exit);
  if (same) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure() << "ray " << testing::ray_text(ray) << " ("
                                       << (grid.convention == Convention::cell ? "cell" : "node") << ", level "
                                       << grid.level << ")\nseed mode:\n"
                                       << testing::to_text(seed.entries) << "openvdb::math::DDA:\n"
                                       << testing::to_text(vdb.entries);
}

TEST(SeedIsOpenVdb, GateCorpusSlice) {
  constexpr std::uint64_t corpus_seed = 20261213, rays = 20000;
  std::uint64_t compared = 0, undefined = 0, failures = 0;
  std::vector<int> per_category(gate::category_count, 0);
  for (std::uint64_t i = 0; i < rays && failures < 5; ++i) {
    const gate::CorpusRay corpus = gate::corpus_ray(corpus_seed, i);
    const bool is_float = corpus.precision == text::Precision::float32;
    const bool defined = is_float ? openvdb_is_defined(text::to_ray<float>(corpus.values), corpus.grid)
                                  : openvdb_is_defined(text::to_ray<double>(corpus.values), corpus.grid);
    // A rejected ray is rejected before either runs: its rejection is still compared.
    const bool rejected = is_float ? rejected_ray(text::to_ray<float>(corpus.values), corpus.grid)
                                   : rejected_ray(text::to_ray<double>(corpus.values), corpus.grid);
    if (!defined && !rejected) {
      ++undefined;
      continue;
    }
    const ::testing::AssertionResult same = is_float ? same_as_openvdb(text::to_ray<float>(corpus.values), corpus.grid)
                                                     : same_as_openvdb(text::to_ray<double>(corpus.values), corpus.grid);
    EXPECT_TRUE(same) << "corpus seed " << corpus_seed << ", ray " << i << " (" << gate::category_name(corpus.category)
                      << ", " << (is_float ? "float" : "double") << ")";
    failures += same ? 0 : 1;
    ++compared;
    ++per_category[static_cast<int>(corpus.category)];
  }
  // The slice must reach every corpus category, and skip only a few rays. Not a tolerance on
  // any answer: a bound on how much the comparison may leave out. 13 of the 20,000 are skipped
  // today (only starts or ends beyond int32); 1 in 20 leaves room for corpus changes while a
  // skip test grown to hide real differences would cross it.
  for (int c = 0; c < gate::category_count; ++c) {
    if (static_cast<gate::Category>(c) == gate::Category::case_file) continue;
    EXPECT_GT(per_category[c], 100) << gate::category_name(static_cast<gate::Category>(c));
  }
  EXPECT_LT(undefined, rays / 20) << "rays where OpenVDB's Coord would overflow";
  std::printf("compared %llu rays with openvdb::math::DDA, %llu skipped (undefined in OpenVDB)\n",
              (unsigned long long)compared, (unsigned long long)undefined);
}

// Rays through edges and corners at exact ties, in every sign pattern, from origins on the
// node lattice, the cell lattice and between; both conventions, levels 0 and 3.
template <class T>
void check_ties() {
  const T origins[] = {T(0), T(0.5), T(0.25), T(-1.5), T(3)};
  const T directions[][3] = {{1, 1, 0},  {1, -1, 0}, {-1, 1, 0}, {-1, -1, 0}, {1, 1, 1},   {1, -1, 1},
                             {-1, 1, -1}, {1, 0, -1}, {0, -1, 1}, {2, 2, 2},   {1, -1, -1}, {-1, -1, -1},
                             {T(0.5), T(-0.5), 1}};
  int checked = 0;
  for (Convention convention : {Convention::cell, Convention::node})
    for (unsigned level : {0u, 3u})
      for (T o : origins)
        for (const auto& d : directions) {
          const Ray<T> ray{{o, o, o}, {d[0], d[1], d[2]}, T(0), T(20)};
          EXPECT_TRUE(same_as_openvdb(ray, Grid{convention, level}));
          ++checked;
        }
  EXPECT_EQ(checked, 2 * 2 * 5 * 13);
}

TEST(SeedIsOpenVdb, TiesDouble) { check_ties<double>(); }
TEST(SeedIsOpenVdb, TiesFloat) { check_ties<float>(); }

}  // namespace
}  // namespace celldda
