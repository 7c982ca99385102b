// The queries a renderer asks of a tree, each a thin visitor over TreeDDA (tree_dda.hpp), so
// each has its times bit for bit from the flat exact level-0 traversal of the same ray (that
// header's invariant). Each sink returns false to stop early; no query allocates. The queries
// of active voxels, first hit and spans read active entries only, so they clip to the active
// voxels' box (Clip::active_bounds) and skip the blocks outside it; the nodes query clips to
// the tree's bounds, as its answer is defined (contract section 9). The same
// queries for world-space rays are in world/world_tree.hpp.
#pragma once

#include <optional>

#include "celldda/ray.hpp"
#include "celldda/ray_error.hpp"
#include "celldda/tree/instant.hpp"
#include "celldda/tree/tree_dda.hpp"
#include "celldda/tree/tree_view.hpp"

namespace celldda::tree {

/// How a query ended.
struct QueryResult {
  RayError error = RayError::none;  ///< why nothing was traced, or none
  bool stopped = false;             ///< the sink asked to stop before the end
};

namespace detail {

// A visitor that forwards one kind of event and ignores the others.
template <class T, class OnActive, class OnNode, class OnGap>
struct Forward {
  OnActive on_active;
  OnNode on_node;
  OnGap on_gap;
  bool active(const ActiveEntry<T>& e) { return on_active(e); }
  bool node(const NodeVisit<T>& v) { return on_node(v); }
  bool gap() { return on_gap(); }
};

template <class T, class View, class LineT, class OnActive, class OnNode, class OnGap>
QueryResult run_query(const View& view, const Ray<T>& ray, Convention convention,
                      const LineT& line, Tiles tiles, Clip clip, OnActive on_active,
                      OnNode on_node, OnGap on_gap) {
  TreeDDA<T, View, LineT> dda(view, ray, convention, tiles, line, clip);
  Forward<T, OnActive, OnNode, OnGap> visitor{on_active, on_node, on_gap};
  QueryResult result;
  result.error = dda.error();
  result.stopped = !dda.run(visitor);
  return result;
}

// The queries on any lattice line (Line or world::WorldLine): the public functions below and
// their world-space overloads forward here.

template <class T, class View, class LineT, class Sink>
QueryResult for_each_active(const View& view, const Ray<T>& ray, Convention convention,
                            const LineT& line, Tiles tiles, Sink&& sink) {
  return run_query(
      view, ray, convention, line, tiles, Clip::active_bounds,
      [&](const ActiveEntry<T>& e) { return sink(e); },
      [](const NodeVisit<T>&) { return true; }, [] { return true; });
}

template <class T, class View, class LineT>
std::optional<ActiveEntry<T>> first_active(const View& view, const Ray<T>& ray,
                                           Convention convention, const LineT& line,
                                           RayError* error) {
  std::optional<ActiveEntry<T>> first;
  const QueryResult result = detail::for_each_active(
      view, ray, convention, line, Tiles::expanded, [&](const ActiveEntry<T>& e) {
        first = e;
        return false;
      });
  if (error != nullptr) *error = result.error;
  return first;
}

template <class T, class View, class LineT, class Sink>
QueryResult for_each_span(const View& view, const Ray<T>& ray, Convention convention,
                          const LineT& line, Sink&& sink) {
  std::optional<Span<T>> open;
  const auto close = [&] {
    const bool go_on = !open || sink(static_cast<const Span<T>&>(*open));
    open.reset();
    return go_on;
  };
  QueryResult result = run_query(
      view, ray, convention, line, Tiles::whole, Clip::active_bounds,
      [&](const ActiveEntry<T>& e) {
        if (open) {
          open->t_exit = e.t_exit;
        } else {
          open = Span<T>{e.t_enter, e.t_exit};
        }
        return true;
      },
      [](const NodeVisit<T>&) { return true; }, close);
  if (!result.stopped) result.stopped = !close();
  return result;
}

template <class T, class View, class LineT, class Sink>
QueryResult for_each_cell(const View& view, const Ray<T>& ray, Convention convention,
                          const LineT& line, Sink&& sink) {
  TreeDDA<T, View, LineT> dda(view, ray, convention, Tiles::expanded, line, Clip::active_bounds);
  QueryResult result;
  result.error = dda.error();
  result.stopped = !dda.run_cells(sink);
  return result;
}

template <class T, class View, class LineT, class Sink>
QueryResult for_each_node(const View& view, const Ray<T>& ray, Convention convention,
                          const LineT& line, Sink&& sink) {
  return run_query(
      view, ray, convention, line, Tiles::whole, Clip::tree_bounds,
      [](const ActiveEntry<T>&) { return true; },
      [&](const NodeVisit<T>& v) { return sink(v); }, [] { return true; });
}

}  // namespace detail

/// Calls sink(const ActiveEntry<T>&) for every active voxel the ray passes, in order, with its
/// exact enter and exit times; with Tiles::whole an active tile is one entry with its level.
template <class T, class View, class Sink>
QueryResult for_each_active(const View& view, const Ray<T>& ray, Convention convention,
                            Tiles tiles, Sink&& sink) {
  return detail::for_each_active(view, ray, convention, Line::of(ray, convention), tiles, sink);
}

/// The first active voxel the ray passes and its entry time, or nothing (also for a rejected
/// ray: `error` says so).
template <class T, class View>
std::optional<ActiveEntry<T>> first_active(const View& view, const Ray<T>& ray,
                                           Convention convention, RayError* error = nullptr) {
  return detail::first_active(view, ray, convention, Line::of(ray, convention), error);
}

/// Calls sink(const Span<T>&) for every maximal time interval the ray spends in active space,
/// in order (tree_view.hpp's Span). A span is reported once the first inactive entry after it
/// (or the end) is reached.
template <class T, class View, class Sink>
QueryResult for_each_span(const View& view, const Ray<T>& ray, Convention convention,
                          Sink&& sink) {
  return detail::for_each_span(view, ray, convention, Line::of(ray, convention), sink);
}

/// Calls sink(const Entry<T>&) for every cell of the flat list (contract section 3) from the
/// first to the last voxel of the active voxels' box that the ray passes, active or not, in
/// order (TreeDDA::run_cells): the walk of a caller that looks its cells up itself in a dense
/// tree, where descending costs more than it skips.
template <class T, class View, class Sink>
QueryResult for_each_cell(const View& view, const Ray<T>& ray, Convention convention,
                          Sink&& sink) {
  return detail::for_each_cell(view, ray, convention, Line::of(ray, convention), sink);
}

/// Calls sink(const NodeVisit<T>&) for every block the traversal examines at every tree level,
/// in order: children it descends into, active tiles, and inactive or absent blocks it passes.
template <class T, class View, class Sink>
QueryResult for_each_node(const View& view, const Ray<T>& ray, Convention convention,
                          Sink&& sink) {
  return detail::for_each_node(view, ray, convention, Line::of(ray, convention), sink);
}

}  // namespace celldda::tree
