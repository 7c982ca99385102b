// Ray hits on points stored in cells (contract section 13): the first hit, every hit in order,
// any hit. The walk is grown_cells.hpp's (its claims are why no hit is missed, no point is
// tested twice and the first hit may stop early); every decision about a ball is
// sphere_hit.hpp's, exact.
//
// A point scene is what a grid adapter builds once (celldda_openvdb/point_hits.hpp for
// OpenVDB's PointIndexGrid):
//   - a reach view: a tree view (tree/tree_view.hpp) whose active voxels include every cell
//     within `reach` of a nonempty bucket (for ball lists, ball_lists.hpp, a reach of zero
//     and the listing cells);
//   - buckets B with a cursor, `B::cursor() const`, returning an object (or a const reference
//     to one) with
//       template <class F> bool for_each_point(const Index3& cell, F&& f);
//     calling f(std::uint64_t id, const Sphere& ball) for each point bucketed in `cell` (the
//     ball in world coordinates), stopping and returning false when f returns false. Each query
//     takes its own cursor, which may cache what it looked up last (an OpenVDB ValueAccessor):
//     the buckets themselves stay read-only. A cursor may also start fetching a cell's contents
//     ahead of its lookup (look_ahead.hpp's optional prefetch_cell and prefetch_contents);
//   - the axis-aligned map of the cells (voxel n's world box is index-space [n - 1/2, n + 1/2))
//     and the reach of grown_cells.hpp's Claim 1;
//   - the walk (CellWalk): the reach view's active cells through its hierarchy, or, where its
//     active box is mostly full, every cell of the ray in that box without descents. The claims
//     hold for both: each asks only that the cells of a run of the flat list inside the reach
//     view come one after another, the run's first after a cell outside it.
// The queries keep no state between calls and the scene is read-only, so many threads may
// query one scene at once.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <optional>
#include <type_traits>
#include <vector>

#include "celldda/exact/ieee.hpp"
#include "celldda/points/grown_cells.hpp"
#include "celldda/points/look_ahead.hpp"
#include "celldda/points/sphere_hit.hpp"
#include "celldda/ray.hpp"
#include "celldda/ray_error.hpp"
#include "celldda/world/world_tree.hpp"

namespace celldda::points {

/// Which cells a point query passes to its lookup. Either way every cell of the ray that the
/// reach view holds is passed, in the flat list's order, with no other cell between two
/// consecutive cells of a run of held cells, which is all that grown_cells.hpp's Claims 2 and 3
/// and ball_lists.hpp's Claims B and C ask of the walk: the answers are the same.
enum class CellWalk : std::uint8_t {
  tree,  ///< the reach view's hierarchy: its active cells only, the empty blocks skipped
  flat,  ///< every cell of the flat list within the reach view's active box (tree::for_each_cell):
         ///< faster where that box is mostly full, as no descent is paid
};

/// What a point query walks: see the header comment. The views must outlive it.
template <class ReachView, class Buckets>
struct PointScene {
  const ReachView& reach_view;
  const Buckets& buckets;
  world::AxisMap map;
  std::array<std::int64_t, 3> reach{};
  CellWalk walk = CellWalk::tree;
};

/// One ray's hit on one point.
struct PointHit {
  std::uint64_t id = 0;       ///< the point's index
  double t = 0;               ///< the entry time, correctly rounded (contract section 12)
  bool inside_at_t0 = false;  ///< the ray starts in the ball: t == t0
  Sphere ball;                ///< the point's ball, world coordinates
  /// RN(o + t d) per axis and the unit vector from the centre towards it: rounded, for
  /// shading, not exact. For a ball of radius 0 (or a position on the centre) the normal is
  /// -d / |d|.
  std::array<double, 3> position{};
  std::array<double, 3> normal{};
};

/// How a query went.
struct PointQueryStatus {
  SphereError ray_error = SphereError::none;  ///< the ray outside section 12's domain
  RayError walk_error = RayError::none;       ///< the reach view's walk refused the ray
  SphereError point_error = SphereError::none;  ///< a bucket's ball outside the domain: stops
  bool stopped = false;                       ///< the sink asked to stop
  std::uint64_t cells_looked_into = 0;        ///< bucket lookups
  std::uint64_t points_tested = 0;            ///< balls tested against the ray

