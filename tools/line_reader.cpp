#include "line_reader.hpp"

#include <cstdlib>
#include <sys/types.h>

namespace celldda::tool {

LineReader::LineReader(const std::string& path)
    : file_(path == "-" ? stdin : std::fopen(path.c_str(), "r")), owned_(path != "-") {}

LineReader::~LineReader() {
  if (owned_ && file_ != nullptr) std::fclose(file_);
  std::free(buffer_);
}

bool LineReader::next(std::string& line) {
  const ssize_t length = ::getline(&buffer_, &capacity_, file_);
  if (length < 0) return false;
  line.assign(buffer_, static_cast<std::size_t>(length));
  if (!line.empty() && line.back() == '\n') line.pop_back();
  // A NUL byte would end the line early for the C parsers and hide what follows it; as a
  // non-number character it makes the line unreadable instead.
  for (char& c : line)
    if (c == '\0') c = '?';
  return true;
}

}  // namespace celldda::tool
