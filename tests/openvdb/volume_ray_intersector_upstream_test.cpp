// OpenVDB's own TestVolumeRayIntersector.testAll, reproduced: every case of
// openvdb/openvdb/unittest/TestVolumeRayIntersector.cc at AcademySoftwareFoundation/openvdb
// commit 568538e9ecee4aa4da1735c2cbd7ad27bea1c2d1, the same grids (the dilated ones dilated as
// the intersector dilates its copy: NN_FACE, IGNORE_TILES), the same index-space rays
// (math::Ray's defaults t0 = 1e-9, t1 = DBL_MAX), node convention as OpenVDB runs them. The
// OpenVDB run here is the installed library (10.0), the test's text is the repository head's.
//
// VolumeRayIntersector::march reports the time spans of leaf nodes and active tiles, not of
// voxels. So each case checks, against times derived by hand (every one an exact double):
//   - OpenVDB's own march() or hits(), run here, within the upstream test's tolerance 1e-6;
//   - celldda's walk at leaf granularity (for_each_node: runs of leaves and active tiles),
//     exactly, which is what OpenVDB's expected values are;
//   - celldda's spans (for_each_span: runs of active voxels), exactly. These differ from
//     OpenVDB's numbers wherever a leaf holds inactive voxels on the ray: the upstream
//     expectations describe the leaves the ray meets, not the active voxels.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <deque>
#include <string>
#include <vector>

#include <openvdb/math/Ray.h>
#include <openvdb/openvdb.h>
#include <openvdb/tools/Morphology.h>
#include <openvdb/tools/RayIntersector.h>

#include "celldda_openvdb/tree_view.hpp"

