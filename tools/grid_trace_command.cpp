#include "grid_trace_command.hpp"

#include <array>
#include <cerrno>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <nanovdb/NanoVDB.h>
#include <openvdb/openvdb.h>
#include <openvdb/points/PointDataGrid.h>
#include <openvdb/tools/PointIndexGrid.h>

#include "celldda/ray_error.hpp"
#include "celldda/trace_text.hpp"
#include "celldda/tree/tree_queries.hpp"
#include "celldda/tree/zero_crossing.hpp"
#include "celldda/world/world_tree.hpp"
#include "celldda_nanovdb/tree_view.hpp"
#include "celldda_nanovdb/world.hpp"
#include "celldda_openvdb/tree_view.hpp"
#include "celldda_openvdb/world.hpp"
#include "grid_file.hpp"
#include "line_reader.hpp"
#include "ray_input.hpp"

namespace celldda::tool {

const char* const grid_trace_usage =
    "usage: celldda trace --grid FILE [--grid-name NAME] [--world]\n"
    "                     [--active | --first | --spans | --nodes | --zero-crossing]\n"
    "                     [--tiles expanded|whole] [--convention cell|node]\n"
    "                     [--precision double|float] [--max-cells N] [file...]\n"
    "\n"
    "Traces the rays (the input format above; t0 may be -inf, t1 inf) through one grid of\n"
    "FILE, an OpenVDB (.vdb) or NanoVDB (.nvdb) file, with the exact tree queries, and\n"
    "prints for ray n 'ray n m' ('ray n m truncated' when cut at --max-cells) and m lines\n"
    "(contract section 11), or 'error n <reason>':\n"
    "  --active         every active voxel passed, in order: 'i j k t_enter t_exit'\n"
    "                   (the default); with --tiles whole an active tile is one entry and\n"
    "                   every line ends with the level L (log2 of the edge, 0 for a voxel):\n"
    "                   'i j k t_enter t_exit L'\n"
    "  --first          the first active voxel and its entry time: 'ray n 1' and\n"
    "                   'i j k t_enter t_exit', or 'ray n 0'\n"
    "  --spans          the maximal intervals in active space: 't_enter t_exit'\n"
    "  --nodes          every block the walk examines, in time order, every tree level:\n"
    "                   'i j k t_enter t_exit L child|active|inactive' (L: log2 of its edge)\n"
    "  --zero-crossing  the first zero crossing of a level set (contract section 9): the\n"
    "                   first active voxel whose value's sign is opposite to the value\n"
    "                   where the ray starts: 'ray n 1' and 'i j k t_enter t_exit', or\n"
    "                   'ray n 0' (none, or a start value of +-0 or NaN); scalar grids only\n"
    "  --grid-name NAME the grid to trace; needed when FILE holds several (the message\n"
    "                   lists them)\n"
    "  --world          the rays are in world space. An axis-aligned map (scale and\n"
    "                   translation): traced exactly in world space, each voxel's world box\n"
    "                   from the map in real arithmetic (contract section 10). Another\n"
    "                   linear map: each ray is taken to index space as the grid's library\n"
    "                   does (in double, the direction not normalised; t0, t1 kept) and\n"
    "                   exactness holds for that index-space ray. A frustum is refused.\n"
    "Without --world the rays are in index space and the grid's transform is not used.\n"
    "Grid types: OpenVDB Float, Double, Int32, Int64, Bool, Mask, Vec3f, Vec3d, Vec3i,\n"
    "PointIndex and PointData grids (level sets and fog volumes among them); NanoVDB float,\n"
    "double, int32, int64, Vec3f, Vec3d, Mask, bool, uint32 (point grids), Fp4, Fp8, Fp16,\n"
    "FpN. Exit status: 0 every ray traced whole, 1 any rejected, cut or unreadable, 2 bad\n"
    "arguments, or a file, grid name, grid type or map that cannot be traced (nothing is\n"
    "printed on standard output then).\n";

namespace {

enum class Query { active, first, spans, nodes, zero_crossing };

struct GridTraceOptions {
  std::string grid_path;
  std::optional<std::string> grid_name;  // none: the file's only grid
  bool world = false;
  Query query = Query::active;
  tree::Tiles tiles = tree::Tiles::expanded;
  Convention convention = Convention::cell;
  text::Precision precision = text::Precision::float64;
  std::uint64_t max_cells = 1000000;
  std::vector<std::string> inputs;
};

int fail(const std::string& message) {
  std::fprintf(stderr, "celldda trace: %s\n", message.c_str());
  return 2;
}

int bad_arguments(const std::string& message) {
  std::fprintf(stderr, "celldda trace: %s\ntry 'celldda trace --help'\n", message.c_str());
  return 2;
}

// Fills `options`; returns -1 to go on, or the exit status to stop with.
int parse_arguments(int argc, char** argv, GridTraceOptions& options) {
  bool only_files = false;
  int queries = 0;
  for (int i = 0; i < argc; ++i) {
    std::string arg = argv[i];
    if (only_files || arg == "-" || arg.rfind("-", 0) != 0) {
      options.inputs.push_back(arg);
      continue;
    }
    if (arg == "--") {
      only_files = true;
      continue;
    }
    const struct {
      const char* flag;
      Query query;
    } query_flags[] = {{"--active", Query::active},
                       {"--first", Query::first},
                       {"--spans", Query::spans},
                       {"--nodes", Query::nodes},
                       {"--zero-crossing", Query::zero_crossing}};
    bool is_query = false;
    for (const auto& q : query_flags)
      if (arg == q.flag) {
        options.query = q.query;
        is_query = true;
      }
    if (is_query) {
      ++queries;
      continue;
    }
    if (arg == "--world") {
      options.world = true;
      continue;
    }
    std::string value;
    const std::size_t equals = arg.find('=');
    if (equals != std::string::npos) {
      value = arg.substr(equals + 1);
      arg.resize(equals);
    } else if (arg == "--grid" || arg == "--grid-name" || arg == "--tiles" || arg == "--convention" ||
               arg == "--precision" || arg == "--max-cells") {
      if (i + 1 == argc) return bad_arguments("missing value for " + arg);
      value = argv[++i];
    } else if (arg == "--mode" || arg == "--level") {
      return bad_arguments(arg + " does not go with --grid: tree queries are exact, voxel level");
    } else {
      return bad_arguments("unknown option " + arg);
    }
    if (arg == "--grid") {
      options.grid_path = value;
    } else if (arg == "--grid-name") {
      options.grid_name = value;
    } else if (arg == "--tiles") {
      if (value == "expanded") options.tiles = tree::Tiles::expanded;
      else if (value == "whole") options.tiles = tree::Tiles::whole;
      else return bad_arguments("--tiles takes expanded or whole, not " + value);
    } else if (arg == "--convention") {
      if (value == "cell") options.convention = Convention::cell;
      else if (value == "node") options.convention = Convention::node;
      else return bad_arguments("--convention takes cell or node, not " + value);
    } else if (arg == "--precision") {
      if (value == "double") options.precision = text::Precision::float64;
      else if (value == "float") options.precision = text::Precision::float32;
      else return bad_arguments("--precision takes double or float, not " + value);
    } else if (arg == "--max-cells") {
      char* end = nullptr;
      errno = 0;
      const unsigned long long n = std::strtoull(value.c_str(), &end, 10);
      if (value.empty() || value[0] < '0' || value[0] > '9' || errno != 0 || *end != '\0' || n == 0)
        return bad_arguments("--max-cells takes a positive integer, not " + value);
      options.max_cells = n;
    } else {
      return bad_arguments("unknown option " + arg);
    }
  }
  if (options.grid_path.empty()) return bad_arguments("--grid takes a file name");
  if (queries > 1) return bad_arguments("give one of --active, --first, --spans, --nodes, --zero-crossing");
  if (options.tiles == tree::Tiles::whole && options.query != Query::active)
    return bad_arguments("--tiles goes with --active only");
  if (options.inputs.empty()) options.inputs.push_back("-");
  return -1;
}

const char* state_name(tree::NodeState state) {
  switch (state) {
    case tree::NodeState::inactive: return "inactive";
    case tree::NodeState::active: return "active";
    case tree::NodeState::child: return "child";
  }
  return "?";
}

// One query's entries, each printed as its line format says.
template <class T>
void print(const GridTraceOptions& options, const tree::ActiveEntry<T>& e) {
  if (options.tiles == tree::Tiles::whole)
    std::printf("%d %d %d %a %a %u\n", e.ijk[0], e.ijk[1], e.ijk[2], e.t_enter + 0.0, e.t_exit + 0.0, e.level);
  else
    text::print_entry(stdout, e.ijk, e.t_enter, e.t_exit);
}
template <class T>
void print(const GridTraceOptions&, const tree::Span<T>& s) {
  std::printf("%a %a\n", s.t_enter + 0.0, s.t_exit + 0.0);
}
template <class T>
void print(const GridTraceOptions&, const tree::NodeVisit<T>& v) {
  std::printf("%d %d %d %a %a %u %s\n", v.origin[0], v.origin[1], v.origin[2], v.t_enter + 0.0, v.t_exit + 0.0,
              v.level, state_name(v.state));
}

// Runs the query, calling sink(entry) for each entry until it returns false: the world-space
// query through `map` when there is one, else the index-space one.
template <class T, class View, class Sink>
tree::QueryResult run_query(const View& view, const world::AxisMap* map, const Ray<T>& ray,
                            const GridTraceOptions& options, Sink&& sink) {
  const Convention c = options.convention;
  switch (options.query) {
    case Query::spans:
      return map ? tree::for_each_span(view, *map, ray, c, sink) : tree::for_each_span(view, ray, c, sink);
    case Query::nodes:
      return map ? tree::for_each_node(view, *map, ray, c, sink) : tree::for_each_node(view, ray, c, sink);
    case Query::active:
    case Query::first:
      break;
    case Query::zero_crossing: {  // the crossing voxel, if any, as the query's one entry
      if constexpr (tree::has_values_v<View>) {
        const auto crossing =
            map ? tree::first_zero_crossing(view, *map, ray, c) : tree::first_zero_crossing(view, ray, c);
        if (crossing.outcome == tree::CrossingOutcome::found) sink(crossing.crossing.entry);
        return {crossing.error};
      } else {
        return {RayError::none};  // refused before the first ray (answer_all)
      }
    }
  }
  return map ? tree::for_each_active(view, *map, ray, c, options.tiles, sink)
             : tree::for_each_active(view, ray, c, options.tiles, sink);
}

// Prints one ray's answer; true when it was answered whole. The header carries the count,
// so a first pass counts and a second prints (a long answer streams instead of being stored).
template <class T, class View>
bool answer_ray(const View& view, const world::AxisMap* map, const Ray<T>& ray, const GridTraceOptions& options,
                std::uint64_t n) {
  const bool single = options.query == Query::first || options.query == Query::zero_crossing;
  const std::uint64_t cap = single ? 1 : options.max_cells;
  std::uint64_t count = 0;
  bool more = false;
  const tree::QueryResult counted = run_query(view, map, ray, options, [&](const auto&) {
    if (count == cap) {
      more = true;
      return false;
    }
    ++count;
    return true;
  });
  if (counted.error != RayError::none) {
    text::print_error(stdout, n, describe(counted.error));
    return false;
  }
  const bool truncated = more && !single;  // --first and --zero-crossing ask for one entry
  text::print_header(stdout, n, count, truncated);
  std::uint64_t printed = 0;
  run_query(view, map, ray, options, [&](const auto& entry) {
    if (printed == count) return false;
    print(options, entry);
    ++printed;
    return true;
  });
  return !truncated;
}

// How the rays of the input are traced: in index space, or as world rays, either exactly
// through an axis-aligned map or taken to index space by the grid's library (to_index).
struct RaySpace {
  bool world = false;
  world::AxisMap exact_map;  ///< used when world and axis_aligned
  bool axis_aligned = false;
};

// Reads every ray of the inputs and answers it through `view`; to_index(world_ray, index_ray)
// is the grid library's world-to-index map of a ray (used for world rays without an
// axis-aligned map).
template <class View, class ToIndex>
int answer_all(const View& view, const GridTraceOptions& options, const RaySpace& space, ToIndex&& to_index,
               std::vector<std::unique_ptr<LineReader>>& readers) {
  if constexpr (!tree::has_values_v<View>) {
    if (options.query == Query::zero_crossing)
      return fail("--zero-crossing needs a grid of scalar values (float, double, int32, int64)");
  }
  const world::AxisMap* map = space.world && space.axis_aligned ? &space.exact_map : nullptr;
  const auto answer = [&](auto ray, std::uint64_t n) {
    if (space.world && !space.axis_aligned) {
      decltype(ray) index = ray;
      to_index(ray, index);
      ray = index;
    }
    return answer_ray(view, map, ray, options, n);
  };
  return answer_input_rays(readers, options.precision, answer);
}

// The first grid type of GridTs that `base` is, traced; -1 when it is none of them.
template <class... GridTs>
struct OpenVdbTypes {
  template <class F>
  static int visit(const openvdb::GridBase& base, F&& f) {
    int status = -1;
    ((status == -1 && base.isType<GridTs>() ? (status = f(static_cast<const GridTs&>(base))) : 0), ...);
    return status;
  }
};
using SupportedOpenVdbGrids =
    OpenVdbTypes<openvdb::FloatGrid, openvdb::DoubleGrid, openvdb::Int32Grid, openvdb::Int64Grid, openvdb::BoolGrid,
                 openvdb::MaskGrid, openvdb::Vec3SGrid, openvdb::Vec3DGrid, openvdb::Vec3IGrid,
                 openvdb::tools::PointIndexGrid, openvdb::points::PointDataGrid>;

template <class F>
int visit_nanovdb(const nanovdb::GridHandle<nanovdb::HostBuffer>& handle, F&& f) {
  switch (handle.gridMetaData()->gridType()) {
    case nanovdb::GridType::Float: return f(*handle.grid<float>());
    case nanovdb::GridType::Double: return f(*handle.grid<double>());
    case nanovdb::GridType::Int32: return f(*handle.grid<std::int32_t>());
    case nanovdb::GridType::Int64: return f(*handle.grid<std::int64_t>());
    case nanovdb::GridType::Vec3f: return f(*handle.grid<nanovdb::Vec3f>());
    case nanovdb::GridType::Vec3d: return f(*handle.grid<nanovdb::Vec3d>());
    case nanovdb::GridType::Mask: return f(*handle.grid<nanovdb::ValueMask>());
    case nanovdb::GridType::Boolean: return f(*handle.grid<bool>());
    case nanovdb::GridType::UInt32: return f(*handle.grid<std::uint32_t>());
    case nanovdb::GridType::Fp4: return f(*handle.grid<nanovdb::Fp4>());
    case nanovdb::GridType::Fp8: return f(*handle.grid<nanovdb::Fp8>());
    case nanovdb::GridType::Fp16: return f(*handle.grid<nanovdb::Fp16>());
    case nanovdb::GridType::FpN: return f(*handle.grid<nanovdb::FpN>());
    default: return -1;
  }
}

}  // namespace

int run_grid_trace(int argc, char** argv) {
  GridTraceOptions options;
  const int stop = parse_arguments(argc, argv, options);
  if (stop >= 0) return stop;
  // Everything that can fail before the first ray fails here, before any output.
  std::vector<std::unique_ptr<LineReader>> readers;
  std::string unopened;
  if (!open_inputs(options.inputs, readers, unopened)) return bad_arguments("cannot open " + unopened);
  LoadedGrid grid;
  std::string error;
  if (!load_grid(options.grid_path, options.grid_name, grid, error)) return fail(error);
  const std::string where = options.grid_path + ", grid '" + grid.name + "'";

  // The map, for world rays: exact when axis-aligned, the library's own transform when another
  // linear map, refused when not linear or out of the exact path's validated range.
  const auto space_of = [&](const auto& world, RaySpace& space) {
    space.world = options.world;
    if (!options.world || world.error == world::MapError::not_axis_aligned) return true;
    if (world.error != world::MapError::none) return false;
    space.axis_aligned = true;
    space.exact_map = world.map;
    return true;
  };
  RaySpace space;
  if (grid.openvdb_grid) {
    const openvdb::math::Transform& transform = grid.openvdb_grid->transform();
    const vdb::World world = vdb::world_of(transform);
    if (!space_of(world, space))
      return fail(where + ": its map (" + transform.mapType() + ") cannot be traced with --world: " +
                  world::describe(world.error));
    const int status = SupportedOpenVdbGrids::visit(*grid.openvdb_grid, [&](const auto& typed) {
      const auto to_index = [&](const auto& ray, auto& index) { vdb::index_ray(transform, ray, index); };
      return answer_all(vdb::view_of(typed), options, space, to_index, readers);
    });
    if (status == -1) return fail(where + ": unsupported grid type " + grid.openvdb_grid->type());
    return status;
  }
  const int status = visit_nanovdb(grid.nanovdb_grid, [&](const auto& typed) {
    const nano::World world = nano::world_of(typed);
    if (!space_of(world, space))
      return fail(where + ": its map cannot be traced with --world: " + std::string(world::describe(world.error)));
    const auto to_index = [&](const auto& ray, auto& index) { nano::index_ray(typed, ray, index); };
    return answer_all(nano::view_of(typed), options, space, to_index, readers);
  });
  if (status == -1)
    return fail(where + ": unsupported NanoVDB grid type " + nanovdb::toStr(grid.nanovdb_grid.gridMetaData()->gridType()));
  return status;
}

}  // namespace celldda::tool
