#include "grid_trace_command.hpp"

#include <array>
#include <cerrno>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <string>
#include <vector>

#include <nanovdb/NanoVDB.h>
#include <openvdb/openvdb.h>
#include <openvdb/points/PointDataGrid.h>
#include <openvdb/tools/PointIndexGrid.h>

#include "celldda/ray_error.hpp"
#include "celldda/trace_text.hpp"
#include "celldda/tree/tree_queries.hpp"
#include "celldda_nanovdb/tree_view.hpp"
#include "celldda_openvdb/tree_view.hpp"
#include "grid_file.hpp"
#include "line_reader.hpp"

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
    "  --zero-crossing  not supported yet (exit status 2)\n"
    "  --grid-name NAME the grid to trace; needed when FILE holds several (the message\n"
    "                   lists them)\n"
    "  --world          the rays are in world space: each is taken to index space as\n"
    "                   OpenVDB's Ray::worldToIndex does (origin through the inverse map,\n"
    "                   direction through the inverse Jacobian, in double, not normalised;\n"
    "                   t0, t1 kept), then traced exactly; exactness holds for that index-\n"
    "                   space ray, not for the world ray. Linear maps only.\n"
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
  std::string grid_name;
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
  if (options.query == Query::zero_crossing)
    return fail("--zero-crossing is not supported yet: the zero-crossing query has not landed in this build");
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

// Runs the query, calling sink(entry) for each entry until it returns false.
template <class T, class View, class Sink>
tree::QueryResult run_query(const View& view, const Ray<T>& ray, const GridTraceOptions& options, Sink&& sink) {
  switch (options.query) {
    case Query::spans: return tree::for_each_span(view, ray, options.convention, sink);
    case Query::nodes: return tree::for_each_node(view, ray, options.convention, sink);
    case Query::active:
    case Query::first:
    case Query::zero_crossing: break;
  }
  return tree::for_each_active(view, ray, options.convention, options.tiles, sink);
}

// Prints one ray's answer; true when it was answered whole. The header carries the count,
// so a first pass counts and a second prints (a long answer streams instead of being stored).
template <class T, class View>
bool answer_ray(const View& view, const Ray<T>& ray, const GridTraceOptions& options, std::uint64_t n) {
  const std::uint64_t cap = options.query == Query::first ? 1 : options.max_cells;
  std::uint64_t count = 0;
  bool more = false;
  const tree::QueryResult counted = run_query(view, ray, options, [&](const auto&) {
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
  const bool truncated = more && options.query != Query::first;  // --first asks for one entry
  text::print_header(stdout, n, count, truncated);
  std::uint64_t printed = 0;
  run_query(view, ray, options, [&](const auto& entry) {
    if (printed == count) return false;
    print(options, entry);
    ++printed;
    return true;
  });
  return !truncated;
}

// Index space from world space, as OpenVDB's math::Ray::worldToIndex does, without its
// normalisation of the direction (so t keeps its meaning): the origin through the inverse
// map, the direction through the inverse Jacobian, in double.
struct ToIndex {
  const openvdb::math::MapBase* openvdb_map = nullptr;
  const nanovdb::Map* nanovdb_map = nullptr;

  void apply(std::array<double, 8>& v) const {
    std::array<double, 3> o{}, d{};
    if (openvdb_map != nullptr) {
      const openvdb::Vec3d io = openvdb_map->applyInverseMap(openvdb::Vec3d(v[0], v[1], v[2]));
      const openvdb::Vec3d id = openvdb_map->applyInverseJacobian(openvdb::Vec3d(v[3], v[4], v[5]));
      o = {io[0], io[1], io[2]};
      d = {id[0], id[1], id[2]};
    } else {
      const nanovdb::Vec3d io = nanovdb_map->applyInverseMap(nanovdb::Vec3d(v[0], v[1], v[2]));
      const nanovdb::Vec3d id = nanovdb_map->applyInverseJacobian(nanovdb::Vec3d(v[3], v[4], v[5]));
      o = {io[0], io[1], io[2]};
      d = {id[0], id[1], id[2]};
    }
    for (int a = 0; a < 3; ++a) {
      v[a] = o[a];
      v[3 + a] = d[a];
    }
  }
};

// Reads every ray of the inputs and answers it through `view`.
template <class View>
int answer_all(const View& view, const GridTraceOptions& options, const ToIndex* to_index,
               std::vector<std::unique_ptr<LineReader>>& readers) {
  static char output_buffer[1 << 16];
  std::setvbuf(stdout, output_buffer, _IOFBF, sizeof output_buffer);
  bool all_whole = true;
  std::uint64_t n = 0;
  std::string line;
  std::array<double, 8> values{};
  for (auto& reader : readers) {
    while (reader->next(line)) {
      const text::LineKind kind = text::parse_line(line.c_str(), options.precision, values);
      if (kind == text::LineKind::skip) continue;
      if (kind == text::LineKind::unreadable) {
        text::print_error(stdout, n, text::unreadable_reason);
        all_whole = false;
      } else {
        if (to_index != nullptr) to_index->apply(values);
        if (options.precision == text::Precision::float32)
          all_whole = answer_ray(view, text::to_ray<float>(values), options, n) && all_whole;
        else
          all_whole = answer_ray(view, text::to_ray<double>(values), options, n) && all_whole;
      }
      ++n;
    }
  }
  std::fflush(stdout);
  return all_whole ? 0 : 1;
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
  for (const std::string& path : options.inputs) {
    readers.push_back(std::make_unique<LineReader>(path));
    if (!readers.back()->ok()) return bad_arguments("cannot open " + path);
  }
  LoadedGrid grid;
  std::string error;
  if (!load_grid(options.grid_path, options.grid_name, grid, error)) return fail(error);
  const std::string where = options.grid_path + ", grid '" + grid.name + "'";

  ToIndex to_index;
  if (grid.openvdb_grid) {
    const openvdb::math::Transform& transform = grid.openvdb_grid->transform();
    if (options.world && !transform.isLinear())
      return fail(where + ": its map (" + transform.mapType() + ") is not linear: --world cannot trace it");
    to_index.openvdb_map = transform.baseMap().get();
    const int status = SupportedOpenVdbGrids::visit(*grid.openvdb_grid, [&](const auto& typed) {
      return answer_all(vdb::view_of(typed), options, options.world ? &to_index : nullptr, readers);
    });
    if (status == -1) return fail(where + ": unsupported grid type " + grid.openvdb_grid->type());
    return status;
  }
  const int status = visit_nanovdb(grid.nanovdb_grid, [&](const auto& typed) {
    to_index.nanovdb_map = &typed.map();  // NanoVDB's maps are affine: no map to refuse
    return answer_all(nano::view_of(typed), options, options.world ? &to_index : nullptr, readers);
  });
  if (status == -1)
    return fail(where + ": unsupported NanoVDB grid type " + nanovdb::toStr(grid.nanovdb_grid.gridMetaData()->gridType()));
  return status;
}

}  // namespace celldda::tool
