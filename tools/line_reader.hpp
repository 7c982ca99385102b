// Reads text input line by line, of any length, from a file or standard input.
#pragma once

#include <cstddef>
#include <cstdio>
#include <string>

namespace celldda::tool {

/// Owns an open input (or borrows stdin) and yields its lines without their newline.
class LineReader {
 public:
  /// Opens `path`; "-" is standard input. ok() tells whether it opened.
  explicit LineReader(const std::string& path);
  ~LineReader();
  LineReader(const LineReader&) = delete;
  LineReader& operator=(const LineReader&) = delete;

  bool ok() const { return file_ != nullptr; }
  /// The next line into `line`; false at the end of input.
  bool next(std::string& line);

 private:
  std::FILE* file_;
  bool owned_;
  char* buffer_ = nullptr;  // getline's, reused from line to line
  std::size_t capacity_ = 0;
};

}  // namespace celldda::tool
