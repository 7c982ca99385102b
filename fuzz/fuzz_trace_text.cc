// libFuzzer target: the trace text format (contract section 5). Any bytes, split into lines,
// go through text::parse_line in both precisions without a crash; a line read as a ray,
// printed with %a and read again, gives the same bits (a NaN: a NaN of the same sign; a
// float line: floats), and print_entry's times read back as printed (-0 as +0).
#include <array>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>

#include "celldda/trace_text.hpp"

namespace {

using celldda::text::Precision;

bool same_value(double a, double b) {
  if (std::isnan(a) || std::isnan(b))
    return std::isnan(a) && std::isnan(b) && std::signbit(a) == std::signbit(b);
  return std::memcmp(&a, &b, sizeof a) == 0;
}

[[noreturn]] void fail(const std::string& line, const char* what) {
  std::fprintf(stderr, "line: \"%s\"\n%s\n", line.c_str(), what);
  std::abort();
}

void check_line(const std::string& line, Precision precision) {
  std::array<double, 8> values{};
  if (celldda::text::parse_line(line.c_str(), precision, values) != celldda::text::LineKind::ray)
    return;
  char printed[512];
  std::snprintf(printed, sizeof printed, "%a %a %a %a %a %a %a %a", values[0], values[1], values[2],
                values[3], values[4], values[5], values[6], values[7]);
  std::array<double, 8> again{};
  if (celldda::text::parse_line(printed, precision, again) != celldda::text::LineKind::ray)
    fail(line, "a printed ray does not read back as a ray");
  for (int i = 0; i < 8; ++i) {
    if (!same_value(values[i], again[i])) fail(line, "a printed ray reads back as other bits");
    if (precision == Precision::float32 && !std::isnan(values[i]) &&
        !same_value(double(float(values[i])), values[i]))
      fail(line, "a float line gave a value that is not a float");
  }
  // print_entry writes the times with %a; they must read back as the same values.
  char entry[256] = {};
  std::FILE* out = fmemopen(entry, sizeof entry - 1, "w");
  if (out == nullptr) return;
  celldda::text::print_entry(out, {1, -2, 3}, values[6], values[7]);
  std::fclose(out);
  char* end = nullptr;
  for (int i = 0; i < 3; ++i) std::strtol(i == 0 ? entry : end, &end, 10);
  const double t_enter = std::strtod(end, &end), t_exit = std::strtod(end, &end);
  if (!same_value(t_enter, values[6] + 0.0) || !same_value(t_exit, values[7] + 0.0))
    fail(line, "print_entry's times do not read back as printed");
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  for (std::size_t start = 0; start <= text.size();) {
    std::size_t end = text.find('\n', start);
    if (end == std::string::npos) end = text.size();
    const std::string line = text.substr(start, end - start);
    check_line(line, Precision::float64);
    check_line(line, Precision::float32);
    start = end + 1;
  }
  return 0;
}
