// Test support: everything the tree queries (celldda/tree/tree_queries.hpp) say about one
// ray, gathered into one value, from the library through any tree view (index space, or world
// space through an axis map) or from a brute-force reference (set_tree_reference.hpp,
// tree_reference_answers.hpp), and the first difference between two such values, per query or
// over all, as text with every time in %a. What the tree properties, the tree fuzz target, the
// OpenVDB tree tests and the gate's tree stage compare.
#pragma once

#include <array>
#include <cstddef>
#include <cstdio>
#include <optional>
#include <string>
#include <vector>

#include "celldda/ray.hpp"
#include "celldda/ray_error.hpp"
#include "celldda/tree/tree_queries.hpp"
#include "celldda/tree/tree_view.hpp"
#include "celldda/world/world_tree.hpp"

namespace celldda::testing {

/// The answers for one ray through a tree of `Depth` levels.
template <class T, int Depth>
struct TreeAnswers {
  RayError error = RayError::none;                       ///< the rejection reason, or none
  std::vector<tree::ActiveEntry<T>> active;              ///< for_each_active, Tiles::expanded
  std::vector<tree::ActiveEntry<T>> whole;               ///< for_each_active, Tiles::whole
  std::optional<tree::ActiveEntry<T>> first;             ///< first_active
  std::vector<tree::Span<T>> spans;                      ///< for_each_span
  std::array<std::vector<tree::NodeVisit<T>>, Depth> nodes;  ///< for_each_node, per level k
  bool nodes_known = true;  ///< false: a level's list was too long to derive; nodes not compared
  int calls_before_stop = 0;  ///< entries a sink that stops at the first one receives
  bool stopped = false;       ///< whether that early stop was reported
};

/// The library's answers through `view`: for an index-space ray, or with `map` (one
/// world::AxisMap) for a world-space ray through the world overloads (world_tree.hpp).
template <class T, class View, class... Map>
TreeAnswers<T, View::depth> library_answers(const View& view, const Ray<T>& ray,
                                            Convention convention, const Map&... map) {
  static_assert(sizeof...(Map) <= 1, "at most one map");
  TreeAnswers<T, View::depth> a;
  const auto collect = [](auto& list) {
    return [&list](const auto& item) {
      list.push_back(item);
      return true;
    };
  };
  a.error = tree::for_each_active(view, map..., ray, convention, tree::Tiles::expanded, collect(a.active)).error;
  tree::for_each_active(view, map..., ray, convention, tree::Tiles::whole, collect(a.whole));
  a.first = tree::first_active(view, map..., ray, convention);
  tree::for_each_span(view, map..., ray, convention, collect(a.spans));
  tree::for_each_node(view, map..., ray, convention, [&](const tree::NodeVisit<T>& v) {
    for (int k = 0; k < View::depth; ++k)  // block sizes strictly decrease: one level matches
      if (view.block_log2(k) == v.level) a.nodes[k].push_back(v);
    return true;
  });
  a.stopped = tree::for_each_active(view, map..., ray, convention, tree::Tiles::expanded,
                                    [&](const tree::ActiveEntry<T>&) {
                                      ++a.calls_before_stop;
                                      return false;
                                    })
                  .stopped;
  return a;
}

namespace detail {

template <class T>
std::string text_of(const tree::ActiveEntry<T>& e) {
  char text[160];
  std::snprintf(text, sizeof text, "%d %d %d %a %a level %u", e.ijk[0], e.ijk[1], e.ijk[2],
                double(e.t_enter), double(e.t_exit), e.level);
  return text;
}

template <class T>
std::string text_of(const tree::Span<T>& s) {
  char text[96];
  std::snprintf(text, sizeof text, "%a %a", double(s.t_enter), double(s.t_exit));
  return text;
}

template <class T>
std::string text_of(const tree::NodeVisit<T>& v) {
  char text[160];
  std::snprintf(text, sizeof text, "%d %d %d %a %a level %u state %d", v.origin[0], v.origin[1],
                v.origin[2], double(v.t_enter), double(v.t_exit), v.level, int(v.state));
  return text;
}

// Times compare as values: the exact time 0 has no sign (contract section 9's one freedom).
template <class T>
bool same(const tree::ActiveEntry<T>& a, const tree::ActiveEntry<T>& b) {
  return a.ijk == b.ijk && a.level == b.level && a.t_enter == b.t_enter && a.t_exit == b.t_exit;
}
template <class T>
bool same(const tree::Span<T>& a, const tree::Span<T>& b) {
  return a.t_enter == b.t_enter && a.t_exit == b.t_exit;
}
template <class T>
bool same(const tree::NodeVisit<T>& a, const tree::NodeVisit<T>& b) {
  return a.origin == b.origin && a.level == b.level && a.state == b.state &&
         a.t_enter == b.t_enter && a.t_exit == b.t_exit;
}

template <class Item>
std::string list_difference(const char* what, const std::vector<Item>& got,
                            const std::vector<Item>& want) {
  const std::size_t n = got.size() > want.size() ? got.size() : want.size();
  for (std::size_t i = 0; i < n; ++i) {
    if (i < got.size() && i < want.size() && same(got[i], want[i])) continue;
    char head[128];
    std::snprintf(head, sizeof head, "%s: item %zu of %zu (expected %zu):", what, i, got.size(),
                  want.size());
    return std::string(head) + "\n  got      " + (i < got.size() ? text_of(got[i]) : "(none)") +
           "\n  expected " + (i < want.size() ? text_of(want[i]) : "(none)");
  }
  return "";
}

}  // namespace detail

/// The queries a TreeAnswers holds, each compared on its own by query_difference.
enum class Query {
  active,  ///< for_each_active, tiles expanded, with the rejection and the early stop
  whole,   ///< for_each_active, Tiles::whole
  first,   ///< first_active
  spans,   ///< for_each_span
  nodes,   ///< for_each_node, every level (when the reference knows them)
};

/// Every query, in the order first_difference compares them.
inline constexpr std::array<Query, 5> all_queries = {Query::active, Query::whole, Query::first,
                                                     Query::spans, Query::nodes};

/// The query's name, as reports print it.
inline const char* query_name(Query query) {
  switch (query) {
    case Query::active: return "active";
    case Query::whole: return "active-whole";
    case Query::first: return "first";
    case Query::spans: return "spans";
    case Query::nodes: return "nodes";
  }
  return "?";
}

/// "" when `got` and `expected` agree on `query` (the nodes only when `expected` knows them),
/// else the first difference: the query, the item's place and both items in %a.
template <class T, int Depth>
std::string query_difference(Query query, const TreeAnswers<T, Depth>& got,
                             const TreeAnswers<T, Depth>& expected) {
  switch (query) {
    case Query::active: {
      if (got.error != expected.error)
        return std::string("error: got '") + describe(got.error) + "', expected '" +
               describe(expected.error) + "'";
      const std::string d = detail::list_difference("active voxels", got.active, expected.active);
      if (!d.empty() || (got.calls_before_stop == expected.calls_before_stop &&
                         got.stopped == expected.stopped))
        return d;
      return "early stop: " + std::to_string(got.calls_before_stop) + " entries, stopped " +
             std::to_string(got.stopped) + "; expected " +
             std::to_string(expected.calls_before_stop) + ", stopped " +
             std::to_string(expected.stopped);
    }
    case Query::whole: return detail::list_difference("whole tiles", got.whole, expected.whole);
    case Query::first: {
      const auto as_list = [](const std::optional<tree::ActiveEntry<T>>& e) {
        return e ? std::vector<tree::ActiveEntry<T>>{*e} : std::vector<tree::ActiveEntry<T>>{};
      };
      return detail::list_difference("first active", as_list(got.first), as_list(expected.first));
    }
    case Query::spans: return detail::list_difference("spans", got.spans, expected.spans);
    case Query::nodes: {
      std::string d;
      for (int k = 0; k < Depth && d.empty() && expected.nodes_known; ++k) {
        const std::string what = "nodes of level " + std::to_string(k);
        d = detail::list_difference(what.c_str(), got.nodes[k], expected.nodes[k]);
      }
      return d;
    }
  }
  return "unknown query";
}

/// "" when `got` and `expected` agree on every query, else the first query's difference.
template <class T, int Depth>
std::string first_difference(const TreeAnswers<T, Depth>& got,
                             const TreeAnswers<T, Depth>& expected) {
  for (Query query : all_queries) {
    std::string d = query_difference(query, got, expected);
    if (!d.empty()) return d;
  }
  return "";
}

}  // namespace celldda::testing
