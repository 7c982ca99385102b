#include "trace_options.hpp"

#include <cctype>
#include <cerrno>
#include <cstdlib>
#include <optional>

namespace celldda::oracle_tool {

const char* const trace_usage =
    "usage: celldda-oracle trace [options] [file ...]\n"
    "\n"
    "Traces each ray line (ox oy oz dx dy dz t0 t1) of the files, or of standard input when\n"
    "there are none or a file is '-', exactly, in the text format of docs/contract.md\n"
    "section 5.\n"
    "\n"
    "options:\n"
    "  --convention cell|node   what an index owns (default cell)\n"
    "  --precision double|float read and trace the ray in this precision; times are the\n"
    "                           exact ones rounded to nearest-even in it (default double)\n"
    "  --level L                block level 0..31: list blocks of 2^L voxels (default 0)\n"
    "  --max-cells N            cut each ray after N entries (default 1000000)\n"
    "  --exact                  print times as exact rationals p/q instead of %a\n"
    "  --help                   print this help\n"
    "\n"
    "exit status: 0 every ray traced whole, 1 some ray rejected, cut or unreadable,\n"
    "2 bad arguments.\n";

namespace {

/// A whole decimal number without sign, or nothing.
std::optional<unsigned long long> parse_count(const std::string& text) {
  if (text.empty() || !std::isdigit(static_cast<unsigned char>(text[0]))) return std::nullopt;
  errno = 0;
  char* end = nullptr;
  const unsigned long long value = std::strtoull(text.c_str(), &end, 10);
  if (errno == ERANGE || *end != '\0') return std::nullopt;
  return value;
}

/// Applies option `name` with `value`; false (and `error`) when the value is not allowed.
bool apply_option(const std::string& name, const std::string& value, TraceOptions& options,
                  std::string& error) {
  if (name == "--convention") {
    if (value == "cell") {
      options.grid.convention = Convention::cell;
    } else if (value == "node") {
      options.grid.convention = Convention::node;
    } else {
      error = "--convention must be cell or node, not '" + value + "'";
      return false;
    }
  } else if (name == "--precision") {
    if (value == "double") {
      options.precision = text::Precision::float64;
    } else if (value == "float") {
      options.precision = text::Precision::float32;
    } else {
      error = "--precision must be double or float, not '" + value + "'";
      return false;
    }
  } else if (name == "--level") {
    const auto level = parse_count(value);
    if (!level || *level > max_level) {
      error = "--level must be an integer from 0 to 31, not '" + value + "'";
      return false;
    }
    options.grid.level = static_cast<unsigned>(*level);
  } else {  // --max-cells
    const auto cap = parse_count(value);
    if (!cap || *cap == 0) {  // as `celldda trace`: a cap of 0 could only cut every ray
      error = "--max-cells must be a positive integer, not '" + value + "'";
      return false;
    }
    options.max_cells = static_cast<std::size_t>(*cap);
  }
  return true;
}

bool takes_value(const std::string& name) {
  return name == "--convention" || name == "--precision" || name == "--level" ||
         name == "--max-cells";
}

}  // namespace

ParseResult parse_trace_options(const std::vector<std::string>& args, TraceOptions& options,
                                std::string& error) {
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string& arg = args[i];
    if (arg == "--help") return ParseResult::help;
    if (arg == "--exact") {
      options.exact = true;
      continue;
    }
    if (arg.size() < 2 || arg.compare(0, 2, "--") != 0) {
      options.inputs.push_back(arg);  // a file, or "-"
      continue;
    }
    // --name value or --name=value
    const std::size_t equals = arg.find('=');
    const std::string name = arg.substr(0, equals);
    if (!takes_value(name)) {
      error = "unknown option '" + arg + "'";
      return ParseResult::bad;
    }
    std::string value;
    if (equals != std::string::npos) {
      value = arg.substr(equals + 1);
    } else if (i + 1 < args.size()) {
      value = args[++i];
    } else {
      error = name + " needs a value";
      return ParseResult::bad;
    }
    if (!apply_option(name, value, options, error)) return ParseResult::bad;
  }
  return ParseResult::run;
}

}  // namespace celldda::oracle_tool