  bool ok() const {
    return ray_error == SphereError::none && walk_error == RayError::none &&
           point_error == SphereError::none;
  }
};

/// The PointHit of a ball that sphere_entry() says the ray hits (`entry`), with its shading
/// position and normal.
inline PointHit point_hit_of(const Ray<double>& ray, std::uint64_t id, const Sphere& ball,
                         const SphereEntry& entry) {
  PointHit hit;
  hit.id = id;
  hit.t = entry.t;
  hit.inside_at_t0 = entry.inside_at_t0;
  hit.ball = ball;
  std::array<double, 3> away{};
  double length2 = 0;
  for (int a = 0; a < 3; ++a) {
    hit.position[a] = std::fma(entry.t, ray.direction[a], ray.origin[a]);
    away[a] = hit.position[a] - ball.center[a];
    length2 += away[a] * away[a];
  }
  if (!(length2 > 0)) {
    length2 = 0;
    for (int a = 0; a < 3; ++a) {
      away[a] = -ray.direction[a];
      length2 += away[a] * away[a];
    }
  }
  const double length = std::sqrt(length2);
  for (int a = 0; a < 3; ++a) hit.normal[a] = away[a] / length;
  return hit;
}

namespace detail {

// Exact order of two hits on one ray: entry time, then point index.
inline bool before(const Ray<double>& ray, const PointHit& a, const PointHit& b,
                   SphereCounts* counts) {
  const SphereEntry ea{SphereError::none, true, a.inside_at_t0, a.t};
  const SphereEntry eb{SphereError::none, true, b.inside_at_t0, b.t};
  const int order = compare_entries(ray, a.ball, ea, b.ball, eb, counts);
  return order < 0 || (order == 0 && a.id < b.id);
}

// The walk: for each cell the reach view reports, before_cell(t_enter) (false: stop here, the
// answer is final), then on_hit(hit) for each ball of the newly looked-into buckets that the
// ray meets (false: stop). Each ball is tested against the ray's segment up to
// segment_end(), at most t1 and at least t0: a query that needs no hit beyond some time (the
// first hit, once it has one) tests less.
template <class ReachView, class Buckets, class BeforeCell, class OnHit, class SegmentEnd>
PointQueryStatus walk(const PointScene<ReachView, Buckets>& scene, const Ray<double>& ray,
                      SphereCounts* counts, BeforeCell&& before_cell, OnHit&& on_hit,
                      SegmentEnd&& segment_end) {
  PointQueryStatus status;
  status.ray_error = check_sphere_query(ray, Sphere{});
  if (status.ray_error != SphereError::none) return status;
  bool has_previous = false;
  Index3 previous{};
  Ray<double> segment = ray;
  const auto test_ball = [&](std::uint64_t id, const Sphere& ball) {
    ++status.points_tested;
    segment.t1 = segment_end();  // in [t0, t1] and in the domain: the ray checked above stays so
    const SphereEntry entry = sphere_entry_of_valid_ray(segment, ball, counts);
    if (entry.error != SphereError::none) {
      status.point_error = entry.error;
      return false;
    }
    if (!entry.hit) return true;
    if (on_hit(point_hit_of(ray, id, ball, entry))) return true;
    status.stopped = true;
    return false;
  };
  decltype(auto) cursor = scene.buckets.cursor();
  const auto look = [&](const Index3& cell) {
    ++status.cells_looked_into;
    return cursor.for_each_point(cell, test_ball);
  };
  // A reach of zero (ball lists): N(c) minus N(p) is c itself, the walk's cells being distinct.
  const bool reach_zero = scene.reach == std::array<std::int64_t, 3>{0, 0, 0};
  const auto visit = [&](const Index3& cell, double t_enter) {
    if (!before_cell(t_enter)) return false;
    const bool go_on = reach_zero ? look(cell)
                                  : look_into_new_cells(cell, has_previous, previous, scene.reach, look);
    has_previous = true;
    previous = cell;
    return go_on;
  };
  const auto walk_cells = [&](auto&& take) {  // take(cell, t_enter) for each cell, in order
    return scene.walk == CellWalk::flat
               ? tree::for_each_cell(scene.reach_view, scene.map, ray, Convention::cell,
                                     [&](const Entry<double>& entry) { return take(entry.ijk, entry.t_enter); })
               : tree::for_each_active(scene.reach_view, scene.map, ray, Convention::cell, tree::Tiles::expanded,
                                       [&](const tree::ActiveEntry<double>& entry) {
                                         return take(entry.ijk, entry.t_enter);
                                       });
  };
  tree::QueryResult result;
  if (look_ahead_wanted(cursor)) {
    // Each cell visited two cells late, the cursor told of it early (look_ahead.hpp).
    LookAhead<std::remove_reference_t<decltype(cursor)>, decltype(visit)> ahead(cursor, visit);
    result = walk_cells([&](const Index3& cell, double t_enter) { return ahead.push(cell, t_enter); });
    if (result.error == RayError::none && !result.stopped) ahead.finish();
  } else {
    result = walk_cells(visit);
  }
  status.walk_error = result.error;
  return status;
}

}  // namespace detail

/// The first hit: the ball entered first, ties by the smaller point index, or nothing (also
/// when `status` says the query failed). `counts` (optional) records the decisions' paths.
///
/// Once a best hit is known, later balls are tested up to next_up(t_best) only. A ball entered
/// no later than the best, r1 <= r1_best exactly, is still found with the same entry: r1_best
/// < next_up(RN(r1_best)), since a double in (RN(x), x] would be nearer x than RN(x). One
/// entered later cannot come first. Where next_up(t_best) falls below the domain's 2^-60 in
/// magnitude, the end is 0 (t_best < 0) or 2^-60 (t_best = 0), both beyond it.
template <class ReachView, class Buckets>
std::optional<PointHit> first_hit(const PointScene<ReachView, Buckets>& scene,
                                  const Ray<double>& ray, PointQueryStatus* status = nullptr,
                                  SphereCounts* counts = nullptr) {
  std::optional<PointHit> best;
  double segment_end = ray.t1;
  const PointQueryStatus s = detail::walk(
      scene, ray, counts, [&](double t_enter) { return !(best && best->t < t_enter); },
      [&](const PointHit& hit) {
        if (best && !detail::before(ray, hit, *best, counts)) return true;
        best = hit;
        double beyond = exact::next_up(hit.t);
        if (std::fabs(beyond) < domain_min) beyond = hit.t < 0 ? 0.0 : domain_min;
        segment_end = std::min(ray.t1, beyond);
        return true;
      },
      [&] { return segment_end; });
  if (status != nullptr) *status = s;
  if (!s.ok()) return std::nullopt;
  return best;
}

/// Any hit (a shadow ray's question): the first ball found that the ray meets, or nothing.
template <class ReachView, class Buckets>
std::optional<PointHit> any_hit(const PointScene<ReachView, Buckets>& scene,
                                const Ray<double>& ray, PointQueryStatus* status = nullptr,
                                SphereCounts* counts = nullptr) {
  std::optional<PointHit> found;
  PointQueryStatus s = detail::walk(
      scene, ray, counts, [](double) { return true; },
      [&](const PointHit& hit) {
        found = hit;
        return false;
      },
      [&] { return ray.t1; });
  s.stopped = false;  // stopping at the first found is the query itself
  if (status != nullptr) *status = s;
  if (!s.ok()) return std::nullopt;
  return found;
}

/// Calls sink(const PointHit&) for every ball the ray meets, in increasing entry time, ties by
/// point index; sink returns false to stop. A hit is reported once no untested point can come
/// before it (Claim 3); until then it waits in `pending`, which the caller may reuse across
/// rays to avoid allocating (it is cleared first).
template <class ReachView, class Buckets, class Sink>
PointQueryStatus for_each_hit(const PointScene<ReachView, Buckets>& scene, const Ray<double>& ray,
                              Sink&& sink, std::vector<PointHit>& pending,
                              SphereCounts* counts = nullptr) {
  pending.clear();
  std::size_t reported = 0;  // pending[0, reported) went to the sink
  bool sink_stopped = false;
  const auto report_before = [&](double t_limit, bool all) {
    while (reported < pending.size() && (all || pending[reported].t < t_limit)) {
      if (!sink(static_cast<const PointHit&>(pending[reported++]))) {
        sink_stopped = true;
        return false;
      }
    }
    return true;
  };
  PointQueryStatus status = detail::walk(
      scene, ray, counts, [&](double t_enter) { return report_before(t_enter, false); },
      [&](const PointHit& hit) {
        std::size_t at = pending.size();
        pending.push_back(hit);
        while (at > reported && detail::before(ray, hit, pending[at - 1], counts)) {
          pending[at] = pending[at - 1];
          --at;
        }
        pending[at] = hit;
        return true;
      },
      [&] { return ray.t1; });
  if (status.ok() && !sink_stopped) report_before(0, true);
  status.stopped = sink_stopped;
  return status;
}

/// for_each_hit with its own pending list.
template <class ReachView, class Buckets, class Sink>
PointQueryStatus for_each_hit(const PointScene<ReachView, Buckets>& scene, const Ray<double>& ray,
                              Sink&& sink, SphereCounts* counts = nullptr) {
  std::vector<PointHit> pending;
  return for_each_hit(scene, ray, sink, pending, counts);
}

}  // namespace celldda::points
