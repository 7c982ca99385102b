#include "scene_command.hpp"

#include <algorithm>
#include <array>
#include <cerrno>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <string>
#include <vector>

#include <tbb/global_control.h>

#include "celldda_scenes/scene_files.hpp"
#include "celldda_scenes/scenes.hpp"

namespace celldda::tool {

const char* const scene_usage =
    "usage: celldda scene --kind KIND --output FILE [options]\n"
    "\n"
    "Writes a deterministic test scene: the same options give the same bytes, on every run.\n"
    "Every random choice comes from --seed (never from the clock). Prints one line: the\n"
    "kind, size, seed, voxel size, translation, the grids written (name and type) and FILE.\n"
    "Exit status: 0 written, 2 bad arguments or a file that cannot be written.\n"
    "\n"
    "kinds (index space; SIZE is the kind's scale):\n"
    "  sphere-points     PointDataGrid 'points': 8 SIZE^2 points on the sphere of radius\n"
    "                    SIZE voxels around index 0. Default SIZE 32.\n"
    "  point-clusters    PointIndexGrid 'cluster_index' and PointDataGrid 'cluster_points'\n"
    "                    of the same points: 8 clusters of 16 SIZE points. Default 32.\n"
    "                    The .vdb file holds 'cluster_points' only: OpenVDB 10.0 cannot\n"
    "                    read a PointIndexGrid back from a file (OpenVDB issue #1660).\n"
    "  fog               FloatGrid 'density' (fog volume): a ball of radius SIZE (density 1\n"
    "                    inside SIZE/2, pruned into tiles), active tiles of every level on\n"
    "                    the +x axis (y, z in [0, 8)): 8^3 at x = 1024, 128^3 at x = 1152,\n"
    "                    an inactive 128^3 at 1280, a root tile 4096^3 at 4096. Default 32.\n"
    "  near-empty        FloatGrid 'density': SIZE leaves in [-2^20, 2^20)^3, 4096 or more\n"
    "                    voxels apart, the first at negative coordinates. Default 5.\n"
    "  level-set-sphere  FloatGrid 'surface' (level set): tools::createLevelSetSphere of\n"
    "                    radius SIZE voxels around index 0, half width 3. Default 32.\n"
    "\n"
    "options:\n"
    "  --kind KIND               the scene (above); required.\n"
    "  --output FILE, -o FILE    where to write; required.\n"
    "  --nanovdb                 write a NanoVDB file (.nvdb): each grid through\n"
    "                            nanovdb::openToNanoVDB, uncompressed. Default: OpenVDB (.vdb).\n"
    "  --size N                  the kind's scale, 1 to the kind's limit (sphere-points,\n"
    "                            point-clusters, level-set-sphere 1024; fog 128; near-empty 64).\n"
    "  --seed N                  0 to 2^64-1. Default 1. Printed in the summary line.\n"
    "  --voxel-size S|SX,SY,SZ   world size of a voxel, positive; per axis only for fog and\n"
    "                            near-empty (point grids and level sets need cubic voxels).\n"
    "                            Default 1.\n"
    "  --translate X,Y,Z         world position of index (0, 0, 0). Default 0,0,0.\n"
    "  -h, --help                this text.\n";

namespace {

int bad_arguments(const std::string& message) {
  std::fprintf(stderr, "celldda scene: %s\ntry 'celldda scene --help'\n", message.c_str());
  return 2;
}

bool parse_double(const std::string& text, double& out) {
  if (text.empty()) return false;
  char* end = nullptr;
  errno = 0;
  out = std::strtod(text.c_str(), &end);
  return errno == 0 && *end == '\0' && std::isfinite(out);
}

// "a" (all three the same, when `one_allowed`) or "a,b,c".
bool parse_triple(const std::string& text, bool one_allowed, std::array<double, 3>& out) {
  std::vector<std::string> parts;
  std::size_t start = 0;
  for (std::size_t comma; (comma = text.find(',', start)) != std::string::npos; start = comma + 1)
    parts.push_back(text.substr(start, comma - start));
  parts.push_back(text.substr(start));
  if (parts.size() == 1 && one_allowed) parts.assign(3, parts[0]);
  if (parts.size() != 3) return false;
  for (int a = 0; a < 3; ++a)
    if (!parse_double(parts[a], out[a])) return false;
  return true;
}

bool parse_unsigned(const std::string& text, std::uint64_t& out) {
  if (text.empty() || text[0] < '0' || text[0] > '9') return false;
  char* end = nullptr;
  errno = 0;
  const unsigned long long value = std::strtoull(text.c_str(), &end, 10);
  if (errno != 0 || *end != '\0') return false;
  out = value;
  return true;
}

std::string triple_text(const std::array<double, 3>& v) {
  char text[128];
  std::snprintf(text, sizeof text, "%.17g,%.17g,%.17g", v[0], v[1], v[2]);
  return text;
}

}  // namespace

int run_scene(int argc, char** argv) {
  scenes::SceneOptions options;
  bool have_kind = false, nanovdb = false;
  scenes::SceneKind kind = scenes::SceneKind::fog;
  std::string output;
  for (int i = 0; i < argc; ++i) {
    std::string arg = argv[i];
    if (arg == "-h" || arg == "--help") {
      std::fputs(scene_usage, stdout);
      return 0;
    }
    if (arg == "--nanovdb") {
      nanovdb = true;
      continue;
    }
    std::string value;
    const std::size_t equals = arg.find('=');
    if (arg.rfind("--", 0) == 0 && equals != std::string::npos) {
      value = arg.substr(equals + 1);
      arg.resize(equals);
    } else if (arg == "--kind" || arg == "--output" || arg == "-o" || arg == "--size" || arg == "--seed" ||
               arg == "--voxel-size" || arg == "--translate") {
      if (i + 1 == argc) return bad_arguments("missing value for " + arg);
      value = argv[++i];
    } else {
      return bad_arguments("unknown option " + arg);
    }
    if (arg == "--kind") {
      if (!scenes::parse_kind(value, kind))
        return bad_arguments("--kind takes sphere-points, point-clusters, fog, near-empty or level-set-sphere, not " +
                             value);
      have_kind = true;
    } else if (arg == "--output" || arg == "-o") {
      if (value.empty()) return bad_arguments("--output takes a file name");
      output = value;
    } else if (arg == "--size") {
      std::uint64_t size = 0;
      if (!parse_unsigned(value, size) || size < 1 || size > 1u << 20)
        return bad_arguments("--size takes a positive integer, not " + value);
      options.size = static_cast<int>(size);
    } else if (arg == "--seed") {
      if (!parse_unsigned(value, options.seed)) return bad_arguments("--seed takes an integer 0 to 2^64-1, not " + value);
    } else if (arg == "--voxel-size") {
      if (!parse_triple(value, true, options.voxel_size))
        return bad_arguments("--voxel-size takes S or SX,SY,SZ (finite numbers), not " + value);
    } else if (arg == "--translate") {
      if (!parse_triple(value, false, options.translation))
        return bad_arguments("--translate takes X,Y,Z (finite numbers), not " + value);
    } else {
      return bad_arguments("unknown option " + arg);
    }
  }
  if (!have_kind) return bad_arguments("--kind is required");
  if (output.empty()) return bad_arguments("--output is required");
  if (options.size == 0) options.size = scenes::default_size(kind);
  const std::string problem = scenes::check_options(kind, options);
  if (!problem.empty()) return bad_arguments(problem);

  // One thread: OpenVDB's and NanoVDB's threaded builders then do their work in one order.
  const tbb::global_control one_thread(tbb::global_control::max_allowed_parallelism, 1);
  std::string grid_list;
  try {
    openvdb::initialize();
    openvdb::GridPtrVec grids = scenes::make_scene(kind, options);
    if (nanovdb) {
      scenes::write_nvdb(output, grids);
    } else {
      // OpenVDB 10.0 writes a PointIndexGrid it cannot read back (bad_alloc in its leaves'
      // readBuffers, OpenVDB issue #1660): the .vdb leaves it out rather than hold a grid that
      // no reader can load.
      grids.erase(std::remove_if(grids.begin(), grids.end(),
                                 [](const openvdb::GridBase::Ptr& g) { return g->isType<openvdb::tools::PointIndexGrid>(); }),
                  grids.end());
      scenes::write_vdb(output, grids, options.seed);
    }
    for (const auto& grid : grids)
      grid_list += (grid_list.empty() ? "" : ",") + grid->getName() + ":" + grid->type();
  } catch (const std::exception& e) {
    std::fprintf(stderr, "celldda scene: cannot write %s: %s\n", output.c_str(), e.what());
    std::remove(output.c_str());  // no partial file left behind to be taken for a scene
    return 2;
  }
  std::printf("scene %s size %d seed %llu voxel-size %s translate %s grids %s file %s\n", scenes::kind_name(kind),
              options.size, static_cast<unsigned long long>(options.seed), triple_text(options.voxel_size).c_str(),
              triple_text(options.translation).c_str(), grid_list.c_str(), output.c_str());
  return 0;
}

}  // namespace celldda::tool
