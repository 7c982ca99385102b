// The input loop both `celldda trace` forms share: every ray line of every input, in order.
#pragma once

#include <array>
#include <cstdint>
#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include "celldda/ray.hpp"
#include "celldda/trace_text.hpp"
#include "line_reader.hpp"

namespace celldda::tool {

/// Reads every line of `readers` in order and calls answer(ray, n) for ray line n, with a
/// Ray<float> or a Ray<double> as `precision` says; an unreadable line gets 'error n <reason>';
/// blank and comment lines are skipped and not counted. answer returns whether the ray was
/// answered whole. Standard output is buffered and flushed at the end. Returns the exit status:
/// 0 when every line was answered whole, 1 otherwise.
/// `ray` in precision To, each number converted by a cast: exact when widening float to double,
/// rounded to nearest when narrowing.
template <class To, class From>
Ray<To> converted(const Ray<From>& ray) {
  Ray<To> out;
  for (int a = 0; a < 3; ++a) {
    out.origin[a] = static_cast<To>(ray.origin[a]);
    out.direction[a] = static_cast<To>(ray.direction[a]);
  }
  out.t0 = static_cast<To>(ray.t0);
  out.t1 = static_cast<To>(ray.t1);
  return out;
}

/// Opens every input of `paths` in order ("-" is standard input) into `readers`; false, with
/// `unopened` naming it, at the first that cannot be opened.
inline bool open_inputs(const std::vector<std::string>& paths, std::vector<std::unique_ptr<LineReader>>& readers,
                        std::string& unopened) {
  for (const std::string& path : paths) {
    readers.push_back(std::make_unique<LineReader>(path));
    if (!readers.back()->ok()) {
      unopened = path;
      return false;
    }
  }
  return true;
}

template <class Answer>
int answer_input_rays(std::vector<std::unique_ptr<LineReader>>& readers, text::Precision precision,
                      Answer&& answer) {
  static char output_buffer[1 << 16];
  std::setvbuf(stdout, output_buffer, _IOFBF, sizeof output_buffer);
  bool all_whole = true;
  std::uint64_t n = 0;
  std::string line;
  std::array<double, 8> values{};
  for (auto& reader : readers) {
    while (reader->next(line)) {
      const text::LineKind kind = text::parse_line(line.c_str(), precision, values);
      if (kind == text::LineKind::skip) continue;
      if (kind == text::LineKind::unreadable) {
        text::print_error(stdout, n, text::unreadable_reason);
        all_whole = false;
      } else if (precision == text::Precision::float32) {
        all_whole = answer(text::to_ray<float>(values), n) && all_whole;
      } else {
        all_whole = answer(text::to_ray<double>(values), n) && all_whole;
      }
      ++n;
    }
  }
  std::fflush(stdout);
  return all_whole ? 0 : 1;
}

}  // namespace celldda::tool
