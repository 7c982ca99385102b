#include "trace_command.hpp"

#include <cerrno>
#include <cstdint>
#include <memory>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

#include "celldda/trace.hpp"
#include "celldda/trace_text.hpp"
#include "line_reader.hpp"
#include "ray_input.hpp"
#ifdef CELLDDA_HAVE_GRIDS
#include "grid_trace_command.hpp"
#endif
#ifdef CELLDDA_HAVE_PEERS
#include "celldda_peers/peers.hpp"
#endif

namespace celldda::tool {

const char* const trace_usage =
    "usage: celldda trace [options] [file...]\n"
    "\n"
    "Traces rays, one a line (ox oy oz dx dy dz t0 t1, any strtod syntax; blank and '#'\n"
    "lines skipped), from the files or standard input ('-' or no file), and prints for\n"
    "ray n either 'ray n m' and its m entries 'i j k t_enter t_exit' (times in %a),\n"
    "'ray n m truncated' when cut at the cap, or 'error n <reason>'.\n"
    "Exit status: 0 all rays traced whole, 1 any ray rejected, cut or unreadable,\n"
    "2 bad arguments.\n"
    "\n"
    "options:\n"
    "  --convention cell|node   cell: index i spans [i-1/2, i+1/2) (PointIndexGrid);\n"
    "                           node: [i, i+1) (math::DDA, HDDA). Default cell.\n"
    "  --precision double|float the ray's precision; float reads each number as the\n"
    "                           nearest float. Default double.\n"
    "  --mode exact|seed|fast   exact: the contract's list, correctly rounded times;\n"
    "                           seed: OpenVDB's math::DDA on the origin + 1/2 (baseline);\n"
    "                           fast: exact ends, times from 1/d, no exact fallback.\n"
    "                           Default exact.\n"
    "                           openvdb-dda, nanovdb-dda, nanovdb-hdda: OpenVDB's\n"
    "                           math::DDA, NanoVDB's DDA and HDDA themselves (node: the\n"
    "                           ray as it is; cell: the origin + 1/2 in the ray's precision),\n"
    "                           levels 0..12, when built with them ('celldda --version').\n"
    "  --level L                block level, edge 2^L voxels, 0..31; i j k is then the\n"
    "                           block origin. Default 0.\n"
    "  --max-cells N            cap on the entries printed per ray, N >= 1. Default 1000000.\n"
    "  -h, --help               this text.\n";

namespace {

struct TraceOptions {
  Grid grid;
  text::Precision precision = text::Precision::float64;
  Mode mode = Mode::exact;
#ifdef CELLDDA_HAVE_PEERS
  bool use_peer = false;  ///< trace with `peer` instead of `mode`
  peers::Peer peer = peers::Peer::openvdb_dda;
#endif
  std::uint64_t max_cells = 1000000;
  std::vector<std::string> inputs;
};

int bad_arguments(const char* message, const char* value) {
  std::fprintf(stderr, "celldda trace: %s%s\ntry 'celldda trace --help'\n", message, value);
  return 2;
}

bool parse_unsigned(const char* text, std::uint64_t low, std::uint64_t high, std::uint64_t& out) {
  if (*text < '0' || *text > '9') return false;
  char* end = nullptr;
  errno = 0;
  const unsigned long long value = std::strtoull(text, &end, 10);
  if (errno != 0 || *end != '\0' || value < low || value > high) return false;
  out = value;
  return true;
}

// Fills `options`; returns -1 to go on, or the exit status to stop with.
int parse_arguments(int argc, char** argv, TraceOptions& options) {
  bool only_files = false;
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
    if (arg == "-h" || arg == "--help") {
      std::fputs(trace_usage, stdout);
#ifdef CELLDDA_HAVE_GRIDS
      std::printf("\n%s", grid_trace_usage);
#else
      std::puts("\n--grid FILE (tree queries on an OpenVDB or NanoVDB grid): not in this build "
                "(built without OpenVDB and NanoVDB)");
#endif
      return 0;
    }
    std::string value;
    const std::size_t equals = arg.find('=');
    if (equals != std::string::npos) {
      value = arg.substr(equals + 1);
      arg.resize(equals);
    } else if (arg == "--convention" || arg == "--precision" || arg == "--mode" ||
               arg == "--level" || arg == "--max-cells") {
      if (i + 1 == argc) return bad_arguments("missing value for ", arg.c_str());
      value = argv[++i];
    } else {
      return bad_arguments("unknown option ", arg.c_str());
    }
    if (arg == "--convention") {
      if (value == "cell") options.grid.convention = Convention::cell;
      else if (value == "node") options.grid.convention = Convention::node;
      else return bad_arguments("--convention takes cell or node, not ", value.c_str());
    } else if (arg == "--precision") {
      if (value == "double") options.precision = text::Precision::float64;
      else if (value == "float") options.precision = text::Precision::float32;
      else return bad_arguments("--precision takes double or float, not ", value.c_str());
    } else if (arg == "--mode") {
#ifdef CELLDDA_HAVE_PEERS
      options.use_peer = peers::parse_peer(value.c_str(), options.peer);
      if (!options.use_peer && !parse_mode(value.c_str(), options.mode))
        return bad_arguments(
            "--mode takes exact, seed, fast, openvdb-dda, nanovdb-dda or nanovdb-hdda, not ", value.c_str());
#else
      if (!parse_mode(value.c_str(), options.mode))
        return bad_arguments("--mode takes exact, seed or fast (built without OpenVDB and NanoVDB), not ",
                             value.c_str());
#endif
    } else if (arg == "--level") {
      std::uint64_t level = 0;
      if (!parse_unsigned(value.c_str(), 0, max_level, level))
        return bad_arguments("--level takes an integer from 0 to 31, not ", value.c_str());
      options.grid.level = static_cast<unsigned>(level);
    } else if (arg == "--max-cells") {
      if (!parse_unsigned(value.c_str(), 1, UINT64_MAX, options.max_cells))
        return bad_arguments("--max-cells takes a positive integer, not ", value.c_str());
    } else {
      return bad_arguments("unknown option ", arg.c_str());
    }
  }
#ifdef CELLDDA_HAVE_PEERS
  if (options.use_peer && options.grid.level > peers::max_peer_level)
    return bad_arguments("the peer modes trace levels 0 to 12, not ", std::to_string(options.grid.level).c_str());
#endif
  if (options.inputs.empty()) options.inputs.push_back("-");
  return -1;
}

// Prints one ray's answer; true when it was traced whole. The header carries the entry count,
// so a first pass counts and a second prints: a long ray streams instead of being stored.
template <class T, class Sink>
TraceResult trace_with(const TraceOptions& options, const Ray<T>& ray, Sink&& sink) {
#ifdef CELLDDA_HAVE_PEERS
  if (options.use_peer) return peers::trace_peer_with(options.peer, ray, options.grid, options.max_cells, sink);
#endif
  return trace(ray, options.grid, options.mode, options.max_cells, sink);
}

template <class T>
bool trace_ray(const TraceOptions& options, std::uint64_t n, const Ray<T>& ray) {
  const TraceResult counted = trace_with(options, ray, [](const Entry<T>&) {});
  if (counted.error != RayError::none) {
    text::print_error(stdout, n, describe(counted.error));
    return false;
  }
  text::print_header(stdout, n, counted.entries, counted.truncated);
  trace_with(options, ray, [](const Entry<T>& e) { text::print_entry(stdout, e.ijk, e.t_enter, e.t_exit); });
  return !counted.truncated;
}

// True when the arguments ask for a grid (--grid before any "--"): the tree queries.
bool asks_for_grid(int argc, char** argv) {
  for (int i = 0; i < argc; ++i) {
    const std::string arg = argv[i];
    if (arg == "--") return false;
    if (arg == "--grid" || arg.rfind("--grid=", 0) == 0) return true;
  }
  return false;
}

}  // namespace

int run_trace(int argc, char** argv) {
  if (asks_for_grid(argc, argv)) {
#ifdef CELLDDA_HAVE_GRIDS
    return run_grid_trace(argc, argv);
#else
    return bad_arguments("--grid needs a build with OpenVDB and NanoVDB; this one has neither", "");
#endif
  }
  TraceOptions options;
  const int stop = parse_arguments(argc, argv, options);
  if (stop >= 0) return stop;
  // Every input is opened before the first ray is read, so a bad path loses no output.
  std::vector<std::unique_ptr<LineReader>> readers;
  std::string unopened;
  if (!open_inputs(options.inputs, readers, unopened)) return bad_arguments("cannot open ", unopened.c_str());
  return answer_input_rays(readers, options.precision,
                           [&](const auto& ray, std::uint64_t n) { return trace_ray(options, n, ray); });
}

}  // namespace celldda::tool
