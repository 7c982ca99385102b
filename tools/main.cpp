// celldda: the command-line tool. Subcommands: trace, hit, scene, render (points, or --slice).
#include <cstdio>
#include <cstring>

#include "trace_command.hpp"
#ifdef CELLDDA_HAVE_PNG
#include "render_slice_command.hpp"
#endif
#if defined(CELLDDA_HAVE_PNG) && defined(CELLDDA_HAVE_GRIDS)
#include "render_points_command.hpp"
#endif
#ifdef CELLDDA_HAVE_GRIDS
#include "hit_command.hpp"
#include "scene_command.hpp"
#endif
#ifdef CELLDDA_HAVE_PEERS
#include "celldda_peers/peers.hpp"
#endif

namespace {

const char* const usage =
    "usage: celldda <command> [options]\n"
    "\n"
    "Exact cell-aware ray traversal of VDB grids.\n"
    "\n"
    "commands:\n"
    "  trace    trace rays given as text and print their cell lists (contract section 5);\n"
    "           'celldda trace --help' lists its options (--grid FILE: tree queries on\n"
    "           an OpenVDB or NanoVDB grid)\n"
    "  hit      intersect rays with points (balls), exactly: first, all or any hit;\n"
    "           'celldda hit --help' lists its options\n"
    "  scene    write a deterministic test scene (.vdb, .nvdb);\n"
    "           'celldda scene --help' lists the kinds and options\n"
    "  render   draw a point scene as a node DDA, the seed's recipe in float and celldda see\n"
    "           it (PNG); 'celldda render --help' lists its options\n"
    "  render   --slice: draw one plane of index space, a ray, and the cells celldda, a\n"
    "           node DDA and the seed's +1/2 recipe visit (PNG); 'celldda render --slice\n"
    "           --help' lists its options\n"
    "\n"
    "  -h, --help     this text\n"
    "  --version      the version\n";

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) {
    std::fputs(usage, stderr);
    return 2;
  }
  const char* command = argv[1];
  if (std::strcmp(command, "-h") == 0 || std::strcmp(command, "--help") == 0) {
    std::fputs(usage, stdout);
    return 0;
  }
  if (std::strcmp(command, "--version") == 0) {
    std::puts("celldda " CELLDDA_VERSION);
#ifdef CELLDDA_HAVE_PEERS
    for (celldda::peers::Peer peer : celldda::peers::all_peers)
      std::printf("mode %s: %s\n", celldda::peers::peer_name(peer), celldda::peers::peer_library(peer));
#else
    std::puts("built without OpenVDB and NanoVDB: no peer modes");
#endif
    return 0;
  }
  if (std::strcmp(command, "trace") == 0) return celldda::tool::run_trace(argc - 2, argv + 2);
  if (std::strcmp(command, "hit") == 0) {
#ifdef CELLDDA_HAVE_GRIDS
    return celldda::tool::run_hit(argc - 2, argv + 2);
#else
    std::fputs("celldda hit: needs a build with OpenVDB; this one has none\n", stderr);
    return 2;
#endif
  }
  if (std::strcmp(command, "scene") == 0) {
#ifdef CELLDDA_HAVE_GRIDS
    return celldda::tool::run_scene(argc - 2, argv + 2);
#else
    std::fputs("celldda scene: needs a build with OpenVDB and NanoVDB; this one has neither\n", stderr);
    return 2;
#endif
  }
  if (std::strcmp(command, "render") == 0) {
#ifdef CELLDDA_HAVE_PNG
    if (celldda::tool::asks_for_slice(argc - 2, argv + 2)) return celldda::tool::run_render_slice(argc - 2, argv + 2);
#ifdef CELLDDA_HAVE_GRIDS
    return celldda::tool::run_render_points(argc - 2, argv + 2);
#else
    std::fputs("celldda render: this build (without OpenVDB) draws only --slice (one plane of index\n"
               "space); see 'celldda render --slice --help'\n", stderr);
#endif
#else
    std::fputs("celldda render: needs a build with libpng; this one has none\n", stderr);
#endif
    return 2;
  }
  std::fprintf(stderr, "celldda: unknown command '%s'\n%s", command, usage);
  return 2;
}
