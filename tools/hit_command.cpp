#include "hit_command.hpp"

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <openvdb/openvdb.h>
#include <openvdb/points/PointDataGrid.h>
#include <openvdb/tools/PointIndexGrid.h>

#include "celldda/points/point_hits.hpp"
#include "celldda/trace_text.hpp"
#include "celldda_openvdb/point_data_hits.hpp"
#include "celldda_openvdb/point_index_hits.hpp"
#include "line_reader.hpp"
#include "point_data_file.hpp"
#include "point_file.hpp"
#include "ray_input.hpp"

namespace celldda::tool {

namespace {

const char* const hit_usage =
    "usage: celldda hit --points FILE [--radius R] [--voxel-size V] [--all | --any] [file...]\n"
    "       celldda hit --grid FILE [--grid-name NAME] (--radius R | --radius-attribute NAME)\n"
    "                   [--all | --any] [file...]\n"
    "\n"
    "Intersects rays with points, each point a ball (contract section 13).\n"
    "--points: FILE holds one point a line, 'x y z [radius]' in world coordinates (any strtod\n"
    "syntax; blank and '#' lines skipped); point n is the n-th point line. A line without a\n"
    "radius takes --radius. The points are bucketed in a PointIndexGrid of voxel size V\n"
    "(default 1), cell-centred.\n"
    "--grid: the PointDataGrid of an OpenVDB file (the only grid, or --grid-name's): each\n"
    "point at its exact position (its voxel plus its decoded \"P\", through the grid's map),\n"
    "of radius R or of its float attribute NAME (e.g. pscale); point n is the n-th in the\n"
    "grid's order (leaves in tree order, each leaf's points in order).\n"
    "Rays, one a line 'ox oy oz dx dy dz t0 t1' in world coordinates (t0, t1 finite), come\n"
    "from the files or standard input ('-' or no file). For ray n it prints:\n"
    "  (default)  the first hit, the ball entered first (ties: the smaller index):\n"
    "             'hit n id t' (id: the point's index, t the entry time in %a), or 'miss n'\n"
    "  --all      every hit in increasing t (ties by index), one 'hit n id t' line each,\n"
    "             or 'miss n'\n"
    "  --any      one hit, the first found (a shadow ray's question), or 'miss n'\n"
    "or 'error n <reason>'. Every decision is exact and t is correctly rounded.\n"
    "Exit status: 0 every ray answered, 1 any ray rejected or unreadable, 2 bad arguments or\n"
    "a points file or grid that cannot be read or traced (nothing is printed on standard\n"
    "output).\n";

enum class HitQuery { first, all, any };

struct HitOptions {
  std::string points_path;
  std::string grid_path;
  std::optional<std::string> grid_name;  // none: the file's only grid
  std::string radius_attribute;
  bool has_radius = false;
  double radius = 0;
  double voxel_size = 1;
  HitQuery query = HitQuery::first;
  std::vector<std::string> inputs;
};

int fail(const std::string& message) {
  std::fprintf(stderr, "celldda hit: %s\n", message.c_str());
  return 2;
}

int bad_arguments(const std::string& message) {
  std::fprintf(stderr, "celldda hit: %s\ntry 'celldda hit --help'\n", message.c_str());
  return 2;
}

bool parse_double(const std::string& text, double& value) {
  char* end = nullptr;
  value = std::strtod(text.c_str(), &end);
  return !text.empty() && *end == '\0';
}

// Fills `options`; returns -1 to go on, or the exit status to stop with.
int parse_arguments(int argc, char** argv, HitOptions& options) {
  bool only_files = false, voxel_size_given = false;
  int queries = 0;
  for (int i = 0; i < argc; ++i) {
    std::string arg = argv[i];
    if (only_files || arg == "-" || arg.rfind("-", 0) != 0) {
      options.inputs.push_back(arg);
      continue;
    }
    if (arg == "--") {
      only_files = true;
    } else if (arg == "-h" || arg == "--help") {
      std::fputs(hit_usage, stdout);
      return 0;
    } else if (arg == "--all" || arg == "--any") {
      options.query = arg == "--all" ? HitQuery::all : HitQuery::any;
      ++queries;
    } else {
      std::string value;
      const std::size_t equals = arg.find('=');
      if (equals != std::string::npos) {
        value = arg.substr(equals + 1);
        arg.resize(equals);
      } else if (arg == "--points" || arg == "--radius" || arg == "--voxel-size" || arg == "--grid" ||
                 arg == "--grid-name" || arg == "--radius-attribute") {
        if (i + 1 == argc) return bad_arguments("missing value for " + arg);
        value = argv[++i];
      } else {
        return bad_arguments("unknown option " + arg);
      }
      if (arg == "--points") {
        options.points_path = value;
      } else if (arg == "--grid") {
        options.grid_path = value;
      } else if (arg == "--grid-name") {
        options.grid_name = value;
      } else if (arg == "--radius-attribute") {
        if (value.empty()) return bad_arguments("--radius-attribute takes an attribute name");
        options.radius_attribute = value;
      } else if (arg == "--radius") {
        if (!parse_double(value, options.radius) || !(options.radius >= 0) || !std::isfinite(options.radius))
          return bad_arguments("--radius takes a finite number >= 0, not " + value);
        options.has_radius = true;
      } else if (arg == "--voxel-size") {
        voxel_size_given = true;
        if (!parse_double(value, options.voxel_size) || !(options.voxel_size > 0) ||
            !std::isfinite(options.voxel_size))
          return bad_arguments("--voxel-size takes a finite number > 0, not " + value);
      } else {
        return bad_arguments("unknown option " + arg);
      }
    }
  }
  if (options.points_path.empty() == options.grid_path.empty())
    return bad_arguments("give one of --points FILE, --grid FILE");
  if (!options.grid_path.empty()) {
    if (options.has_radius == !options.radius_attribute.empty())
      return bad_arguments("--grid takes one of --radius R, --radius-attribute NAME");
    if (voxel_size_given) return bad_arguments("--voxel-size is for --points: a grid has its own map");
  } else if (options.grid_name || !options.radius_attribute.empty()) {
    return bad_arguments("--grid-name and --radius-attribute are for --grid");
  }
  if (queries > 1) return bad_arguments("give one of --all, --any");
  if (options.inputs.empty()) options.inputs.push_back("-");
  return -1;
}

void print_hit(std::uint64_t n, const points::PointHit& hit) {
  std::printf("hit %llu %llu %a\n", static_cast<unsigned long long>(n),
              static_cast<unsigned long long>(hit.id), hit.t + 0.0);
}

// Why a query failed, in words.
const char* reason_of(const points::PointQueryStatus& status) {
  if (status.ray_error != points::SphereError::none) return points::describe(status.ray_error);
  if (status.walk_error != RayError::none) return describe(status.walk_error);
  return points::describe(status.point_error);
}

template <class Scene>
bool answer_ray(const Scene& scene, HitQuery query, const Ray<double>& ray, std::uint64_t n,
                std::vector<points::PointHit>& pending) {
  points::PointQueryStatus status;
  if (query == HitQuery::all) {
    bool any = false;
    // Hits arrive in order; the first print waits until the query is known to be valid, which
    // it is once any hit is reported (the ray's checks come first).
    status = points::for_each_hit(
        scene, ray,
        [&](const points::PointHit& hit) {
          print_hit(n, hit);
          any = true;
          return true;
        },
        pending);
    if (status.ok() && !any) std::printf("miss %llu\n", static_cast<unsigned long long>(n));
  } else {
    const std::optional<points::PointHit> hit = query == HitQuery::first
                                                    ? points::first_hit(scene, ray, &status)
                                                    : points::any_hit(scene, ray, &status);
    if (hit) print_hit(n, *hit);
    else if (status.ok()) std::printf("miss %llu\n", static_cast<unsigned long long>(n));
  }
  if (status.ok()) return true;
  text::print_error(stdout, n, reason_of(status));
  return false;
}

template <class Scene>
int answer_every_ray(std::vector<std::unique_ptr<LineReader>>& readers, const Scene& scene, HitQuery query) {
  std::vector<points::PointHit> pending;
  // The rays are read in double; answer_input_rays's float branch, never taken here, would widen.
  return answer_input_rays(readers, text::Precision::float64, [&](const auto& ray, std::uint64_t n) {
    return answer_ray(scene, query, converted<double>(ray), n, pending);
  });
}

int hit_points_file(const HitOptions& options, std::vector<std::unique_ptr<LineReader>>& readers) {
  PointFile points;
  std::string error;
  if (!read_point_file(options.points_path, options.has_radius, options.radius, points, error))
    return fail(error);
  const ::openvdb::math::Transform::Ptr transform =
      ::openvdb::math::Transform::createLinearTransform(options.voxel_size);
  const auto grid =
      ::openvdb::tools::createPointIndexGrid<::openvdb::tools::PointIndexGrid>(points, *transform);
  const vdb::PointRadii radii{options.radius, points.radii.empty() ? nullptr : &points.radii};
  const vdb::PointIndexSpheres<PointFile> spheres(*grid, points, radii);
  if (spheres.error() != vdb::PointSetError::none) return fail(options.points_path + ": " + point_set_refusal(spheres));
  return answer_every_ray(readers, spheres.scene(), options.query);
}

int hit_grid_file(const HitOptions& options, std::vector<std::unique_ptr<LineReader>>& readers) {
  PointDataFile file;
  std::string error;
  if (!load_point_data_grid(options.grid_path, options.grid_name, file, error)) return fail(error);
  const vdb::PointDataSpheres spheres(*file.grid, vdb::PointDataRadii{options.radius, options.radius_attribute});
  if (spheres.error() != vdb::PointSetError::none)
    return fail(options.grid_path + ": the grid '" + file.name + "': " + point_set_refusal(spheres));
  return answer_every_ray(readers, spheres.scene(), options.query);
}

}  // namespace

int run_hit(int argc, char** argv) {
  HitOptions options;
  const int stop = parse_arguments(argc, argv, options);
  if (stop >= 0) return stop;
  std::vector<std::unique_ptr<LineReader>> readers;
  std::string unopened;
  if (!open_inputs(options.inputs, readers, unopened)) return bad_arguments("cannot open " + unopened);
  ::openvdb::initialize();
  return options.grid_path.empty() ? hit_points_file(options, readers) : hit_grid_file(options, readers);
}

}  // namespace celldda::tool
