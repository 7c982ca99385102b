// A 5x7 bitmap font for the labels of the tool's pictures: capitals, digits and the
// punctuation numbers and interval notation need. Lower-case letters are drawn as capitals.
#pragma once

#include <array>
#include <cstdint>

namespace celldda::tool {

/// One glyph: 7 rows, top first; bit 4 of a row is its leftmost of 5 columns.
using Glyph = std::array<std::uint8_t, 7>;

/// Glyph width and height in font pixels, and the advance from one character to the next.
inline constexpr int glyph_width = 5;
inline constexpr int glyph_height = 7;
inline constexpr int glyph_advance = 6;

/// The glyph of `c`; a character the font lacks is drawn as '?'.
const Glyph& glyph(char c);

}  // namespace celldda::tool
