#include "render_points_command.hpp"

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <optional>
#include <random>
#include <string>
#include <vector>

#include <unistd.h>

#include <openvdb/openvdb.h>
#include <openvdb/points/PointDataGrid.h>
#include <openvdb/tools/PointIndexGrid.h>

#include "canvas.hpp"
#include "celldda/points/point_hits.hpp"
#include "celldda/points/sphere_hit.hpp"
#include "celldda/trace.hpp"
#include "celldda/world/axis_map.hpp"
#include "celldda_openvdb/point_data_hits.hpp"
#include "celldda_openvdb/point_index_hits.hpp"
#include "png_file.hpp"
#include "point_data_file.hpp"
#include "point_file.hpp"
#include "ray_input.hpp"

namespace celldda::tool {

namespace {

const char* const render_points_usage =
    "usage: celldda render --output FILE.png [--points FILE [--radius R]] [--size N] [--seed S]\n"
    "       celldda render --output FILE.png --grid FILE [--grid-name NAME]\n"
    "                      (--radius R | --radius-attribute NAME) [--size N]\n"
    "\n"
    "Draws a point scene three times side by side, one ray a pixel (an orthographic camera\n"
    "looking down and sideways at the points), each ball shaded by its normal and coloured by\n"
    "its index, each panel from its method's real traversal of the cells (the grid's voxels;\n"
    "the DDAs trace the ray taken to index space in double, as OpenVDB's worldToIndex does):\n"
    "  node DDA   exact mode, node convention, the ray as it is: each node's index taken as a\n"
    "             cell and its points tested, stopping at the first node with a hit: what\n"
    "             math::DDA or HDDA gives a point lookup without the +1/2 offset;\n"
    "  seed, float  the seed's recipe on the rays rounded to float: a node DDA on the\n"
    "             origin + (1/2, 1/2, 1/2) in float (seed mode), each cell's points tested;\n"
    "  celldda    the exact first hit (celldda hit): every cell a ball can reach from.\n"
    "The built-in scene is 10 x 10 balls of radii 0.35 to 0.6 voxels, centred on, beside and\n"
    "between cell boundaries (seeded by --seed), around x = y = 3 * 2^22, where float's\n"
    "spacing is one voxel. Prints the seed, and per method its rays per second and the pixels\n"
    "where it misses the ball a brute force over every ball finds first, or hits another one.\n"
    "A progress bar goes to standard error for large pictures.\n"
    "\n"
    "options:\n"
    "  --output FILE, -o FILE  the PNG to write; required\n"
    "  --points FILE           draw these points instead ('x y z [radius]' a line, as\n"
    "                          celldda hit reads them), the view fitted to them\n"
    "  --radius R              the radius of points without one (with --points), or of\n"
    "                          every point (with --grid)\n"
    "  --grid FILE             draw the PointDataGrid of this OpenVDB file (the only grid,\n"
    "                          or --grid-name's), each point at its exact position\n"
    "  --grid-name NAME        the grid to draw, when the file holds several\n"
    "  --radius-attribute NAME each point's radius from its float attribute NAME (--grid)\n"
    "  --size N                each panel's width and height in pixels, 32 to 2048 (default 360)\n"
    "  --seed S                the built-in scene's seed (default 1)\n"
    "  -h, --help              this text\n"
    "Exit status: 0 drawn, 2 bad arguments, a points file or grid that cannot be read or\n"
    "traced, or a file that cannot be written.\n";

int refuse(const std::string& message) {
  std::fprintf(stderr, "celldda render: %s\n", message.c_str());
  return 2;
}

// The built-in scene: balls near cell boundaries at large coordinates.
void built_in_scene(std::uint64_t seed, PointFile& points) {
  std::mt19937_64 random(seed);
  constexpr double base = 3 * 4194304.0;  // 3 * 2^22: float's spacing is 1 here
  const double offsets[] = {-0.5, -0.3, 0, 0.3, 0.49};
  const double heights[] = {-0.3, 0, 0.3};
  const double radii[] = {0.35, 0.45, 0.6};
  for (int j = 0; j < 10; ++j)
    for (int i = 0; i < 10; ++i) {
      points.positions.push_back(::openvdb::Vec3R(base + i + offsets[random() % 5],
                                                  base + j + offsets[random() % 5], heights[random() % 3]));
      points.radii.push_back(radii[random() % 3]);
    }
}

// What one method answers for one ray: the point hit, or none.
struct PixelHit {
  bool hit = false;
  std::uint64_t id = 0;
  std::array<double, 3> normal{};
};

template <class Cursor>
PixelHit nearest_in_cell(Cursor& cursor, const Index3& cell, const Ray<double>& ray) {
  PixelHit best;
  std::optional<points::SphereEntry> best_entry;
  points::Sphere best_ball;
  cursor.for_each_point(cell, [&](std::uint64_t id, const points::Sphere& ball) {
    const points::SphereEntry e = points::sphere_entry(ray, ball);
    if (!e.hit) return true;
    if (!best_entry || points::compare_entries(ray, ball, e, best_ball, *best_entry) < 0) {
      best_entry = e;
      best_ball = ball;
      best.hit = true;
      best.id = id;
      best.normal = points::point_hit_of(ray, id, ball, e).normal;
    }
    return true;
  });
  return best;
}

// The ray in index space as OpenVDB's worldToIndex takes it, (o - T) / s and d / s per axis in
// double, t kept: what a user hands a node DDA. Exact for the unit map.
Ray<double> index_ray_of(const Ray<double>& world_ray, const world::AxisMap& map) {
  Ray<double> index = world_ray;
  for (int a = 0; a < 3; ++a) {
    index.origin[a] = (world_ray.origin[a] - map.translation()[a]) / map.scale()[a];
    index.direction[a] = world_ray.direction[a] / map.scale()[a];
  }
  return index;
}

// A node or cell traversal that tests each visited index's points, stopping at the first index
// with a hit: the loop a user writes around math::DDA or the recipe. `traced` is the index-space
// ray the traversal steps; `ray` the world ray the balls are tested with.
template <class T, class Spheres>
PixelHit first_hit_by_lookup(const Spheres& spheres, const Ray<double>& ray, const Ray<T>& traced, Grid grid,
                             Mode mode) {
  PixelHit found;
  auto cursor = spheres.cursor();
  // trace() has no early exit: once a hit is found, the remaining entries are passed over.
  trace(traced, grid, mode, 4096, [&](const Entry<T>& entry) {
    if (!found.hit) found = nearest_in_cell(cursor, entry.ijk, ray);
  });
  return found;
}

// The reference a picture is compared with: every ball tested, the exact first (ties by index).
template <class Spheres>
PixelHit first_hit_of_all(const Spheres& spheres, std::size_t count, const Ray<double>& ray) {
  PixelHit best;
  std::optional<points::SphereEntry> best_entry;
  points::Sphere best_ball;
  for (std::uint64_t id = 0; id < count; ++id) {
    const points::Sphere ball = spheres.ball(id);
    const points::SphereEntry e = points::sphere_entry(ray, ball);
    if (e.hit && (!best_entry || points::compare_entries(ray, ball, e, best_ball, *best_entry) < 0)) {
      best_entry = e;
      best_ball = ball;
      best = {true, id, {}};
    }
  }
  return best;
}

Rgb shade(const PixelHit& hit) {
  if (!hit.hit) return {24, 26, 34};
  const double light[3] = {0.42, 0.5, 0.757};  // about unit length
  const double lambert = std::max(0.0, hit.normal[0] * light[0] + hit.normal[1] * light[1] + hit.normal[2] * light[2]);
  const double k = 0.22 + 0.78 * lambert;
  const std::uint64_t h = (hit.id + 1) * 0x9E3779B97F4A7C15ull;
  const auto channel = [&](int shift) { return static_cast<double>(90 + (h >> shift) % 166); };
  const double r = channel(56), g = channel(48), b = channel(40);
  return {static_cast<std::uint8_t>(r * k), static_cast<std::uint8_t>(g * k), static_cast<std::uint8_t>(b * k)};
}

struct MethodTally {
  const char* name;
  double seconds = 0;
  std::uint64_t rays = 0, hits = 0, missed = 0, other_ball = 0;
};

// Draws the three panels of a point set and prints their tallies (see the usage).
template <class Spheres>
int render(const Spheres& spheres, std::uint64_t count, const std::string& scene_name, const std::string& output,
           int size) {
  const auto scene = spheres.scene();
  const world::AxisMap& map = scene.map;
  // The view: the points' box grown by the largest radius and a voxel, seen along d.
  std::array<double, 3> lo{}, hi{};
  double voxel = 0;
  for (int a = 0; a < 3; ++a) voxel = std::max(voxel, std::fabs(map.scale()[a]));
  for (std::uint64_t n = 0; n < count; ++n) {
    const points::Sphere ball = spheres.ball(n);
    for (int a = 0; a < 3; ++a) {
      const double x = ball.center[a];
      lo[a] = n == 0 ? x : std::min(lo[a], x);
      hi[a] = n == 0 ? x : std::max(hi[a], x);
    }
  }
  const double margin = spheres.max_radius() + voxel;
  const double width = std::max(hi[0] - lo[0], hi[1] - lo[1]) + 2 * margin;
  const std::array<double, 3> direction{0.3, 0.2, -1};
  const double depth = hi[2] - lo[2] + 2 * margin;
  const auto pixel_ray = [&](int px, int py) {
    Ray<double> ray;
    // Each ray starts on the box's top plane and ends below its bottom; the window is shifted
    // back along d by half the depth so that the box's middle plane is centred in the picture.
    const double x = lo[0] - margin - direction[0] * depth / 2 + width * (px + 0.5) / size;
    const double y = hi[1] + margin - direction[1] * depth / 2 - width * (py + 0.5) / size;
    const double z_top = hi[2] + margin;
    ray.origin = {x, y, z_top};
    ray.direction = direction;
    ray.t0 = 0;
    ray.t1 = depth;
    return ray;
  };

  const int label = Canvas::text_height(2) + 12;
  Canvas canvas(3 * size + 4 * 8, size + label + 8, Rgb{12, 12, 16});
  // The reference: each pixel's first hit over every ball (no traversal), ties by index.
  std::vector<PixelHit> reference(static_cast<std::size_t>(size) * size);
  for (int py = 0; py < size; ++py)
    for (int px = 0; px < size; ++px)
      reference[static_cast<std::size_t>(py) * size + px] = first_hit_of_all(spheres, count, pixel_ray(px, py));
  std::array<MethodTally, 3> tallies{MethodTally{"node DDA"}, MethodTally{"seed, float"}, MethodTally{"celldda"}};
  const bool show_progress = 3.0 * size * size >= 250000 && isatty(STDERR_FILENO);
  for (int m = 0; m < 3; ++m) {
    MethodTally& tally = tallies[m];
    const int x0 = 8 + m * (size + 8), y0 = label;
    std::vector<PixelHit> hits(reference.size());
    const auto start = std::chrono::steady_clock::now();
    for (int py = 0; py < size; ++py) {
      for (int px = 0; px < size; ++px) {
        const Ray<double> ray = pixel_ray(px, py);
        PixelHit& hit = hits[static_cast<std::size_t>(py) * size + px];
        if (m == 2) {
          const std::optional<points::PointHit> h = points::first_hit(scene, ray);
          if (h) hit = {true, h->id, h->normal};
        } else if (m == 0) {
          hit = first_hit_by_lookup(spheres, ray, index_ray_of(ray, map), Grid{Convention::node, 0}, Mode::exact);
        } else {  // the user's ray in float, its index-space ray in float
          const Ray<double> rounded = converted<double>(converted<float>(ray));
          hit = first_hit_by_lookup(spheres, rounded, converted<float>(index_ray_of(rounded, map)),
                                    Grid{Convention::cell, 0}, Mode::seed);
        }
      }
      if (show_progress) {
        const int done = (m * size + py + 1) * 40 / (3 * size);
        std::fprintf(stderr, "\rrendering [%.*s%*s] %3d%%", done, "########################################",
                     40 - done, "", (m * size + py + 1) * 100 / (3 * size));
      }
    }
    tally.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    for (std::size_t p = 0; p < hits.size(); ++p) {
      ++tally.rays;
      tally.hits += hits[p].hit;
      if (reference[p].hit && !hits[p].hit) ++tally.missed;
      if (reference[p].hit && hits[p].hit && reference[p].id != hits[p].id) ++tally.other_ball;
      canvas.fill({x0 + static_cast<int>(p % size), y0 + static_cast<int>(p / size),
                   x0 + static_cast<int>(p % size) + 1, y0 + static_cast<int>(p / size) + 1},
                  shade(hits[p]));
    }
    canvas.text(x0, 6, 2, tally.name, Rgb{230, 230, 230});
  }
  if (show_progress) std::fputs("\n", stderr);
  const std::string error = write_png_file(output, canvas.width(), canvas.height(), canvas.pixels());
  if (!error.empty()) return refuse(error);
  std::printf("scene: %s, %llu points\n", scene_name.c_str(), (unsigned long long)count);
  for (const MethodTally& t : tallies)
    std::printf("%-12s %llu rays, %.0f rays/s, %llu hits; of the brute force's hits: %llu missed, %llu on "
                "another ball\n",
                t.name, (unsigned long long)t.rays, t.seconds > 0 ? static_cast<double>(t.rays) / t.seconds : 0.0,
                (unsigned long long)t.hits, (unsigned long long)t.missed, (unsigned long long)t.other_ball);
  std::printf("PNG %dx%d %s\n", canvas.width(), canvas.height(), output.c_str());
  return 0;
}

// The PointDataGrid of an OpenVDB file, drawn.
int render_grid(const std::string& path, const std::optional<std::string>& name, const vdb::PointDataRadii& radii,
                const std::string& output, int size) {
  PointDataFile file;
  std::string error;
  if (!load_point_data_grid(path, name, file, error)) return refuse(error);
  const vdb::PointDataSpheres spheres(*file.grid, radii);
  if (spheres.error() != vdb::PointSetError::none)
    return refuse(path + ": the grid '" + file.name + "': " + point_set_refusal(spheres));
  if (spheres.point_count() == 0) return refuse(path + ": the grid '" + file.name + "' holds no points");
  return render(spheres, spheres.point_count(), path + " '" + file.name + "'", output, size);
}

}  // namespace

int run_render_points(int argc, char** argv) {
  std::string output, points_path, grid_path, radius_attribute;
  std::optional<std::string> grid_name;  // none: the file's only grid
  bool has_radius = false;
  double radius = 0;
  int size = 360;
  std::uint64_t seed = 1;
  for (int i = 0; i < argc; ++i) {
    std::string arg = argv[i];
    if (arg == "-h" || arg == "--help") {
      std::fputs(render_points_usage, stdout);
      return 0;
    }
    std::string value;
    const std::size_t equals = arg.find('=');
    if (arg.rfind("--", 0) == 0 && equals != std::string::npos) {
      value = arg.substr(equals + 1);
      arg.resize(equals);
    } else if (arg == "--output" || arg == "-o" || arg == "--points" || arg == "--radius" || arg == "--size" ||
               arg == "--seed" || arg == "--grid" || arg == "--grid-name" || arg == "--radius-attribute") {
      if (i + 1 == argc) return refuse("missing value for " + arg);
      value = argv[++i];
    } else {
      return refuse("unknown option " + arg + "\ntry 'celldda render --help'");
    }
    char* end = nullptr;
    if (arg == "--output" || arg == "-o") {
      output = value;
    } else if (arg == "--points") {
      points_path = value;
    } else if (arg == "--grid") {
      grid_path = value;
    } else if (arg == "--grid-name") {
      grid_name = value;
    } else if (arg == "--radius-attribute") {
      if (value.empty()) return refuse("--radius-attribute takes an attribute name");
      radius_attribute = value;
    } else if (arg == "--radius") {
      radius = std::strtod(value.c_str(), &end);
      if (value.empty() || *end != '\0' || !(radius >= 0) || !std::isfinite(radius))
        return refuse("--radius takes a finite number >= 0, not " + value);
      has_radius = true;
    } else if (arg == "--size") {
      const long n = std::strtol(value.c_str(), &end, 10);
      if (value.empty() || *end != '\0' || n < 32 || n > 2048) return refuse("--size takes 32 to 2048, not " + value);
      size = static_cast<int>(n);
    } else if (arg == "--seed") {
      const unsigned long long n = std::strtoull(value.c_str(), &end, 10);
      if (value.empty() || value[0] == '-' || *end != '\0') return refuse("--seed takes a whole number, not " + value);
      seed = n;
    } else {
      return refuse("unknown option " + arg);
    }
  }
  if (output.empty()) return refuse("--output is required");
  if (!grid_path.empty()) {
    if (!points_path.empty()) return refuse("give one of --points FILE, --grid FILE");
    if (has_radius == !radius_attribute.empty())
      return refuse("--grid takes one of --radius R, --radius-attribute NAME");
    return render_grid(grid_path, grid_name, vdb::PointDataRadii{radius, radius_attribute}, output, size);
  }
  if (grid_name || !radius_attribute.empty())
    return refuse("--grid-name and --radius-attribute are for --grid");
  PointFile points;
  std::string error;
  if (points_path.empty()) {
    built_in_scene(seed, points);
  } else if (!read_point_file(points_path, has_radius, radius, points, error)) {
    return refuse(error);
  }
  if (points.size() == 0) return refuse(points_path + ": no points");
  ::openvdb::initialize();
  const auto transform = ::openvdb::math::Transform::createLinearTransform(1.0);
  const auto grid = ::openvdb::tools::createPointIndexGrid<::openvdb::tools::PointIndexGrid>(points, *transform);
  const vdb::PointRadii radii{radius, points.radii.empty() ? nullptr : &points.radii};
  const vdb::PointIndexSpheres<PointFile> spheres(*grid, points, radii);
  if (spheres.error() != vdb::PointSetError::none)
    return refuse((points_path.empty() ? std::string("built-in scene") : points_path) + ": " +
                  point_set_refusal(spheres));

  return render(spheres, points.size(), points_path.empty() ? "built-in, seed " + std::to_string(seed) : points_path,
                output, size);
}

}  // namespace celldda::tool
