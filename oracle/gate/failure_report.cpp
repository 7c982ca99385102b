#include "failure_report.hpp"

#include <cstdio>

#include "celldda/ray_error.hpp"

namespace celldda::gate {

namespace {

std::string entry_text(const Index3& ijk, double t_enter, double t_exit) {
  char line[128];
  std::snprintf(line, sizeof line, "%d %d %d %a %a", ijk[0], ijk[1], ijk[2], t_enter + 0.0, t_exit + 0.0);
  return line;
}

template <class T>
std::string side(const std::vector<Entry<T>>& entries, std::size_t i) {
  if (i >= entries.size()) return "(none)";
  return entry_text(entries[i].ijk, static_cast<double>(entries[i].t_enter), static_cast<double>(entries[i].t_exit));
}

const char* convention_name(Convention convention) { return convention == Convention::cell ? "cell" : "node"; }

}  // namespace

template <class T>
std::string side_by_side(const CandidateAnswer<T>& candidate, const RoundedAnswer<T>& oracle,
                         const Comparison& comparison) {
  if (candidate.fault != Fault::none)
    return std::string("  candidate: ") + (candidate.fault == Fault::unparsable ? "unparsable: " : "") +
           candidate.detail + "\n";
  const LibraryAnswer<T>& library = candidate.answer;
  if (library.result.error != RayError::none || oracle.error != RayError::none)
    return std::string("  candidate: ") + (library.result.error == RayError::none ? "traced" : "rejected") +
           "\n  oracle:    " + describe(oracle.error) + "\n";
  std::string out = "  entries:  candidate " + std::to_string(library.entries.size()) +
                    (library.result.truncated ? " (truncated)" : "") + ", oracle " +
                    std::to_string(oracle.entries.size()) + (oracle.truncated ? " (truncated)" : "") + "\n";
  out += "  from entry " + std::to_string(comparison.first_difference) + ", candidate | oracle:\n";
  for (std::size_t i = comparison.first_difference; i < comparison.first_difference + 4; ++i) {
    const std::string left = side(library.entries, i), right = side(oracle.entries, i);
    if (left == "(none)" && right == "(none)") break;
    char line[300];
    std::snprintf(line, sizeof line, "    %-44s | %s%s\n", left.c_str(), right.c_str(), left == right ? "" : "   <--");
    out += line;
  }
  return out;
}

std::string hex_values(const std::array<double, 8>& v) { return ray_line(v); }

std::string decimal_values(const std::array<double, 8>& v, bool is_float) {
  std::string out;
  for (double value : v) out += (out.empty() ? "" : " ") + shortest_decimal(value, is_float);
  return out;
}

std::string reproduce_line(const Candidate& candidate, const CorpusRay& ray, const std::array<double, 8>& values,
                           std::uint64_t max_cells) {
  const char* precision = ray.precision == text::Precision::float32 ? "float" : "double";
  const std::string line = ray_line(values);
  return "diff <(echo '" + line + "' | " + candidate.reproduce_command(ray.grid, ray.precision, max_cells) +
         ") <(echo '" + line + "' | " CELLDDA_ORACLE_TOOL_PATH " trace --convention " +
         convention_name(ray.grid.convention) + " --precision " + precision + " --level " +
         std::to_string(ray.grid.level) + " --max-cells " + std::to_string(max_cells) + ")";
}

std::string failure_report(const Failure& f, const std::string& candidate_name) {
  const bool is_float = f.original.precision == text::Precision::float32;
  char header[400];
  std::snprintf(header, sizeof header, "FAIL %s, ray %llu (%s, %s, %s, level %u): %s\n", candidate_name.c_str(),
                (unsigned long long)f.number, category_name(f.original.category),
                convention_name(f.original.grid.convention), is_float ? "float" : "double", f.original.grid.level,
                describe(f.shape).c_str());
  std::string out = header;
  out += "  ray:      " + hex_values(f.original.values) + "\n";
  out += "            " + decimal_values(f.original.values, is_float) + "\n";
  if (f.was_shrunk) {
    out += "  shrunk:   " + hex_values(f.shrunk) + "\n";
    out += "            " + decimal_values(f.shrunk, is_float) + "\n";
  } else {
    out += "  shrunk:   (not shrunk: beyond --shrink for this category)\n";
  }
  out += f.lists;
  out += "  reproduce: " + f.reproduce + "\n";
  return out;
}

template std::string side_by_side<float>(const CandidateAnswer<float>&, const RoundedAnswer<float>&, const Comparison&);
template std::string side_by_side<double>(const CandidateAnswer<double>&, const RoundedAnswer<double>&,
                                          const Comparison&);

}  // namespace celldda::gate
