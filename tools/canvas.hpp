// An RGB raster for the tool's diagrams: filled and outlined boxes, hatching, solid and dashed
// lattice lines, thick segments, discs and bitmap-font text, all clipped to a settable box.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace celldda::tool {

/// A colour, 8 bits a channel.
struct Rgb {
  std::uint8_t r = 0, g = 0, b = 0;
};

/// A box of pixels, half-open: x0 <= x < x1, y0 <= y < y1 (y grows downwards).
struct PixelBox {
  int x0 = 0, y0 = 0, x1 = 0, y1 = 0;
};

/// The picture: width x height pixels, row-major, three bytes a pixel.
class Canvas {
 public:
  /// A canvas of one colour. width and height must be positive.
  Canvas(int width, int height, Rgb background);

  int width() const { return width_; }
  int height() const { return height_; }
  /// The pixels, row by row from the top, r g b each.
  const std::vector<std::uint8_t>& pixels() const { return pixels_; }

  /// Every later drawing stays inside `box` (and the canvas) until the next call.
  void clip_to(PixelBox box);
  /// Drawing reaches the whole canvas again.
  void clip_to_canvas();

  void fill(PixelBox box, Rgb colour);
  /// A frame `thickness` pixels wide just inside `box`.
  void outline(PixelBox box, int thickness, Rgb colour);
  /// Diagonal stripes across `box`: 2 pixels wide, one every `spacing` pixels.
  void hatch(PixelBox box, int spacing, Rgb colour);
  /// A vertical line at columns x - thickness/2 .. of rows y0 .. y1-1; dashed when `dash` > 0
  /// (dash pixels on, dash pixels off, counted from y = 0).
  void vertical_line(int x, int y0, int y1, int thickness, int dash, Rgb colour);
  /// The horizontal counterpart of vertical_line (dashes counted from x = 0).
  void horizontal_line(int y, int x0, int x1, int thickness, int dash, Rgb colour);
  /// The points within width/2 of the segment a-b (pixel centres at half-integers).
  void segment(double ax, double ay, double bx, double by, double width, Rgb colour);
  /// The points within `radius` of (cx, cy).
  void disc(double cx, double cy, double radius, Rgb colour);
  /// `line` in the bitmap font, each font pixel `scale` x `scale`, its top-left corner at (x, y).
  void text(int x, int y, int scale, const std::string& line, Rgb colour);

  /// The width in pixels that text() takes for `line` at `scale`.
  static int text_width(const std::string& line, int scale);
  /// The height in pixels of one line of text at `scale`.
  static int text_height(int scale);

 private:
  void put(int x, int y, Rgb colour);
  PixelBox clipped(PixelBox box) const;

  int width_;
  int height_;
  PixelBox clip_;
  std::vector<std::uint8_t> pixels_;
};

}  // namespace celldda::tool
