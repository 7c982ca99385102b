// The tree stage's counts and summaries (text, Markdown, JSON): no OpenVDB here.
#include <cstdio>
#include <map>
#include <string>
#include <tuple>

#include "tree_stage.hpp"

namespace celldda::gate {

const std::vector<std::string>& tree_stage_queries() {
  static const std::vector<std::string> names = {"active", "active-whole", "first", "spans", "nodes",
                                                 "zero-crossing"};
  return names;
}

TreeRowCounts& TreeRowCounts::operator+=(const TreeRowCounts& o) {
  rays += o.rays;
  nonempty += o.nonempty;
  differences += o.differences;
  openvdb += o.openvdb;
  nanovdb += o.nanovdb;
  not_compared += o.not_compared;
  return *this;
}

std::uint64_t TreeStageResult::rays() const {
  std::uint64_t n = 0;
  for (const auto& [key, counts] : rows) n += counts.rays;
  return n;
}

std::uint64_t TreeStageResult::differences() const {
  std::uint64_t n = 0;
  for (const auto& [key, counts] : rows) n += counts.differences;
  return n;
}

#ifndef CELLDDA_HAVE_TREE_STAGE
// Built without OpenVDB or NanoVDB: nothing runs, and the result says so (built false).
TreeStageResult run_tree_stage(const TreeStageOptions&) { return {}; }
#endif

namespace {

const char* convention_name(Convention c) { return c == Convention::cell ? "cell" : "node"; }
const char* precision_name(bool single) { return single ? "float" : "double"; }
const char* space_name(bool world) { return world ? "world" : "index"; }

std::string skipped_line() {
  return "tree stage SKIPPED, nothing checked: celldda-gate was built without OpenVDB and NanoVDB "
         "(the scenes, the adapters and the oracle's tree reference need them)";
}

std::string header_line(const TreeStageOptions& o) {
  char line[240];
  std::snprintf(line, sizeof line, "tree stage: seed %llu, %llu rays per scene grid and space, each in both "
                "conventions and precisions through both adapters",
                (unsigned long long)o.seed, (unsigned long long)o.rays);
  return line;
}

// The rows summed over conventions and precisions: (grid, query, world).
std::map<std::tuple<std::string, std::string, bool>, TreeRowCounts> by_grid_query_space(const TreeStageResult& r) {
  std::map<std::tuple<std::string, std::string, bool>, TreeRowCounts> sums;
  for (const auto& [key, counts] : r.rows) sums[{key.grid, key.query, key.world}] += counts;
  return sums;
}

std::string verdict(const TreeStageResult& r) {
  char line[200];
  if (!r.setup_error.empty()) return "FAIL: tree stage could not be set up: " + r.setup_error;
  if (r.rays() == 0) return "FAIL: tree stage compared no ray";
  std::snprintf(line, sizeof line, "%s: tree queries %s the brute force on %llu of %llu ray comparisons",
                r.differences() == 0 ? "PASS" : "FAIL", r.differences() == 0 ? "identical to" : "differ from",
                (unsigned long long)(r.differences() == 0 ? r.rays() : r.differences()),
                (unsigned long long)r.rays());
  return line;
}

}  // namespace

std::string tree_stage_text(const TreeStageResult& r, const TreeStageOptions& o) {
  if (!r.built) return skipped_line() + "\n";
  std::string out = header_line(o) + "\n";
  for (const std::string& scene : r.scenes) out += "  " + scene + "\n";
  char line[300];
  std::snprintf(line, sizeof line, "%-30s %-13s %-5s %8s %8s %11s %8s %8s %12s\n", "grid", "query", "space", "rays",
                "nonempty", "differences", "openvdb", "nanovdb", "not compared");
  out += line;
  for (const auto& [key, c] : by_grid_query_space(r)) {
    std::snprintf(line, sizeof line, "%-30s %-13s %-5s %8llu %8llu %11llu %8llu %8llu %12llu\n",
                  std::get<0>(key).c_str(), std::get<1>(key).c_str(), space_name(std::get<2>(key)),
                  (unsigned long long)c.rays, (unsigned long long)c.nonempty, (unsigned long long)c.differences,
                  (unsigned long long)c.openvdb, (unsigned long long)c.nanovdb, (unsigned long long)c.not_compared);
    out += line;
  }
  std::snprintf(line, sizeof line, "tree stage took %.1f s\n", r.seconds);
  out += line;
  for (const TreeFailure& f : r.failures) out += "\n" + f.text;
  out += verdict(r) + "\n";
  return out;
}

std::string tree_stage_markdown(const TreeStageResult& r, const TreeStageOptions& o) {
  std::string out = "\n## Tree queries on the built-in scenes\n\n";
  if (!r.built) return out + skipped_line() + ".\n";
  out += header_line(o) + " (" + std::to_string(r.seconds) +
         " s). *nonempty*: rays whose brute-force answer holds something (a voxel, a span, a node, a "
         "crossing); *differences*: rays on which either adapter's answer differs from the oracle's brute "
         "force; *openvdb*, *nanovdb*: through that adapter; *not compared*: rays whose node lists were too "
         "long to derive.\n\n";
  for (const std::string& scene : r.scenes) out += "- " + scene + "\n";
  out += "\n| grid | query | space | convention | precision | rays | nonempty | differences | openvdb | nanovdb | "
         "not compared |\n|---|---|---|---|---|---:|---:|---:|---:|---:|---:|\n";
  for (const auto& [key, c] : r.rows)
    out += "| " + key.grid + " | " + key.query + " | " + space_name(key.world) + " | " +
           convention_name(key.convention) + " | " + precision_name(key.single) + " | " + std::to_string(c.rays) +
           " | " + std::to_string(c.nonempty) + " | " + std::to_string(c.differences) + " | " +
           std::to_string(c.openvdb) + " | " + std::to_string(c.nanovdb) + " | " + std::to_string(c.not_compared) +
           " |\n";
  return out + "\n" + verdict(r) + "\n";
}

std::string tree_stage_json(const TreeStageResult& r, const TreeStageOptions& o) {
  if (!r.built) return "{\"status\": \"skipped\", \"reason\": \"" + skipped_line() + "\"}";
  const auto quoted = [](const std::string& s) {
    std::string q = "\"";
    for (char c : s) q += c == '"' || c == '\\' ? std::string("\\") + c : std::string(1, c);
    return q + "\"";
  };
  std::string out = std::string("{\"status\": \"") + (r.passed() ? "passed" : "failed") + "\", \"seed\": " +
                    std::to_string(o.seed) + ", \"rays_per_grid_and_space\": " + std::to_string(o.rays) +
                    ", \"seconds\": " + std::to_string(r.seconds) + ", \"setup_error\": " + quoted(r.setup_error) +
                    ", \"rays\": " + std::to_string(r.rays()) + ", \"differences\": " +
                    std::to_string(r.differences()) + ",\n    \"scenes\": [";
  for (std::size_t i = 0; i < r.scenes.size(); ++i) out += (i ? ", " : "") + quoted(r.scenes[i]);
  out += "],\n    \"rows\": [\n";
  bool first = true;
  for (const auto& [key, c] : r.rows) {
    out += first ? "" : ",\n";
    first = false;
    out += "      {\"grid\": " + quoted(key.grid) + ", \"query\": " + quoted(key.query) + ", \"space\": \"" +
           space_name(key.world) + "\", \"convention\": \"" + convention_name(key.convention) +
           "\", \"precision\": \"" + precision_name(key.single) + "\", \"rays\": " + std::to_string(c.rays) +
           ", \"nonempty\": " + std::to_string(c.nonempty) + ", \"differences\": " +
           std::to_string(c.differences) + ", \"openvdb\": " + std::to_string(c.openvdb) + ", \"nanovdb\": " +
           std::to_string(c.nanovdb) + ", \"not_compared\": " + std::to_string(c.not_compared) + "}";
  }
  return out + "\n    ]}";
}

}  // namespace celldda::gate
