#include "png_file.hpp"

#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>

#include <png.h>
#include <sys/stat.h>
#include <unistd.h>

namespace celldda::tool {

std::string write_png_file(const std::string& path, int width, int height, const std::vector<std::uint8_t>& rgb) {
  std::string temporary = path + ".tmp-XXXXXX";
  const int descriptor = mkstemp(temporary.data());
  if (descriptor < 0) return std::strerror(errno);
  // mkstemp makes the file private (0600); the picture gets the permissions a new file of the
  // user's gets (0666 less the umask), as fopen would have given it.
  const mode_t mask = umask(0);
  umask(mask);
  fchmod(descriptor, 0666 & ~mask);
  std::FILE* file = fdopen(descriptor, "wb");
  if (file == nullptr) {
    const std::string why = std::strerror(errno);
    close(descriptor);
    unlink(temporary.c_str());
    return why;
  }
  png_image image;
  std::memset(&image, 0, sizeof image);
  image.version = PNG_IMAGE_VERSION;
  image.width = static_cast<png_uint_32>(width);
  image.height = static_cast<png_uint_32>(height);
  image.format = PNG_FORMAT_RGB;
  const bool written = png_image_write_to_stdio(&image, file, 0, rgb.data(), 0, nullptr) != 0;
  std::string why = written ? "" : image.message;
  errno = 0;
  if (std::fflush(file) != 0 && why.empty()) why = std::strerror(errno);
  if (std::fclose(file) != 0 && why.empty()) why = std::strerror(errno);
  if (why.empty() && std::rename(temporary.c_str(), path.c_str()) != 0) why = std::strerror(errno);
  if (!why.empty()) unlink(temporary.c_str());
  png_image_free(&image);
  return why;
}

}  // namespace celldda::tool
