#include "ci_outputs.hpp"

#include <cstdio>
#include <filesystem>
#include <fstream>

namespace celldda::gate {

namespace {

std::string escaped(const std::string& text) {
  std::string out;
  for (char c : text) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      default:
        // XML 1.0 admits no control characters but tab and newlines.
        out += (static_cast<unsigned char>(c) < 0x20 && c != '\n' && c != '\t') ? '?' : c;
    }
  }
  return out;
}

std::string grid_name(const CaseKey& key) {
  return std::string(key.convention == Convention::cell ? "cell" : "node") + "-" +
         (key.precision == text::Precision::float32 ? "float" : "double") + "-level" + std::to_string(key.level);
}

// A file name part: letters, digits, '-' and '_' only.
std::string file_safe(const std::string& name) {
  std::string out;
  for (char c : name) out += (std::isalnum(static_cast<unsigned char>(c)) || c == '-' || c == '_') ? c : '_';
  return out;
}

}  // namespace

std::string junit_xml(const Tally& tally, const std::vector<std::string>& names,
                      const std::map<CaseKey, Failure>& failures, double seconds) {
  std::string suites;
  std::uint64_t all_tests = 0, all_failures = 0;
  for (std::size_t c = 0; c < names.size(); ++c) {
    std::string cases;
    std::uint64_t tests = 0, failed = 0;
    for (const auto& [key, counts] : tally.cases) {
      if (key.candidate != c) continue;
      ++tests;
      cases += "    <testcase classname=\"celldda-gate." + escaped(names[c]) + "." +
               category_name(key.category) + "\" name=\"" + grid_name(key) + "\" time=\"0\">\n";
      const bool fails = counts.failures > 0 || counts.events > 0;
      if (fails) {
        ++failed;
        const std::string message = std::to_string(counts.failures) + " of " + std::to_string(counts.rays) +
                                    " rays differ from the oracle" +
                                    (counts.events > 0 ? ", " + std::to_string(counts.events) +
                                                             " crashes, hangs or extra answers"
                                                       : "");
        const auto failure = failures.find(key);
        const std::string body = failure == failures.end() ? message + "\n" : failure_report(failure->second, names[c]);
        cases += "      <failure message=\"" + escaped(message) + "\" type=\"difference\">" + escaped(body) +
                 "</failure>\n";
      }
      cases += "      <system-out>" + std::to_string(counts.rays) + " rays</system-out>\n    </testcase>\n";
    }
    suites += "  <testsuite name=\"" + escaped(names[c]) + "\" tests=\"" + std::to_string(tests) +
              "\" failures=\"" + std::to_string(failed) + "\" errors=\"0\" skipped=\"0\">\n" + cases +
              "  </testsuite>\n";
    all_tests += tests;
    all_failures += failed;
  }
  char time[64];
  std::snprintf(time, sizeof time, "%.3f", seconds);
  return "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<testsuites name=\"celldda-gate\" tests=\"" +
         std::to_string(all_tests) + "\" failures=\"" + std::to_string(all_failures) + "\" errors=\"0\" time=\"" +
         time + "\">\n" + suites + "</testsuites>\n";
}

bool save_failure_case(const std::string& directory, const Failure& f, const std::string& candidate_name,
                       std::uint64_t seed, std::string& error) {
  std::error_code ignored;
  std::filesystem::create_directories(directory, ignored);
  const std::string path = directory + "/" + file_safe(candidate_name) + "-" + category_name(f.original.category) +
                           "-" + std::to_string(f.number) + ".txt";
  std::ofstream file(path);
  const char* precision = f.original.precision == text::Precision::float32 ? "float" : "double";
  file << "# celldda-gate: " << candidate_name << " " << describe(f.shape) << " ("
       << (f.original.grid.convention == Convention::cell ? "cell" : "node") << ", " << precision << ", level "
       << f.original.grid.level << "), ray " << f.number << " of seed " << seed << " ("
       << category_name(f.original.category) << ")" << (f.was_shrunk ? ", shrunk from " : ", not shrunk: ")
       << hex_values(f.original.values) << "\n"
       << hex_values(f.shrunk) << "\n";
  if (!file) {
    error = "cannot write " + path;
    return false;
  }
  return true;
}

}  // namespace celldda::gate
