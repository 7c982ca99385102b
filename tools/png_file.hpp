// Writes an RGB picture as a PNG file (libpng), whole or not at all.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace celldda::tool {

/// Writes `rgb` (width x height pixels, row-major from the top, r g b bytes) to `path` as an
/// 8-bit RGB PNG. The picture goes to a temporary file beside `path`, which is renamed to
/// `path` only once written whole, so `path` is never left half-written and an existing file
/// is replaced only by a complete one. Returns an empty string, or why it could not write.
std::string write_png_file(const std::string& path, int width, int height, const std::vector<std::uint8_t>& rgb);

}  // namespace celldda::tool
