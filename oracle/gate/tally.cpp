#include "tally.hpp"

#include <algorithm>
#include <cstdio>

namespace celldda::gate {

void Counts::add(const Comparison& c) {
  ++rays;
  if (c.rejected) ++rejected;
  if (c.rejection_differs) ++rejection_mismatches;
  if (c.identical) ++identical;
  if (c.identical_ignoring_zero_length) ++identical_ignoring_zero_length;
  if (c.missing_cell) ++missing_cell;
  if (c.spurious_cell) ++spurious_cell;
  worst_ulps = std::max(worst_ulps, c.worst_ulps);
}

Counts& Counts::operator+=(const Counts& o) {
  rays += o.rays;
  rejected += o.rejected;
  rejection_mismatches += o.rejection_mismatches;
  identical += o.identical;
  identical_ignoring_zero_length += o.identical_ignoring_zero_length;
  missing_cell += o.missing_cell;
  spurious_cell += o.spurious_cell;
  worst_ulps = std::max(worst_ulps, o.worst_ulps);
  return *this;
}

Tally& Tally::operator+=(const Tally& o) {
  for (int m = 0; m < mode_count; ++m)
    for (int c = 0; c < category_count; ++c) counts[m][c] += o.counts[m][c];
  exact_paths += o.exact_paths;
  return *this;
}

Counts Tally::mode_total(int mode) const {
  Counts total;
  for (const Counts& c : counts[mode]) total += c;
  return total;
}

namespace {

const char* mode_label(int mode) { return mode_name(static_cast<Mode>(mode)); }

template <class Row>
void for_each_row(const Tally& tally, Row row) {
  for (int m = 0; m < mode_count; ++m) {
    if (tally.mode_total(m).rays == 0) continue;
    for (int c = 0; c < category_count; ++c)
      if (tally.counts[m][c].rays > 0)
        row(mode_label(m), category_name(static_cast<Category>(c)), tally.counts[m][c]);
    row(mode_label(m), "all", tally.mode_total(m));
  }
}

std::string percent(std::uint64_t part, std::uint64_t whole) {
  char text[32];
  std::snprintf(text, sizeof text, "%.3f%%", whole == 0 ? 0.0 : 100.0 * static_cast<double>(part) / static_cast<double>(whole));
  return text;
}

std::string fallback_line(const Tally& tally) {
  const exact::PathCounts& p = tally.exact_paths;
  char text[400];
  std::snprintf(text, sizeof text,
                "exact-mode fallbacks: roundings %llu of %llu, tie checks %llu of %llu, "
                "start/end cells %llu of %llu",
                (unsigned long long)p.rounding_fallbacks, (unsigned long long)p.roundings,
                (unsigned long long)p.tie_fallbacks, (unsigned long long)p.tie_checks,
                (unsigned long long)p.location_fallbacks, (unsigned long long)p.locations);
  return text;
}

}  // namespace

std::string format_text(const Tally& tally) {
  std::string out;
  char line[400];
  std::snprintf(line, sizeof line, "%-6s %-18s %9s %10s %12s %9s %9s %9s %9s\n", "mode", "category",
                "rays", "identical", "ign.zero-len", "missing", "spurious", "rejectdif", "worst-ulp");
  out += line;
  for_each_row(tally, [&](const char* mode, const char* category, const Counts& c) {
    std::snprintf(line, sizeof line, "%-6s %-18s %9llu %10llu %12llu %9llu %9llu %9llu %9llu\n", mode,
                  category, (unsigned long long)c.rays, (unsigned long long)c.identical,
                  (unsigned long long)c.identical_ignoring_zero_length,
                  (unsigned long long)c.missing_cell, (unsigned long long)c.spurious_cell,
                  (unsigned long long)c.rejection_mismatches, (unsigned long long)c.worst_ulps);
    out += line;
  });
  out += fallback_line(tally) + "\n";
  return out;
}

std::string format_markdown(const Tally& tally, const std::string& heading) {
  std::string out = "# " + heading + "\n\n";
  out += "Rays compared with the exact oracle, per mode and category. *identical*: the same\n"
         "list and times as the oracle's correctly rounded answer (or the same rejection);\n"
         "*ignoring zero-length*: the same indices once zero-length entries are dropped;\n"
         "*missing* / *spurious*: rays with an oracle index the mode never lists / a listed\n"
         "index the oracle never has; *worst ulps*: the largest time error where the\n"
         "positive-length lists match.\n\n";
  out += "| mode | category | rays | identical | ignoring zero-length | missing cell | spurious cell "
         "| rejection differs | worst ulps |\n|---|---|---:|---:|---:|---:|---:|---:|---:|\n";
  for_each_row(tally, [&](const char* mode, const char* category, const Counts& c) {
    out += std::string("| ") + mode + " | " + category + " | " + std::to_string(c.rays) + " | " +
           percent(c.identical, c.rays) + " | " + percent(c.identical_ignoring_zero_length, c.rays) +
           " | " + percent(c.missing_cell, c.rays) + " | " + percent(c.spurious_cell, c.rays) + " | " +
           std::to_string(c.rejection_mismatches) + " | " + std::to_string(c.worst_ulps) + " |\n";
  });
  out += "\n" + fallback_line(tally) + "\n";
  return out;
}

std::string format_json(const Tally& tally, std::uint64_t seed, double seconds) {
  std::string out = "{\n  \"seed\": " + std::to_string(seed) + ",\n  \"seconds\": " +
                    std::to_string(seconds) + ",\n  \"rows\": [\n";
  bool first = true;
  for_each_row(tally, [&](const char* mode, const char* category, const Counts& c) {
    out += first ? "" : ",\n";
    first = false;
    out += std::string("    {\"mode\": \"") + mode + "\", \"category\": \"" + category +
           "\", \"rays\": " + std::to_string(c.rays) + ", \"identical\": " + std::to_string(c.identical) +
           ", \"identical_ignoring_zero_length\": " + std::to_string(c.identical_ignoring_zero_length) +
           ", \"missing_cell\": " + std::to_string(c.missing_cell) +
           ", \"spurious_cell\": " + std::to_string(c.spurious_cell) +
           ", \"rejection_mismatches\": " + std::to_string(c.rejection_mismatches) +
           ", \"worst_ulps\": " + std::to_string(c.worst_ulps) + "}";
  });
  const exact::PathCounts& p = tally.exact_paths;
  out += "\n  ],\n  \"exact_fallbacks\": {\"roundings\": " + std::to_string(p.roundings) +
         ", \"rounding_fallbacks\": " + std::to_string(p.rounding_fallbacks) +
         ", \"tie_checks\": " + std::to_string(p.tie_checks) +
         ", \"tie_fallbacks\": " + std::to_string(p.tie_fallbacks) +
         ", \"locations\": " + std::to_string(p.locations) +
         ", \"location_fallbacks\": " + std::to_string(p.location_fallbacks) + "}\n}\n";
  return out;
}

}  // namespace celldda::gate
