// Reads a PNG file whole with libpng (signature, every chunk's CRC, the compressed pixels) and
// prints "png WIDTH HEIGHT colours N FORMAT": the picture's size, how many distinct colours it
// holds, and rgb, rgba, gray or gray-alpha as stored. Exit status 1 when libpng cannot read it.
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <set>
#include <vector>

#include <png.h>

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fputs("usage: celldda_png_read_check FILE.png\n", stderr);
    return 2;
  }
  png_image image;
  std::memset(&image, 0, sizeof image);
  image.version = PNG_IMAGE_VERSION;
  if (png_image_begin_read_from_file(&image, argv[1]) == 0) {
    std::fprintf(stderr, "%s: %s\n", argv[1], image.message);
    return 1;
  }
  const bool colour = (image.format & PNG_FORMAT_FLAG_COLOR) != 0;
  const bool alpha = (image.format & PNG_FORMAT_FLAG_ALPHA) != 0;
  const char* const stored = colour ? (alpha ? "rgba" : "rgb") : (alpha ? "gray-alpha" : "gray");
  image.format = PNG_FORMAT_RGB;
  std::vector<png_byte> pixels(PNG_IMAGE_SIZE(image));
  if (png_image_finish_read(&image, nullptr, pixels.data(), 0, nullptr) == 0) {
    std::fprintf(stderr, "%s: %s\n", argv[1], image.message);
    return 1;
  }
  std::set<std::uint32_t> colours;
  for (std::size_t i = 0; i + 2 < pixels.size(); i += 3)
    colours.insert(std::uint32_t{pixels[i]} << 16 | std::uint32_t{pixels[i + 1]} << 8 | pixels[i + 2]);
  std::printf("png %u %u colours %zu %s\n", static_cast<unsigned>(image.width), static_cast<unsigned>(image.height),
              colours.size(), stored);
  return 0;
}
