// The independent side of the `celldda trace --grid` and `celldda scene` tests: reads a scene's
// OpenVDB file itself (through OpenVDB, never through the library's adapters or queries) and
//   make-rays      prints seeded rays aimed at the grid's active voxels (index or world space);
//   check          compares the tool's output for those rays with the oracle's brute force
//                  (oracle/trees: the oracle's exact traversal filtered by OpenVDB's isValueOn);
//                  world rays through an axis-aligned map are traced by the oracle in world
//                  space (its own exact map, read from OpenVDB's affine matrix), through any
//                  other linear map taken to index space as OpenVDB does;
//   check-scene    checks what `celldda scene --help` promises of a kind's grids;
//   write-special  writes a rotated grid (a linear map that is not axis-aligned) and grids the
//                  tool must refuse (a frustum map, an unregistered type).
// Exit status 0 when every check holds, 1 on a difference (printed), 2 on bad input.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <limits>
#include <map>
#include <sstream>
#include <string>
#include <type_traits>
#include <vector>

#include <nanovdb/util/IO.h>
#include <nanovdb/util/OpenToNanoVDB.h>
#include <openvdb/openvdb.h>
#include <openvdb/points/PointCount.h>
#include <openvdb/points/PointDataGrid.h>
#include <openvdb/tools/PointIndexGrid.h>

#include "celldda/trace_text.hpp"
#include "celldda_oracle_trees/tree_reference.hpp"

