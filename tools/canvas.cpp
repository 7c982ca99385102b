#include "canvas.hpp"

#include <algorithm>
#include <cmath>

#include "bitmap_font.hpp"

namespace celldda::tool {

Canvas::Canvas(int width, int height, Rgb background)
    : width_(width), height_(height), clip_{0, 0, width, height},
      pixels_(static_cast<std::size_t>(width) * static_cast<std::size_t>(height) * 3) {
  for (std::size_t i = 0; i < pixels_.size(); i += 3) {
    pixels_[i] = background.r;
    pixels_[i + 1] = background.g;
    pixels_[i + 2] = background.b;
  }
}

void Canvas::clip_to(PixelBox box) {
  clip_ = {std::max(box.x0, 0), std::max(box.y0, 0), std::min(box.x1, width_), std::min(box.y1, height_)};
}

void Canvas::clip_to_canvas() { clip_ = {0, 0, width_, height_}; }

PixelBox Canvas::clipped(PixelBox box) const {
  return {std::max(box.x0, clip_.x0), std::max(box.y0, clip_.y0), std::min(box.x1, clip_.x1),
          std::min(box.y1, clip_.y1)};
}

void Canvas::put(int x, int y, Rgb colour) {
  if (x < clip_.x0 || x >= clip_.x1 || y < clip_.y0 || y >= clip_.y1) return;
  const std::size_t at = (static_cast<std::size_t>(y) * static_cast<std::size_t>(width_) + static_cast<std::size_t>(x)) * 3;
  pixels_[at] = colour.r;
  pixels_[at + 1] = colour.g;
  pixels_[at + 2] = colour.b;
}

void Canvas::fill(PixelBox box, Rgb colour) {
  const PixelBox b = clipped(box);
  for (int y = b.y0; y < b.y1; ++y)
    for (int x = b.x0; x < b.x1; ++x) put(x, y, colour);
}

void Canvas::outline(PixelBox box, int thickness, Rgb colour) {
  fill({box.x0, box.y0, box.x1, std::min(box.y0 + thickness, box.y1)}, colour);
  fill({box.x0, std::max(box.y1 - thickness, box.y0), box.x1, box.y1}, colour);
  fill({box.x0, box.y0, std::min(box.x0 + thickness, box.x1), box.y1}, colour);
  fill({std::max(box.x1 - thickness, box.x0), box.y0, box.x1, box.y1}, colour);
}

void Canvas::hatch(PixelBox box, int spacing, Rgb colour) {
  const PixelBox b = clipped(box);
  for (int y = b.y0; y < b.y1; ++y)
    for (int x = b.x0; x < b.x1; ++x)
      if ((x + y) % spacing < 2) put(x, y, colour);
}

void Canvas::vertical_line(int x, int y0, int y1, int thickness, int dash, Rgb colour) {
  for (int y = y0; y < y1; ++y) {
    if (dash > 0 && (y / dash) % 2 == 1) continue;
    for (int dx = 0; dx < thickness; ++dx) put(x - thickness / 2 + dx, y, colour);
  }
}

void Canvas::horizontal_line(int y, int x0, int x1, int thickness, int dash, Rgb colour) {
  for (int x = x0; x < x1; ++x) {
    if (dash > 0 && (x / dash) % 2 == 1) continue;
    for (int dy = 0; dy < thickness; ++dy) put(x, y - thickness / 2 + dy, colour);
  }
}

void Canvas::segment(double ax, double ay, double bx, double by, double width, Rgb colour) {
  // Clip the segment to the clip box grown by the half width first (Liang-Barsky), so that a
  // segment reaching far outside costs only the pixels near the box, and the distances below
  // are taken from nearby end points.
  const double grow = width / 2 + 1;
  const double low[2] = {clip_.x0 - grow, clip_.y0 - grow};
  const double high[2] = {clip_.x1 + grow, clip_.y1 + grow};
  const double start[2] = {ax, ay};
  const double delta[2] = {bx - ax, by - ay};
  double u0 = 0, u1 = 1;
  for (int a = 0; a < 2; ++a) {
    if (delta[a] == 0) {
      if (start[a] < low[a] || start[a] > high[a]) return;
      continue;
    }
    double ua = (low[a] - start[a]) / delta[a];
    double ub = (high[a] - start[a]) / delta[a];
    if (ua > ub) std::swap(ua, ub);
    u0 = std::max(u0, ua);
    u1 = std::min(u1, ub);
    if (u0 > u1) return;
  }
  const double px = ax + u0 * delta[0], py = ay + u0 * delta[1];
  const double qx = ax + u1 * delta[0], qy = ay + u1 * delta[1];
  const double ex = qx - px, ey = qy - py;
  const double length2 = ex * ex + ey * ey;
  const PixelBox b = clipped({static_cast<int>(std::floor(std::min(px, qx) - grow)),
                              static_cast<int>(std::floor(std::min(py, qy) - grow)),
                              static_cast<int>(std::ceil(std::max(px, qx) + grow)),
                              static_cast<int>(std::ceil(std::max(py, qy) + grow))});
  const double r2 = width * width / 4;
  for (int y = b.y0; y < b.y1; ++y) {
    for (int x = b.x0; x < b.x1; ++x) {
      const double cx = x + 0.5 - px, cy = y + 0.5 - py;
      const double u = length2 > 0 ? std::clamp((cx * ex + cy * ey) / length2, 0.0, 1.0) : 0.0;
      const double dx = cx - u * ex, dy = cy - u * ey;
      if (dx * dx + dy * dy <= r2) put(x, y, colour);
    }
  }
}

void Canvas::disc(double cx, double cy, double radius, Rgb colour) {
  // Far outside the canvas (a point of a ray far away): nothing to draw, and no int overflow.
  if (!(cx + radius >= clip_.x0 && cx - radius <= clip_.x1 && cy + radius >= clip_.y0 && cy - radius <= clip_.y1))
    return;
  const PixelBox b = clipped({static_cast<int>(std::floor(cx - radius)), static_cast<int>(std::floor(cy - radius)),
                              static_cast<int>(std::ceil(cx + radius)) + 1, static_cast<int>(std::ceil(cy + radius)) + 1});
  for (int y = b.y0; y < b.y1; ++y) {
    for (int x = b.x0; x < b.x1; ++x) {
      const double dx = x + 0.5 - cx, dy = y + 0.5 - cy;
      if (dx * dx + dy * dy <= radius * radius) put(x, y, colour);
    }
  }
}

void Canvas::text(int x, int y, int scale, const std::string& line, Rgb colour) {
  for (std::size_t n = 0; n < line.size(); ++n) {
    const Glyph& rows = glyph(line[n]);
    const int left = x + static_cast<int>(n) * glyph_advance * scale;
    for (int row = 0; row < glyph_height; ++row)
      for (int column = 0; column < glyph_width; ++column)
        if (rows[row] & (0x10 >> column))
          fill({left + column * scale, y + row * scale, left + (column + 1) * scale, y + (row + 1) * scale}, colour);
  }
}

int Canvas::text_width(const std::string& line, int scale) {
  return line.empty() ? 0 : (static_cast<int>(line.size()) * glyph_advance - 1) * scale;
}

int Canvas::text_height(int scale) { return glyph_height * scale; }

}  // namespace celldda::tool