namespace celldda {
namespace {

using openvdb::Coord;
using openvdb::FloatGrid;
using RayT = openvdb::math::Ray<double>;
using Vec3T = RayT::Vec3Type;

struct Times {
  double t0;
  double t1;
};

// What OpenVDB's intersector is given: the grid and its dilation count.
struct Case {
  const FloatGrid& grid;
  int dilation;
  Vec3T eye;
  Vec3T dir;
};

// The tree the intersector marches: a topology copy, dilated as its constructor does.
openvdb::FloatTree marched_tree(const Case& c) {
  openvdb::FloatTree tree(c.grid.tree(), 0.0f, openvdb::TopologyCopy());
  if (c.dilation > 0)
    openvdb::tools::dilateActiveValues(tree, c.dilation, openvdb::tools::NN_FACE, openvdb::tools::IGNORE_TILES);
  return tree;
}

Ray<double> celldda_ray(const Case& c) {
  const RayT openvdb_ray(c.eye, c.dir);  // the defaults the upstream test uses
  return {{c.eye[0], c.eye[1], c.eye[2]}, {c.dir[0], c.dir[1], c.dir[2]}, openvdb_ray.t0(), openvdb_ray.t1()};
}

std::vector<Times> openvdb_march(const Case& c) {
  openvdb::tools::VolumeRayIntersector<FloatGrid> inter(c.grid, c.dilation);
  std::vector<Times> spans;
  if (!inter.setIndexRay(RayT(c.eye, c.dir))) return spans;
  double t0 = 0, t1 = 0;
  while (inter.march(t0, t1)) spans.push_back({t0, t1});
  return spans;
}

// Runs of leaves and active tiles along the walk (the leaf granularity OpenVDB marches at): an
// inactive block ends a run, a child above the leaves neither extends nor ends one.
std::vector<Times> leaf_runs(const openvdb::FloatTree& tree, const Ray<double>& ray) {
  const vdb::TreeView<openvdb::FloatTree> view(tree);
  const unsigned leaf = view.block_log2(vdb::TreeView<openvdb::FloatTree>::depth - 1);
  std::vector<Times> runs;
  bool open = false;
  tree::for_each_node(view, ray, Convention::node, [&](const tree::NodeVisit<double>& v) {
    if (v.state == tree::NodeState::inactive) {
      open = false;
    } else if (v.state == tree::NodeState::active || v.level == leaf) {
      if (open) {
        runs.back().t1 = v.t_exit;
      } else {
        runs.push_back({v.t_enter, v.t_exit});
      }
      open = true;
    }
    return true;
  });
  return runs;
}

std::vector<Times> voxel_spans(const openvdb::FloatTree& tree, const Ray<double>& ray) {
  const vdb::TreeView<openvdb::FloatTree> view(tree);
  std::vector<Times> spans;
  tree::for_each_span(view, ray, Convention::node, [&](const tree::Span<double>& s) {
    spans.push_back({s.t_enter, s.t_exit});
    return true;
  });
  return spans;
}

std::string text(const std::vector<Times>& spans) {
  std::string s;
  char item[96];
  for (const Times& t : spans) {
    std::snprintf(item, sizeof item, " [%.17g, %.17g]", t.t0, t.t1);
    s += item;
  }
  return s.empty() ? " (none)" : s;
}

// The three views of one case: OpenVDB's march within 1e-6 (the upstream tolerance) of the
// leaf spans, celldda's leaf runs and voxel spans exactly.
void check_case(const char* name, const Case& c, const std::vector<Times>& leaves, const std::vector<Times>& voxels,
                bool openvdb_values_asserted = true) {
  const openvdb::FloatTree tree = marched_tree(c);
  const Ray<double> ray = celldda_ray(c);
  const std::vector<Times> openvdb = openvdb_march(c);
  const std::vector<Times> runs = leaf_runs(tree, ray);
  const std::vector<Times> spans = voxel_spans(tree, ray);
  std::printf("%s: OpenVDB march%s; celldda leaves%s; celldda voxel spans%s\n", name, text(openvdb).c_str(),
              text(runs).c_str(), text(spans).c_str());
  if (openvdb_values_asserted) {
    EXPECT_EQ(openvdb.size(), leaves.size()) << name;
    for (std::size_t i = 0; i < std::min(openvdb.size(), leaves.size()); ++i) {
      EXPECT_NEAR(openvdb[i].t0, leaves[i].t0, 1e-6) << name << " OpenVDB span " << i;
      EXPECT_NEAR(openvdb[i].t1, leaves[i].t1, 1e-6) << name << " OpenVDB span " << i;
    }
  }
  ASSERT_EQ(runs.size(), leaves.size()) << name << text(runs);
  for (std::size_t i = 0; i < runs.size(); ++i) {
    EXPECT_EQ(runs[i].t0, leaves[i].t0) << name << " leaf run " << i;
    EXPECT_EQ(runs[i].t1, leaves[i].t1) << name << " leaf run " << i;
  }
  ASSERT_EQ(spans.size(), voxels.size()) << name << text(spans);
  for (std::size_t i = 0; i < spans.size(); ++i) {
    EXPECT_EQ(spans[i].t0, voxels[i].t0) << name << " voxel span " << i;
    EXPECT_EQ(spans[i].t1, voxels[i].t1) << name << " voxel span " << i;
  }
}

constexpr double start = 1e-9;  // math::Delta<double>, math::Ray's default t0
const Vec3T along_x(1.0, 0.0, 0.0);
const Vec3T before_origin(-1.0, 0.0, 0.0);

// The ray x = -1 + t on y = z = 0 (the + side of those planes: voxels j = k = 0).
TEST(OpenVdbUpstreamVolumeRayIntersector, OneLeaf) {
  FloatGrid grid(0.0f);
  grid.tree().setValue(Coord(0, 0, 0), 1.0f);
  grid.tree().setValue(Coord(7, 7, 7), 1.0f);
  // Leaf [0, 8) from t = 1 to 9; the only active voxel on the ray is (0, 0, 0), x in [0, 1).
  check_case("one leaf", {grid, 0, before_origin, along_x}, {{1, 9}}, {{1, 2}});
  // Dilated by one voxel: the leaf at -8 appears (voxel (-1, 0, 0)), the ray starts inside it
  // at t0; (8, 7, 7) adds the leaf at 8. Active voxels on the ray: x = -1, 0, 1.
  check_case("one leaf, dilated", {grid, 1, before_origin, along_x}, {{start, 17}}, {{start, 3}});
}

TEST(OpenVdbUpstreamVolumeRayIntersector, OneLeafOffTheRay) {
  FloatGrid grid(0.0f);
  grid.tree().setValue(Coord(1, 1, 1), 1.0f);
  grid.tree().setValue(Coord(7, 3, 3), 1.0f);
  // The ray crosses the leaf but none of its active voxels: OpenVDB's span, no voxel span.
  check_case("leaf off the ray", {grid, 0, before_origin, along_x}, {{1, 9}}, {});
  // Dilated: (8, 3, 3) makes the leaf at 8; still no active voxel with j = k = 0.
  check_case("leaf off the ray, dilated", {grid, 1, before_origin, along_x}, {{1, 17}}, {});
}

TEST(OpenVdbUpstreamVolumeRayIntersector, TwoAdjacentLeaves) {
  FloatGrid grid(0.0f);
  grid.tree().setValue(Coord(0, 0, 0), 1.0f);
  grid.tree().setValue(Coord(8, 0, 0), 1.0f);
  grid.tree().setValue(Coord(15, 7, 7), 1.0f);
  check_case("two adjacent leaves", {grid, 0, before_origin, along_x}, {{1, 17}}, {{1, 2}, {9, 10}});
}

TEST(OpenVdbUpstreamVolumeRayIntersector, TwoAdjacentLeavesAGapAndALeaf) {
  FloatGrid grid(0.0f);
  grid.tree().setValue(Coord(0 * 8, 0, 0), 1.0f);
  grid.tree().setValue(Coord(1 * 8, 0, 0), 1.0f);
  grid.tree().setValue(Coord(3 * 8, 0, 0), 1.0f);
  grid.tree().setValue(Coord(3 * 8 + 7, 7, 7), 1.0f);
  check_case("adjacent leaves, gap, leaf", {grid, 0, before_origin, along_x}, {{1, 17}, {25, 33}},
             {{1, 2}, {9, 10}, {25, 26}});
}

// The fill of one leaf-sized box makes an active tile of the lower internal node.
FloatGrid leaves_and_a_tile() {
  FloatGrid grid(0.0f);
  grid.tree().setValue(Coord(0 * 8, 0, 0), 1.0f);
  grid.tree().setValue(Coord(1 * 8, 0, 0), 1.0f);
  grid.tree().setValue(Coord(3 * 8, 0, 0), 1.0f);
  grid.fill(openvdb::CoordBBox(Coord(4 * 8, 0, 0), Coord(4 * 8 + 7, 7, 7)), 2.0f, true);
  return grid;
}

TEST(OpenVdbUpstreamVolumeRayIntersector, LeavesAGapALeafAndAnActiveTile) {
  const FloatGrid grid = leaves_and_a_tile();
  EXPECT_EQ(grid.tree().getValueDepth(Coord(33, 1, 1)), 2);  // a tile, not a leaf
  // The tile's 8 voxels on the ray are all active: one voxel span [33, 41].
  check_case("leaves, gap, leaf, tile", {grid, 0, before_origin, along_x}, {{1, 17}, {25, 41}},
             {{1, 2}, {9, 10}, {25, 26}, {33, 41}});
}

// The upstream hits(list) cases, with std::vector and std::deque: the same spans.
template <class List>
void check_hits() {
  const FloatGrid grid = leaves_and_a_tile();
  openvdb::tools::VolumeRayIntersector<FloatGrid> inter(grid);
  ASSERT_TRUE(inter.setIndexRay(RayT(before_origin, along_x)));
  List list;
  inter.hits(list);
  ASSERT_EQ(list.size(), 2u);
  EXPECT_NEAR(list[0].t0, 1.0, 1e-6);
  EXPECT_NEAR(list[0].t1, 17.0, 1e-6);
  EXPECT_NEAR(list[1].t0, 25.0, 1e-6);
  EXPECT_NEAR(list[1].t1, 41.0, 1e-6);
  const std::vector<Times> runs = leaf_runs(grid.tree(), celldda_ray({grid, 0, before_origin, along_x}));
  ASSERT_EQ(runs.size(), list.size());
  for (std::size_t i = 0; i < runs.size(); ++i) {
    EXPECT_NEAR(list[i].t0, runs[i].t0, 1e-6);
    EXPECT_NEAR(list[i].t1, runs[i].t1, 1e-6);
  }
}
TEST(OpenVdbUpstreamVolumeRayIntersector, HitsIntoAVector) { check_hits<std::vector<RayT::TimeSpan>>(); }
TEST(OpenVdbUpstreamVolumeRayIntersector, HitsIntoADeque) { check_hits<std::deque<RayT::TimeSpan>>(); }

// "Test submitted by Jan @ GitHub": the reversed ray x = 50 - t.
TEST(OpenVdbUpstreamVolumeRayIntersector, ReversedRayFromJan) {
  FloatGrid grid(0.0f);
  grid.tree().setValue(Coord(0 * 8, 0, 0), 1.0f);
  grid.tree().setValue(Coord(1 * 8, 0, 0), 1.0f);
  grid.tree().setValue(Coord(3 * 8, 0, 0), 1.0f);
  // Leaves [24, 32) and [0, 16); voxel i spans x in [i, i + 1), met from x = i + 1.
  check_case("reversed (Jan)", {grid, 0, Vec3T(50.0, 0.0, 0.0), Vec3T(-1.0, 0.0, 0.0)}, {{18, 26}, {34, 50}},
             {{25, 26}, {41, 42}, {49, 50}});
}

// "Test submitted by Trevor @ GitHub": a face-dilated voxel, rays down z.
TEST(OpenVdbUpstreamVolumeRayIntersector, DilatedVoxelFromTrevor) {
  FloatGrid::Ptr grid = openvdb::createGrid<FloatGrid>(0.0f);
  grid->tree().setValue(Coord(0, 0, 0), 1.0f);
  openvdb::tools::dilateActiveValues(grid->tree(), 1, openvdb::tools::NN_FACE, openvdb::tools::IGNORE_TILES);
  // Column (-1, -1): no leaf there (the leaves are at 0 and at -8 on one axis only); the
  // upstream test asserts march() finds nothing, and so do both celldda views.
  check_case("Trevor, column (-1, -1)", {*grid, 0, Vec3T(-0.25, -0.25, 10.0), Vec3T(0.0, 0.0, -1.0)}, {}, {});
  // Column (0, 0): leaves z in [0, 8) and [-8, 0) (t from 2 to 18), active voxels z = 1, 0, -1
  // (t from 8 to 11). The upstream test asserts only that march() finds something.
  check_case("Trevor, column (0, 0)", {*grid, 0, Vec3T(0.75, 0.75, 10.0), Vec3T(0.0, 0.0, -1.0)}, {{2, 18}},
             {{8, 11}}, false);
  EXPECT_FALSE(openvdb_march({*grid, 0, Vec3T(0.75, 0.75, 10.0), Vec3T(0.0, 0.0, -1.0)}).empty());
}

TEST(OpenVdbUpstreamVolumeRayIntersector, FilledBoxDerivedFromTrevor) {
  FloatGrid grid(0.0f);
  grid.fill(openvdb::math::CoordBBox(Coord(-1, -1, -1), Coord(1, 1, 1)), 1.0f);
  // Column (-1, -1) now holds voxels z = -1, 0, 1 in the leaves at (-8, -8, -8) and (-8, -8, 0).
  check_case("Trevor, filled box", {grid, 0, Vec3T(-0.25, -0.25, 10.0), Vec3T(0.0, 0.0, -1.0)}, {{2, 18}}, {{8, 11}},
             false);
  EXPECT_FALSE(openvdb_march({grid, 0, Vec3T(-0.25, -0.25, 10.0), Vec3T(0.0, 0.0, -1.0)}).empty());
}

}  // namespace
}  // namespace celldda
