#include "render_slice_command.hpp"

#include <algorithm>
#include <array>
#include <cerrno>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <iterator>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "canvas.hpp"
#include "celldda/trace.hpp"
#include "celldda/trace_text.hpp"
#include "png_file.hpp"

namespace celldda::tool {

const char* const render_slice_usage =
    "usage: celldda render --slice --output FILE.png [options]\n"
    "\n"
    "Draws one plane z = const of index space in three panels, each from a real traversal of\n"
    "one ray that lies in it (d_z = 0):\n"
    "  celldda    exact mode, cell convention: the cells whose points the ray can meet;\n"
    "  node DDA   exact mode, node convention on the ray as it is: what a correct math::DDA\n"
    "             or HDDA visits without the +1/2 offset (nodes: the wrong boxes for points);\n"
    "  seed       seed mode: a node DDA on the origin + (1/2, 1/2, 1/2) rounded in the ray's\n"
    "             precision, tMax += tDelta, ties by axis order (the recipe the seed used).\n"
    "Cell boundaries are solid lines, node boundaries dashed; a zero-length entry (t_enter ==\n"
    "t_exit) is outlined, with a dot where the ray touches its box; a cell of celldda's list\n"
    "that a method does not visit is outlined red (missed), an index it visits that celldda's\n"
    "list lacks is hatched red (extra; the node DDA's indices taken as cells, as a point\n"
    "lookup takes them). Prints one line: the plane, the ray, each method's entry count with\n"
    "its zero-length, missed and extra counts, the picture's size and FILE. The entries are\n"
    "trace's: 'celldda trace --precision P' with '--mode exact' (celldda), '--mode exact\n"
    "--convention node' (node DDA) and '--mode seed' (seed) lists the same ones.\n"
    "Exit status: 0 drawn, 2 bad arguments, a ray that cannot be drawn, or a file that\n"
    "cannot be written (then nothing is written: the picture is renamed into place whole).\n"
    "\n"
    "options:\n"
    "  --slice                  this drawing ('celldda render' draws nothing else yet).\n"
    "  --ray \"ox oy oz dx dy dz t0 t1\"\n"
    "                           the ray, read as trace reads a ray line; finite, dz = 0.\n"
    "                           Default \"-1.25 2.875 0 2 -1 0 0 3\": through three cell\n"
    "                           corners (ties: zero-length entries), past no node corner.\n"
    "  --precision float|double the ray's precision, for all three methods (the recipe's\n"
    "                           +1/2 rounds in it: from |o| = 2^23 on, in float, o + 1/2 is\n"
    "                           a whole number, half a voxel off). Default float.\n"
    "  --cells N                the view: N x N cells around the cell of the ray's midpoint,\n"
    "                           2 to 64. Default 8.\n"
    "  --pixels-per-cell P      8 to 256, N * P at most 2048. Default 48.\n"
    "  --output FILE, -o FILE   the PNG to write; required.\n"
    "  -h, --help               this text.\n";

namespace {

constexpr const char* built_in_ray = "-1.25 2.875 0 2 -1 0 0 3";
// trace's default cap: a ray that crosses more cells than this is no picture of one plane.
constexpr std::uint64_t max_entries = 1000000;
constexpr int max_panel_pixels = 2048;

struct SliceOptions {
  std::string ray = built_in_ray;
  text::Precision precision = text::Precision::float32;
  int cells = 8;
  int pixels_per_cell = 48;
  std::string output;
};

int refuse(const std::string& message) {
  std::fprintf(stderr, "celldda render --slice: %s\ntry 'celldda render --slice --help'\n", message.c_str());
  return 2;
}

bool parse_int(const std::string& text, int low, int high, int& out) {
  if (text.empty() || text[0] < '0' || text[0] > '9') return false;
  char* end = nullptr;
  errno = 0;
  const long value = std::strtol(text.c_str(), &end, 10);
  if (errno != 0 || *end != '\0' || value < low || value > high) return false;
  out = static_cast<int>(value);
  return true;
}

// The shortest decimal that reads back (strtof for float, strtod for double) as `v`: the ray
// as printed is the ray traced, and reads short.
std::string shortest(double v, text::Precision precision) {
  char buffer[40];
  for (int digits = 1; digits <= 17; ++digits) {
    std::snprintf(buffer, sizeof buffer, "%.*g", digits, v);
    const double back = precision == text::Precision::float32 ? static_cast<double>(std::strtof(buffer, nullptr))
                                                              : std::strtod(buffer, nullptr);
    if (back == v) break;
  }
  return buffer;
}

// One traversal of the three.
struct Method {
  const char* name;   // as printed
  const char* title;  // above its panel
  Grid grid;          // its lattice: the boxes its indices stand for
  Mode mode;
  Rgb fill;   // its visited boxes
  Rgb mark;   // its zero-length entries
};

const std::array<Method, 3> methods = {{
    {"celldda", "CELLDDA: EXACT, CELLS", {Convention::cell, 0}, Mode::exact, {168, 221, 181}, {27, 120, 55}},
    {"node DDA", "NODE DDA, NO +1/2 OFFSET", {Convention::node, 0}, Mode::exact, {166, 200, 238}, {33, 102, 172}},
    {"seed", "SEED: NODE DDA ON O + 1/2", {Convention::cell, 0}, Mode::seed, {253, 212, 158}, {217, 95, 14}},
}};

constexpr Rgb white{255, 255, 255};
constexpr Rgb black{0, 0, 0};
constexpr Rgb cell_line{85, 85, 85};
constexpr Rgb node_line{47, 111, 208};
constexpr Rgb wrong{215, 25, 28};

using Cell = std::pair<std::int64_t, std::int64_t>;  // (i, j) in the plane

// One entry of a traversal, as drawn.
struct Visit {
  Cell ij;
  double t_enter;
  bool zero_length;
};

// What one method visited, and how it compares with celldda's list.
struct Visits {
  std::vector<Visit> list;
  std::int64_t k = 0;  // the layer: every entry has it, since d_z = 0
  std::size_t zero_length = 0;
  std::vector<Cell> missed;  // in celldda's list, not in this one
  std::vector<Cell> extra;   // in this one, not in celldda's
};

template <class T>
std::string trace_method(const Ray<T>& ray, const Method& method, Visits& out) {
  const TraceResult result = trace(ray, method.grid, method.mode, max_entries, [&](const Entry<T>& e) {
    out.list.push_back({{e.ijk[0], e.ijk[1]}, static_cast<double>(e.t_enter), e.t_enter == e.t_exit});
    out.k = e.ijk[2];
    if (e.t_enter == e.t_exit) ++out.zero_length;
  });
  if (result.error != RayError::none) return std::string("the ray cannot be traced (") + method.name + "): " + describe(result.error);
  if (result.truncated)
    return "the ray crosses more than " + std::to_string(max_entries) + " cells (" + method.name + "): shorten [t0, t1]";
  return "";
}

void compare_with(const Visits& reference, Visits& visits) {
  std::set<Cell> ours, theirs;
  for (const Visit& v : visits.list) ours.insert(v.ij);
  for (const Visit& v : reference.list) theirs.insert(v.ij);
  std::set_difference(theirs.begin(), theirs.end(), ours.begin(), ours.end(), std::back_inserter(visits.missed));
  std::set_difference(ours.begin(), ours.end(), theirs.begin(), theirs.end(), std::back_inserter(visits.extra));
}

// The N x N cells of a panel and where they go on the canvas.
struct View {
  std::int64_t low_i = 0, low_j = 0;  // the lowest cell index on each axis
  int cells = 0;
  int pixels_per_cell = 0;
  int x0 = 0, y0 = 0;  // the panel's top-left pixel