namespace {

using celldda::Convention;
using celldda::Index3;
using celldda::oracle::trees::rounded;
using celldda::oracle::trees::TreeReference;

int usage() {
  std::fputs(
      "usage: celldda_grid_trace_check make-rays FILE GRID COUNT SEED index|world\n"
      "       celldda_grid_trace_check check FILE GRID QUERY CONVENTION PRECISION index|world RAYS OUTPUT\n"
      "         QUERY: active, active-whole, first, spans, nodes, zero-crossing\n"
      "       celldda_grid_trace_check check-scene KIND FILE SIZE\n"
      "       celldda_grid_trace_check write-special DIR\n",
      stderr);
  return 2;
}

// SplitMix64: the rays' only random source, seeded from the command line.
struct Random {
  std::uint64_t state;
  std::uint64_t next() {
    std::uint64_t z = (state += 0x9e3779b97f4a7c15ull);
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
    return z ^ (z >> 31);
  }
  double unit() { return static_cast<double>(next() >> 11) * 0x1p-53; }
};

openvdb::GridBase::Ptr read_grid(const std::string& path, const std::string& name) {
  openvdb::io::File file(path);
  file.open(false);
  openvdb::GridBase::Ptr grid = file.readGrid(name);
  file.close();
  return grid;
}

// Calls f(typed grid) for the grid types the scenes hold.
template <class F>
int visit(const openvdb::GridBase::Ptr& grid, F&& f) {
  if (auto g = openvdb::GridBase::grid<openvdb::FloatGrid>(grid)) return f(*g);
  if (auto g = openvdb::GridBase::grid<openvdb::points::PointDataGrid>(grid)) return f(*g);
  if (auto g = openvdb::GridBase::grid<openvdb::tools::PointIndexGrid>(grid)) return f(*g);
  std::fprintf(stderr, "grid type %s not checked here\n", grid->type().c_str());
  return 2;
}

// Rays through the grid's active voxels: half from a point 40 voxels away towards one active
// voxel (t in [0, 2]: through it and beyond), half from one active voxel to another (long rays
// across empty space), one in six with infinite ends; printed in %a.
template <class GridT>
int make_rays(const GridT& grid, int count, std::uint64_t seed, bool world) {
  std::vector<openvdb::Coord> voxels;
  // Active voxels, and each active tile by its origin voxel.
  for (auto v = grid.tree().cbeginValueOn(); v && voxels.size() < 100000; ++v) voxels.push_back(v.getCoord());
  if (voxels.empty()) return 2;
  Random random{seed};
  std::printf("# make-rays seed %llu\n", static_cast<unsigned long long>(seed));
  const auto pick = [&] {
    const openvdb::Coord c = voxels[random.next() % voxels.size()];
    return openvdb::Vec3d(c[0] + random.unit() - 0.5, c[1] + random.unit() - 0.5, c[2] + random.unit() - 0.5);
  };
  for (int n = 0; n < count; ++n) {
    openvdb::Vec3d from, to = pick();
    if (n % 2 == 0) {
      openvdb::Vec3d away(random.unit() - 0.5, random.unit() - 0.5, random.unit() - 0.5);
      from = to + away * (80.0 / std::max(away.length(), 1e-3));
    } else {
      from = pick();
    }
    if (world) {
      from = grid.transform().indexToWorld(from);
      to = grid.transform().indexToWorld(to);
    }
    const openvdb::Vec3d d = to - from;
    if (d == openvdb::Vec3d()) continue;
    const bool infinite = n % 6 == 5;
    std::printf("%a %a %a %a %a %a %s %s\n", from[0], from[1], from[2], d[0], d[1], d[2], infinite ? "-inf" : "0",
                infinite ? "inf" : "2");
  }
  return 0;
}

// The tool's answer to one ray: its header count and its lines, split into numbers.
struct Answer {
  std::uint64_t count = 0;
  bool truncated = false;
  std::vector<std::vector<std::string>> lines;
};

bool read_answers(const std::string& path, std::vector<Answer>& answers) {
  std::ifstream in(path);
  std::string line;
  while (std::getline(in, line)) {
    std::istringstream words(line);
    std::vector<std::string> w;
    for (std::string s; words >> s;) w.push_back(s);
    if (!w.empty() && w[0] == "ray") {
      if (w.size() < 3 || std::stoull(w[1]) != answers.size()) return false;
      answers.push_back({std::stoull(w[2]), w.size() == 4 && w[3] == "truncated", {}});
    } else {
      if (answers.empty()) return false;
      answers.back().lines.push_back(w);
    }
  }
  return true;
}

struct Checker {
  int differences = 0;
  template <class A, class B>
  void expect(const A& got, const B& want, std::uint64_t ray, const std::string& what) {
    if (got == want) return;
    if (++differences <= 20) std::cout << "ray " << ray << ": " << what << ": got " << got << ", want " << want << "\n";
  }
};

std::string coords(const Index3& v) {
  return std::to_string(v[0]) + " " + std::to_string(v[1]) + " " + std::to_string(v[2]);
}

// The oracle's exact map of an axis-aligned transform (x_a = m(3, a) + m(a, a) u_a in OpenVDB's
// row-vector affine matrix), or false for any other map.
bool exact_world_map(const openvdb::math::Transform& transform, celldda::oracle::WorldMap& map) {
  if (!transform.isLinear()) return false;
  const openvdb::Mat4d m = transform.baseMap()->getAffineMap()->getMat4();
  for (int r = 0; r < 3; ++r)
    for (int col = 0; col < 3; ++col)
      if (r != col && m(r, col) != 0) return false;
  for (int a = 0; a < 3; ++a) {
    map.scale[a] = m(a, a);
    map.translation[a] = m(3, a);
  }
  return true;
}

template <class T, class GridT>
void check_ray(const GridT& grid, const std::string& query, Convention convention, celldda::Ray<T> ray,
               const celldda::oracle::WorldMap& map, const Answer& answer, std::uint64_t n, Checker& c) {
  using TreeT = typename GridT::TreeType;
  const auto& tree = grid.tree();
  constexpr T largest = std::numeric_limits<T>::max();
  const double t0 = std::max<double>(ray.t0, -largest), t1 = std::min<double>(ray.t1, largest);
  const TreeReference<TreeT> reference(
      tree, {ray.origin[0], ray.origin[1], ray.origin[2], ray.direction[0], ray.direction[1], ray.direction[2]}, t0,
      t1, convention, map);
  const auto active = reference.active_voxels();
  // The expected lines, as text to compare word for word, with times as %a of the rounded
  // exact times (so a float time is compared as the float it is).
  std::vector<std::string> want;
  const auto time = [](const auto& exact) {
    char text[64];
    std::snprintf(text, sizeof text, "%a", static_cast<double>(rounded<T>(exact)) + 0.0);
    return std::string(text);
  };
  if (query == "active" || query == "first") {
    for (const auto& e : active) want.push_back(coords(e.ijk) + " " + time(e.t_enter) + " " + time(e.t_exit));
    if (query == "first" && want.size() > 1) want.resize(1);
  } else if (query == "active-whole") {
    // A voxel whose value OpenVDB holds above the leaves, at depth k, lies in a tile of level
    // k: its consecutive voxels of one tile are one entry.
    constexpr int depth = static_cast<int>(TreeT::RootNodeType::LEVEL);
    Index3 last_origin{};
    unsigned last_level = 0;
    std::string last_enter;
    bool in_tile = false;
    for (const auto& e : active) {
      const int value_depth = tree.getValueDepth(openvdb::Coord(e.ijk[0], e.ijk[1], e.ijk[2]));
      if (value_depth >= depth) {
        want.push_back(coords(e.ijk) + " " + time(e.t_enter) + " " + time(e.t_exit) + " 0");
        in_tile = false;
        continue;
      }
      const unsigned level = TreeReference<TreeT>::block_log2(value_depth);
      Index3 origin{};
      const std::int64_t edge = std::int64_t{1} << level;
      for (int a = 0; a < 3; ++a) {
        const std::int64_t x = e.ijk[a];
        origin[a] = static_cast<std::int32_t>((x >= 0 ? x / edge : -((-x + edge - 1) / edge)) * edge);
      }
      if (in_tile && origin == last_origin && level == last_level) {
        want.back() = coords(origin) + " " + last_enter + " " + time(e.t_exit) + " " + std::to_string(level);
      } else {
        last_enter = time(e.t_enter);
        want.push_back(coords(origin) + " " + last_enter + " " + time(e.t_exit) + " " + std::to_string(level));
      }
      last_origin = origin;
      last_level = level;
      in_tile = true;
    }
  } else if (query == "zero-crossing") {
    if constexpr (std::is_floating_point_v<typename GridT::ValueType>) {
      const auto crossing = reference.zero_crossing(active);
      if (crossing.found)
        want.push_back(coords(crossing.crossing.ijk) + " " + time(crossing.crossing.t_enter) + " " +
                       time(crossing.crossing.t_exit));
    } else {
      c.expect(std::string("a scalar grid"), std::string(grid.type()), n, "zero crossing");
      return;
    }
  } else if (query == "spans") {
    for (const auto& s : reference.spans(active)) want.push_back(time(s.t_enter) + " " + time(s.t_exit));
  } else if (query == "nodes") {
    constexpr int depth = static_cast<int>(TreeT::RootNodeType::LEVEL);
    std::array<std::vector<celldda::oracle::trees::ExactNode>, depth> levels;
    if (!reference.nodes(levels, 1000000)) {
      c.expect(std::string("cut"), std::string("whole"), n, "the reference's node lists");
      return;
    }
    // The tool prints the levels interleaved in time order; compare each level's lines.
    static const char* const states[] = {"inactive", "active", "child"};
    std::map<std::string, std::vector<std::string>> got_by_level, want_by_level;
    for (int k = 0; k < depth; ++k)
      for (const auto& node : levels[k])
        want_by_level[std::to_string(node.level)].push_back(coords(node.entry.ijk) + " " + time(node.entry.t_enter) +
                                                            " " + time(node.entry.t_exit) + " " +
                                                            std::to_string(node.level) + " " + states[node.state]);
    for (const auto& w : answer.lines) {
      std::string line;
      for (const auto& s : w) line += (line.empty() ? "" : " ") + s;
      got_by_level[w.size() == 7 ? w[5] : "?"].push_back(line);
    }
    c.expect(got_by_level.size() <= want_by_level.size(), true, n, "levels printed");
    for (const auto& [level, lines] : want_by_level) {
      const auto& got = got_by_level[level];
      c.expect(got.size(), lines.size(), n, "nodes of level " + level);
      for (std::size_t i = 0; i < std::min(got.size(), lines.size()); ++i)
        c.expect(got[i], lines[i], n, "node " + std::to_string(i) + " of level " + level);
    }
    c.expect(answer.count, answer.lines.size(), n, "header count");
    return;
  }
  c.expect(answer.truncated, false, n, "truncated");
  c.expect(answer.count, want.size(), n, "entries");
  c.expect(answer.lines.size(), want.size(), n, "lines");
  for (std::size_t i = 0; i < std::min(answer.lines.size(), want.size()); ++i) {
    std::string line;
    for (const auto& s : answer.lines[i]) line += (line.empty() ? "" : " ") + s;
    c.expect(line, want[i], n, "entry " + std::to_string(i));
  }
}

template <class GridT>
int check(const GridT& grid, const std::string& query, Convention convention, bool float_rays, bool world,
          const std::string& rays_path, const std::string& output_path) {
  std::vector<Answer> answers;
  if (!read_answers(output_path, answers)) {
    std::cout << output_path << ": not the format of contract section 11\n";
    return 1;
  }
  std::ifstream rays(rays_path);
  Checker c;
  std::uint64_t n = 0;
  std::array<double, 8> v{};
  const auto precision = float_rays ? celldda::text::Precision::float32 : celldda::text::Precision::float64;
  for (std::string line; std::getline(rays, line);) {
    if (celldda::text::parse_line(line.c_str(), precision, v) != celldda::text::LineKind::ray) continue;
    if (n >= answers.size()) {
      std::cout << "ray " << n << ": no answer\n";
      return 1;
    }
    celldda::oracle::WorldMap exact_map;  // the identity (index space) unless set for world rays
    // Another linear map: what OpenVDB's Ray::worldToIndex does, without normalising the direction.
    if (world && !exact_world_map(grid.transform(), exact_map)) {
      const auto& map = *grid.transform().baseMap();
      const openvdb::Vec3d o = map.applyInverseMap(openvdb::Vec3d(v[0], v[1], v[2]));
      const openvdb::Vec3d d = map.applyInverseJacobian(openvdb::Vec3d(v[3], v[4], v[5]));
      for (int a = 0; a < 3; ++a) {
        v[a] = o[a];
        v[3 + a] = d[a];
      }
    }
    if (float_rays)
      check_ray(grid, query, convention, celldda::text::to_ray<float>(v), exact_map, answers[n], n, c);
    else
      check_ray(grid, query, convention, celldda::text::to_ray<double>(v), exact_map, answers[n], n, c);
    ++n;
  }
  if (n != answers.size()) {
    std::cout << answers.size() << " answers for " << n << " rays\n";
    return 1;
  }
  std::cout << n << " rays, " << query << ": " << c.differences << " differences\n";
  return c.differences == 0 && n > 0 ? 0 : 1;
}

// What `celldda scene --help` says of each kind, read back from its file.
int check_scene(const std::string& kind, const std::string& path, int size) {
  openvdb::io::File file(path);
  file.open(false);
  const openvdb::GridPtrVecPtr grids = file.getGrids();
  file.close();
  Checker c;
  const auto count_tiles = [](const openvdb::FloatTree& tree, std::array<int, 4>& tiles) {
    for (auto v = tree.cbeginValueOn(); v; ++v) tiles[v.getDepth()] += !v.isVoxelValue();
  };
  if (kind == "sphere-points") {
    c.expect(grids->size(), std::size_t{1}, 0, "grids");
    const auto grid = openvdb::GridBase::grid<openvdb::points::PointDataGrid>((*grids)[0]);
    c.expect(grid != nullptr, true, 0, "a PointDataGrid");
    if (!grid) return 1;
    c.expect(openvdb::points::pointCount(grid->tree()), openvdb::Index64(8) * size * size, 0, "points");
    // Every point on the sphere of radius `size` voxels: positions are stored as voxel-local
    // floats (NullCodec), within 2^-24 of a voxel of the double position.
    double worst = 0;
    for (auto leaf = grid->tree().cbeginLeaf(); leaf; ++leaf) {
      const openvdb::points::AttributeHandle<openvdb::Vec3f> position(leaf->constAttributeArray("P"));
      for (auto index = leaf->beginIndexOn(); index; ++index) {
        const openvdb::Vec3d p = index.getCoord().asVec3d() + position.get(*index);
        worst = std::max(worst, std::abs(p.length() - size));
      }
    }
    c.expect(worst < 1e-5, true, 0, "distance from the sphere " + std::to_string(worst));
  } else if (kind == "point-clusters") {
    // The .vdb holds the PointDataGrid only (OpenVDB 10.0 cannot read a PointIndexGrid file
    // back, issue #1660); its points are the generator's, one per index of the index grid.
    c.expect(grids->size(), std::size_t{1}, 0, "grids");
    const auto points = openvdb::GridBase::grid<openvdb::points::PointDataGrid>((*grids)[0]);
    c.expect(points != nullptr, true, 0, "a PointDataGrid");
    if (!points) return 1;
    c.expect(points->getName(), std::string("cluster_points"), 0, "name");
    c.expect(openvdb::points::pointCount(points->tree()), openvdb::Index64(8 * 16) * size, 0, "points");
  } else if (kind == "fog" || kind == "near-empty" || kind == "level-set-sphere") {
    c.expect(grids->size(), std::size_t{1}, 0, "grids");
    const auto grid = openvdb::GridBase::grid<openvdb::FloatGrid>((*grids)[0]);
    c.expect(grid != nullptr, true, 0, "a FloatGrid");
    if (!grid) return 1;
    std::array<int, 4> tiles{};
    count_tiles(grid->tree(), tiles);
    if (kind == "fog") {
      c.expect(grid->getGridClass(), openvdb::GRID_FOG_VOLUME, 0, "class");
      for (int depth = 0; depth < 3; ++depth)
        c.expect(tiles[depth] > 0, true, 0, "active tiles at depth " + std::to_string(depth));
      c.expect(grid->tree().leafCount() > 0, true, 0, "leaves");
    } else if (kind == "near-empty") {
      std::vector<openvdb::Coord> origins;
      for (auto leaf = grid->tree().cbeginLeaf(); leaf; ++leaf) origins.push_back(leaf->origin());
      c.expect(origins.size(), std::size_t(size), 0, "leaves");
      bool negative = false;
      for (std::size_t i = 0; i < origins.size(); ++i) {
        negative = negative || (origins[i][0] < 0 && origins[i][1] < 0 && origins[i][2] < 0);
        for (std::size_t j = 0; j < i; ++j) {
          const openvdb::Coord d = origins[i] - origins[j];
          c.expect(std::max({std::abs(d[0]), std::abs(d[1]), std::abs(d[2])}) >= 4096, true, 0, "leaves apart");
        }
      }
      c.expect(negative, true, 0, "a leaf at negative coordinates");
      c.expect(tiles[0] + tiles[1] + tiles[2], 0, 0, "no tiles");
    } else {
      c.expect(grid->getGridClass(), openvdb::GRID_LEVEL_SET, 0, "class");
      // The zero crossing lies at `size` voxels: a voxel within half a voxel of the sphere
      // has |value| under one voxel (a sampled distance is never off by more than that).
      const double voxel = grid->voxelSize()[0];
      const openvdb::Coord on_sphere(size, 0, 0);
      c.expect(std::abs(grid->tree().getValue(on_sphere)) < voxel, true, 0, "|value| on the sphere");
    }
  } else {
    return usage();
  }
  std::cout << kind << " " << path << ": " << c.differences << " differences\n";
  return c.differences == 0 ? 0 : 1;
}

// A rotated FloatGrid (a few leaves and a tile; rotation about two axes, scale, translation),
// a frustum-mapped FloatGrid and a grid of an unregistered type (Vec4f), OpenVDB and NanoVDB.
int write_special(const std::string& dir) {
  // Background -1 and values of both signs, so that zero crossings are found.
  auto rotated = openvdb::FloatGrid::create(-1.0f);
  for (int i = -20; i < 20; i += 3) rotated->tree().setValueOn(openvdb::Coord(i, i / 2, -i), static_cast<float>(i));
  rotated->tree().addTile(1, openvdb::Coord(32, 0, 0), 2.0f, true);
  openvdb::math::Transform::Ptr transform = openvdb::math::Transform::createLinearTransform(0.3);
  transform->postRotate(0.4, openvdb::math::X_AXIS);
  transform->postRotate(-0.7, openvdb::math::Z_AXIS);
  transform->postTranslate(openvdb::Vec3d(1.5, -2.25, 0.1));
  rotated->setTransform(transform);
  rotated->setName("rotated");
  openvdb::io::File(dir + "/rotated.vdb").write(openvdb::GridCPtrVec{rotated});
  auto frustum = openvdb::FloatGrid::create(0.0f);
  frustum->tree().setValue(openvdb::Coord(1, 2, 3), 1.0f);
  frustum->setTransform(openvdb::math::Transform::createFrustumTransform(
      openvdb::BBoxd(openvdb::Vec3d(0, 0, 0), openvdb::Vec3d(10, 10, 10)), 0.5, 5, 1.0));
  frustum->setName("frustum");
  openvdb::io::File(dir + "/frustum.vdb").write(openvdb::GridCPtrVec{frustum});
  using Vec4fGrid = openvdb::Grid<openvdb::tree::Tree4<openvdb::Vec4f, 5, 4, 3>::Type>;
  if (!Vec4fGrid::isRegistered()) Vec4fGrid::registerGrid();
  auto vec4 = Vec4fGrid::create(openvdb::Vec4f(0, 0, 0, 0));
  vec4->tree().setValue(openvdb::Coord(1, 2, 3), openvdb::Vec4f(1, 2, 3, 4));
  vec4->setName("vec4");
  openvdb::io::File(dir + "/vec4.vdb").write(openvdb::GridCPtrVec{vec4});
  nanovdb::io::writeGrid(dir + "/vec4.nvdb", nanovdb::openToNanoVDB(openvdb::GridBase::Ptr(vec4)));
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  openvdb::initialize();
  if (argc < 2) return usage();
  const std::string mode = argv[1];
  try {
    if (mode == "make-rays" && argc == 7) {
      const openvdb::GridBase::Ptr grid = read_grid(argv[2], argv[3]);
      const int count = std::atoi(argv[4]);
      const std::uint64_t seed = std::strtoull(argv[5], nullptr, 10);
      const bool world = std::string(argv[6]) == "world";
      return visit(grid, [&](const auto& g) { return make_rays(g, count, seed, world); });
    }
    if (mode == "check" && argc == 10) {
      const openvdb::GridBase::Ptr grid = read_grid(argv[2], argv[3]);
      const std::string query = argv[4];
      const Convention convention = std::string(argv[5]) == "node" ? Convention::node : Convention::cell;
      const bool float_rays = std::string(argv[6]) == "float";
      const bool world = std::string(argv[7]) == "world";
      return visit(grid, [&](const auto& g) { return check(g, query, convention, float_rays, world, argv[8], argv[9]); });
    }
    if (mode == "check-scene" && argc == 5) return check_scene(argv[2], argv[3], std::atoi(argv[4]));
    if (mode == "write-special" && argc == 3) return write_special(argv[2]);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "celldda_grid_trace_check: %s\n", e.what());
    return 2;
  }
  return usage();
}
