#include "failure_report.hpp"

#include <algorithm>
#include <cstdio>

#include "celldda/ray_error.hpp"

namespace celldda::gate {

namespace {

std::string entry_text(const Entry<double>& e) {
  char line[128];
  std::snprintf(line, sizeof line, "%d %d %d %a %a", e.ijk[0], e.ijk[1], e.ijk[2], e.t_enter + 0.0,
                e.t_exit + 0.0);
  return line;
}

template <class T>
std::string side(const std::vector<Entry<T>>& entries, std::size_t i) {
  if (i >= entries.size()) return "(none)";
  return entry_text({entries[i].ijk, static_cast<double>(entries[i].t_enter), static_cast<double>(entries[i].t_exit)});
}

}  // namespace

template <class T>
std::string failure_report(std::uint64_t number, const CorpusRay& ray, const LibraryAnswer<T>& library,
                           const RoundedAnswer<T>& oracle, const Comparison& comparison) {
  const char* convention = ray.grid.convention == Convention::cell ? "cell" : "node";
  const char* precision = ray.precision == text::Precision::float32 ? "float" : "double";
  char values[400];
  const auto& v = ray.values;
  std::snprintf(values, sizeof values, "%a %a %a %a %a %a %a %a", v[0], v[1], v[2], v[3], v[4], v[5], v[6], v[7]);
  char header[400];
  std::snprintf(header, sizeof header, "FAIL ray %llu (%s, %s, %s, level %u): exact mode differs from the oracle\n",
                (unsigned long long)number, category_name(ray.category), convention, precision, ray.grid.level);
  std::string out = header;
  out += std::string("  ray:      ") + values + "\n";
  if (library.result.error != RayError::none || oracle.error != RayError::none) {
    out += std::string("  library:  ") + describe(library.result.error) + "\n";
    out += std::string("  oracle:   ") + describe(oracle.error) + "\n";
  } else {
    out += "  entries:  library " + std::to_string(library.entries.size()) +
           (library.result.truncated ? " (truncated)" : "") + ", oracle " +
           std::to_string(oracle.entries.size()) + (oracle.truncated ? " (truncated)" : "") + "\n";
    out += "  from entry " + std::to_string(comparison.first_difference) + ", library | oracle:\n";
    const std::size_t end = comparison.first_difference + 4;
    for (std::size_t i = comparison.first_difference; i < end; ++i) {
      const std::string left = side(library.entries, i), right = side(oracle.entries, i);
      if (left == "(none)" && right == "(none)") break;
      char line[300];
      std::snprintf(line, sizeof line, "    %-44s | %s%s\n", left.c_str(), right.c_str(), left == right ? "" : "   <--");
      out += line;
    }
  }
  const std::string options = std::string("--convention ") + convention + " --precision " + precision +
                              " --level " + std::to_string(ray.grid.level);
  out += std::string("  reproduce: diff <(echo '") + values + "' | " CELLDDA_TOOL_PATH " trace " + options +
         ") <(echo '" + values + "' | " CELLDDA_ORACLE_TOOL_PATH " trace " + options + ")\n";
  return out;
}

template std::string failure_report<float>(std::uint64_t, const CorpusRay&, const LibraryAnswer<float>&,
                                           const RoundedAnswer<float>&, const Comparison&);
template std::string failure_report<double>(std::uint64_t, const CorpusRay&, const LibraryAnswer<double>&,
                                            const RoundedAnswer<double>&, const Comparison&);

}  // namespace celldda::gate