  // Index-space x and y to canvas pixels: the view spans [low - 1/2, low + cells - 1/2).
  double x(double v) const { return x0 + (v - (static_cast<double>(low_i) - 0.5)) * pixels_per_cell; }
  double y(double v) const {
    return y0 + ((static_cast<double>(low_j + cells) - 0.5) - v) * pixels_per_cell;
  }
  PixelBox panel() const { return {x0, y0, x0 + side(), y0 + side()}; }
  int side() const { return cells * pixels_per_cell; }

  // The box of index (i, j) in `convention`: cell i spans [i - 1/2, i + 1/2), node i [i, i + 1).
  PixelBox box(Cell ij, Convention convention) const {
    const double low = convention == Convention::cell ? -0.5 : 0.0;
    const double i = static_cast<double>(ij.first), j = static_cast<double>(ij.second);
    return {pixel(x(i + low)), pixel(y(j + low + 1)), pixel(x(i + low + 1)), pixel(y(j + low))};
  }

  // Far-off boxes are clamped well outside any canvas, which keeps the int conversion defined.
  static int pixel(double v) { return static_cast<int>(std::lround(std::clamp(v, -1e7, 1e7))); }
};

constexpr int margin = 16;
constexpr int scale = 2;  // of the font, for titles and the legend
constexpr int line_height = 7 * scale + 6;
constexpr int title_lines = 3;
constexpr int legend_rows = 7;
constexpr int swatch_width = 44;

std::string format_count(std::size_t n, const char* what) { return std::to_string(n) + " " + what; }

// The three title lines of a method's panel.
std::array<std::string, title_lines> panel_titles(std::size_t m, const Visits& v, text::Precision precision) {
  const char* const boxes = methods[m].grid.convention == Convention::node ? "NODES" : "CELLS";
  std::array<std::string, title_lines> lines;
  lines[0] = methods[m].title;
  if (methods[m].mode == Mode::seed) lines[0] += precision == text::Precision::float32 ? ", FLOAT" : ", DOUBLE";
  lines[1] = format_count(v.list.size(), boxes) + ", " + format_count(v.zero_length, "ZERO-LENGTH");
  lines[2] = m == 0 ? "THE CONTRACT'S LIST"
                    : format_count(v.missed.size(), "CELLS MISSED") + ", " + format_count(v.extra.size(), "EXTRA");
  return lines;
}

const std::array<const char*, legend_rows> legend = {{
    "CELL BOUNDARIES: CELL I SPANS [I - 1/2, I + 1/2), THE BOX POINT GRIDS BUCKET POINTS IN",
    "NODE BOUNDARIES (DASHED): NODE I SPANS [I, I + 1), THE BOX A NODE DDA STEPS THROUGH",
    "THE RAY FROM ITS START (DOT) AT T0; AXIS NUMBERS: INDEX I AT THE CENTRE OF CELL I",
    "BOXES VISITED BY CELLDDA, BY THE NODE DDA, BY THE SEED RECIPE",
    "ZERO-LENGTH ENTRY (T_ENTER = T_EXIT): ITS BOX OUTLINED, A DOT WHERE THE RAY TOUCHES IT",
    "MISSED: A CELL OF CELLDDA'S LIST THE METHOD NEVER VISITS: ITS POINTS ARE NEVER TESTED",
    "EXTRA: AN INDEX THE METHOD VISITS THAT CELLDDA'S LIST LACKS (A NODE'S INDEX TAKEN AS A CELL)",
}};

void draw_legend_swatch(Canvas& canvas, int row, int x, int y) {
  const int middle = y + 7 * scale / 2;
  const PixelBox box{x, middle - 9, x + swatch_width, middle + 9};
  switch (row) {
    case 0: canvas.horizontal_line(middle, x, x + swatch_width, 2, 0, cell_line); break;
    case 1: canvas.horizontal_line(middle, x, x + swatch_width, 2, 5, node_line); break;
    case 2:
      canvas.segment(x + 4, middle, x + swatch_width, middle, 3, black);
      canvas.disc(x + 4, middle, 5, black);
      break;
    case 3:
      for (int m = 0; m < 3; ++m)
        canvas.fill({x + m * 15, box.y0, x + m * 15 + 13, box.y1}, methods[static_cast<std::size_t>(m)].fill);
      break;
    case 4:
      canvas.outline(box, 3, methods[0].mark);
      canvas.disc(box.x0 + 1, box.y1 - 1, 6, black);
      canvas.disc(box.x0 + 1, box.y1 - 1, 4, methods[0].mark);
      break;
    case 5: canvas.outline(box, 3, wrong); break;
    default:
      canvas.outline(box, 1, wrong);
      canvas.hatch(box, 8, wrong);
      break;
  }
}

// The number labels of a panel's cells: every `step`-th index, at font scale `scale`.
struct Labels {
  int scale = 1;
  int step = 1;
  int width = 0;  // of the widest label, at `scale`
};

Labels choose_labels(const View& view) {
  int widest = 0;
  for (std::int64_t low : {view.low_i, view.low_j})
    for (std::int64_t i = low; i < low + view.cells; ++i)
      widest = std::max(widest, Canvas::text_width(std::to_string(i), 1));
  Labels labels;
  const int p = view.pixels_per_cell;
  if (2 * widest + 6 <= p && Canvas::text_height(2) + 4 <= p) labels.scale = 2;
  labels.width = widest * labels.scale;
  labels.step = std::max(1, (labels.width + 6 + p - 1) / p);
  return labels;
}

template <class T>
int draw(const SliceOptions& options, const Ray<T>& ray) {
  std::array<Visits, 3> visits;
  for (std::size_t m = 0; m < methods.size(); ++m) {
    const std::string problem = trace_method(ray, methods[m], visits[m]);
    if (!problem.empty()) return refuse(problem);
  }
  for (std::size_t m = 1; m < methods.size(); ++m) compare_with(visits[0], visits[m]);

  // The ray in double for drawing only (every float widens exactly); the cells come from the
  // traversals above.
  const auto at = [&](double t, int a) {
    return static_cast<double>(ray.origin[a]) + t * static_cast<double>(ray.direction[a]);
  };
  const double t0 = ray.t0, t1 = ray.t1;
  const double t_middle = t0 / 2 + t1 / 2;
  View view;
  view.cells = options.cells;
  view.pixels_per_cell = options.pixels_per_cell;
  const auto low_of = [&](double v) {
    const double centre = std::clamp(std::floor(v + 0.5), -0x1p31, 0x1p31);
    return static_cast<std::int64_t>(centre) - (options.cells - 1) / 2;
  };
  view.low_i = low_of(at(t_middle, 0));
  view.low_j = low_of(at(t_middle, 1));

  const Labels labels = choose_labels(view);
  const int gutter = labels.width + 10;
  std::array<std::array<std::string, title_lines>, 3> titles;
  int column = gutter + view.side();
  for (std::size_t m = 0; m < methods.size(); ++m) {
    titles[m] = panel_titles(m, visits[m], options.precision);
    for (const std::string& line : titles[m]) column = std::max(column, gutter + Canvas::text_width(line, scale));
  }
  const std::string z = shortest(static_cast<double>(ray.origin[2]), options.precision);
  const auto number = [&](T v) { return shortest(static_cast<double>(v), options.precision); };
  const std::array<std::string, 2> header = {
      "PLANE Z = " + z + " OF INDEX SPACE: CELL LAYER K = " + std::to_string(visits[0].k) +
          ", NODE LAYER K = " + std::to_string(visits[1].k),
      "RAY O = (" + number(ray.origin[0]) + ", " + number(ray.origin[1]) + ", " + z + "), D = (" +
          number(ray.direction[0]) + ", " + number(ray.direction[1]) + ", 0), T IN [" + number(ray.t0) + ", " +
          number(ray.t1) + "], " + (options.precision == text::Precision::float32 ? "FLOAT" : "DOUBLE")};
  const int gap = 24;
  int width = 2 * margin + 3 * column + 2 * gap;
  for (const std::string& line : header) width = std::max(width, 2 * margin + Canvas::text_width(line, scale));
  for (const char* line : legend)
    width = std::max(width, 2 * margin + swatch_width + 12 + Canvas::text_width(line, scale));
  const int panels_top = margin + 2 * line_height + 12 + title_lines * line_height;
  const int legend_top = panels_top + view.side() + Canvas::text_height(labels.scale) + 8 + 20;
  const int height = legend_top + legend_rows * (line_height + 4) + margin;

  Canvas canvas(width, height, white);
  for (std::size_t n = 0; n < header.size(); ++n)
    canvas.text(margin, margin + static_cast<int>(n) * line_height, scale, header[n], black);
  for (std::size_t m = 0; m < methods.size(); ++m) {
    const Method& method = methods[m];
    const int left = margin + static_cast<int>(m) * (column + gap);
    for (int n = 0; n < title_lines; ++n)
      canvas.text(left + gutter, panels_top - (title_lines - n) * line_height, scale,
                  titles[m][static_cast<std::size_t>(n)], n == 0 ? black : method.mark);
    view.x0 = left + gutter;
    view.y0 = panels_top;
    canvas.clip_to(view.panel());
    for (const Visit& v : visits[m].list)
      if (!v.zero_length) canvas.fill(view.box(v.ij, method.grid.convention), method.fill);
    for (const Cell& c : visits[m].extra) canvas.hatch(view.box(c, Convention::cell), 8, wrong);
    for (int n = 0; n <= view.cells; ++n) {
      const int at_cell = view.x0 + n * view.pixels_per_cell, at_row = view.y0 + n * view.pixels_per_cell;
      canvas.vertical_line(at_cell, view.y0, view.y0 + view.side(), 2, 0, cell_line);
      canvas.horizontal_line(at_row, view.x0, view.x0 + view.side(), 2, 0, cell_line);
    }
    for (int n = 0; n < view.cells; ++n) {
      const double index_i = static_cast<double>(view.low_i + n), index_j = static_cast<double>(view.low_j + n);
      canvas.vertical_line(View::pixel(view.x(index_i)), view.y0, view.y0 + view.side(), 2, 5, node_line);
      canvas.horizontal_line(View::pixel(view.y(index_j)), view.x0, view.x0 + view.side(), 2, 5, node_line);
    }
    for (const Cell& c : visits[m].missed) canvas.outline(view.box(c, Convention::cell), 3, wrong);
    for (const Visit& v : visits[m].list)
      if (v.zero_length) canvas.outline(view.box(v.ij, method.grid.convention), 3, method.mark);
    canvas.segment(view.x(at(t0, 0)), view.y(at(t0, 1)), view.x(at(t1, 0)), view.y(at(t1, 1)), 3, black);
    canvas.disc(view.x(at(t0, 0)), view.y(at(t0, 1)), 5, black);
    for (const Visit& v : visits[m].list) {
      if (!v.zero_length) continue;
      canvas.disc(view.x(at(v.t_enter, 0)), view.y(at(v.t_enter, 1)), 6, black);
      canvas.disc(view.x(at(v.t_enter, 0)), view.y(at(v.t_enter, 1)), 4, method.mark);
    }
    canvas.clip_to_canvas();
    const PixelBox panel = view.panel();
    canvas.outline({panel.x0 - 1, panel.y0 - 1, panel.x1 + 1, panel.y1 + 1}, 1, black);
    for (int n = 0; n < view.cells; n += labels.step) {
      const std::string i = std::to_string(view.low_i + n), j = std::to_string(view.low_j + n);
      const int x = View::pixel(view.x(static_cast<double>(view.low_i + n)));
      const int y = View::pixel(view.y(static_cast<double>(view.low_j + n)));
      canvas.text(x - Canvas::text_width(i, labels.scale) / 2, panel.y1 + 6, labels.scale, i, black);
      canvas.text(panel.x0 - 6 - Canvas::text_width(j, labels.scale), y - Canvas::text_height(labels.scale) / 2,
                  labels.scale, j, black);
    }
  }
  for (int row = 0; row < legend_rows; ++row) {
    const int y = legend_top + row * (line_height + 4);
    draw_legend_swatch(canvas, row, margin, y);
    canvas.text(margin + swatch_width + 12, y, scale, legend[static_cast<std::size_t>(row)], black);
  }

  const std::string problem = write_png_file(options.output, canvas.width(), canvas.height(), canvas.pixels());
  if (!problem.empty()) return refuse("cannot write " + options.output + ": " + problem);
  std::string ray_text;
  for (int a = 0; a < 3; ++a) ray_text += number(ray.origin[a]) + " ";
  for (int a = 0; a < 3; ++a) ray_text += number(ray.direction[a]) + " ";
  ray_text += number(ray.t0) + " " + number(ray.t1);
  std::printf("drew plane z = %s (%s), ray \"%s\": celldda %zu cells (%zu zero-length)", z.c_str(),
              options.precision == text::Precision::float32 ? "float" : "double", ray_text.c_str(),
              visits[0].list.size(), visits[0].zero_length);
  for (std::size_t m = 1; m < methods.size(); ++m)
    std::printf("; %s %zu entries (%zu zero-length, %zu missed, %zu extra)", methods[m].name, visits[m].list.size(),
                visits[m].zero_length, visits[m].missed.size(), visits[m].extra.size());
  std::printf("; PNG %dx%d %s\n", canvas.width(), canvas.height(), options.output.c_str());
  return 0;
}

}  // namespace

bool asks_for_slice(int argc, char** argv) {
  for (int i = 0; i < argc; ++i) {
    const std::string arg = argv[i];
    if (arg == "--") return false;
    if (arg == "--slice") return true;
  }
  return false;
}

int run_render_slice(int argc, char** argv) {
  SliceOptions options;
  for (int i = 0; i < argc; ++i) {
    std::string arg = argv[i];
    if (arg == "-h" || arg == "--help") {
      std::fputs(render_slice_usage, stdout);
      return 0;
    }
    if (arg == "--slice") continue;
    std::string value;
    const std::size_t equals = arg.find('=');
    if (arg.rfind("--", 0) == 0 && equals != std::string::npos) {
      value = arg.substr(equals + 1);
      arg.resize(equals);
    } else if (arg == "--ray" || arg == "--precision" || arg == "--cells" || arg == "--pixels-per-cell" ||
               arg == "--output" || arg == "-o") {
      if (i + 1 == argc) return refuse("missing value for " + arg);
      value = argv[++i];
    } else {
      return refuse("unknown option " + arg);
    }
    if (arg == "--ray") {
      options.ray = value;
    } else if (arg == "--precision") {
      if (value == "float") options.precision = text::Precision::float32;
      else if (value == "double") options.precision = text::Precision::float64;
      else return refuse("--precision takes float or double, not " + value);
    } else if (arg == "--cells") {
      if (!parse_int(value, 2, 64, options.cells)) return refuse("--cells takes an integer from 2 to 64, not " + value);
    } else if (arg == "--pixels-per-cell") {
      if (!parse_int(value, 8, 256, options.pixels_per_cell))
        return refuse("--pixels-per-cell takes an integer from 8 to 256, not " + value);
    } else if (arg == "--output" || arg == "-o") {
      if (value.empty()) return refuse("--output takes a file name");
      options.output = value;
    } else {
      return refuse("unknown option " + arg);
    }
  }
  if (options.output.empty()) return refuse("--output is required");
  if (options.cells * options.pixels_per_cell > max_panel_pixels)
    return refuse("--cells times --pixels-per-cell is at most " + std::to_string(max_panel_pixels) + ", not " +
                  std::to_string(options.cells * options.pixels_per_cell));
  std::array<double, 8> values{};
  if (text::parse_line(options.ray.c_str(), options.precision, values) != text::LineKind::ray)
    return refuse("--ray takes eight numbers \"ox oy oz dx dy dz t0 t1\", not \"" + options.ray + "\"");
  for (double v : values)
    if (!std::isfinite(v))
      return refuse("--ray \"" + options.ray + "\" holds a non-finite number (in " +
                    (options.precision == text::Precision::float32 ? "float" : "double") + ")");
  if (values[5] != 0)
    return refuse("--ray must lie in a plane z = const: its dz is " + shortest(values[5], options.precision) + ", not 0");
  if (options.precision == text::Precision::float32) return draw(options, text::to_ray<float>(values));
  return draw(options, text::to_ray<double>(values));
}

}  // namespace celldda::tool
