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
  if (c.fault == Fault::unparsable) ++unparsable;
  if (c.fault == Fault::missing) ++missing;
}

void Counts::add(const BatchEvents& events) {
  crashes += events.crashes;
  hangs += events.hangs;
  extra += events.extra;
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
  unparsable += o.unparsable;
  missing += o.missing;
  crashes += o.crashes;
  hangs += o.hangs;
  extra += o.extra;
  return *this;
}

void CaseCounts::add_failure(std::uint64_t number, const CorpusRay& ray) {
  ++failures;
  if (number < first_failure) {
    first_failure = number;
    first_failing_ray = ray;
  }
}

CaseCounts& CaseCounts::operator+=(const CaseCounts& o) {
  rays += o.rays;
  events += o.events;
  failures += o.failures;
  if (o.first_failure < first_failure) {
    first_failure = o.first_failure;
    first_failing_ray = o.first_failing_ray;
  }
  return *this;
}

Tally& Tally::operator+=(const Tally& o) {
  for (const auto& [key, case_counts] : o.cases) cases[key] += case_counts;
  if (counts.size() < o.counts.size()) counts.resize(o.counts.size());
  for (std::size_t m = 0; m < o.counts.size(); ++m)
    for (int c = 0; c < category_count; ++c) counts[m][c] += o.counts[m][c];
  exact_paths += o.exact_paths;
  return *this;
}

Counts Tally::candidate_total(std::size_t candidate) const {
  Counts total;
  for (const Counts& c : counts[candidate]) total += c;
  return total;
}

namespace {

template <class Row>
void for_each_row(const Tally& tally, const std::vector<std::string>& names, Row row) {
  for (std::size_t m = 0; m < tally.counts.size(); ++m) {
    const Counts total = tally.candidate_total(m);
    if (total.rays == 0) continue;
    for (int c = 0; c < category_count; ++c)
      if (tally.counts[m][c].rays > 0) row(names[m].c_str(), category_name(static_cast<Category>(c)), tally.counts[m][c]);
    row(names[m].c_str(), "all", total);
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

std::string format_text(const Tally& tally, const std::vector<std::string>& names, bool outside) {
  std::string out;
  char line[600];
  int width = 6;
  for (const std::string& name : names) width = std::max(width, static_cast<int>(name.size()));
  std::snprintf(line, sizeof line, "%-*s %-18s %9s %10s %12s %9s %9s %9s %9s", width, "mode", "category", "rays",
                "identical", "ign.zero-len", "missing", "spurious", "rejectdif", "worst-ulp");
  out += line;
  if (outside) {
    std::snprintf(line, sizeof line, " %10s %11s %7s %7s %7s", "unparsable", "unanswered", "crashes", "hangs", "extra");
    out += line;
  }
  out += "\n";
  for_each_row(tally, names, [&](const char* mode, const char* category, const Counts& c) {
    std::snprintf(line, sizeof line, "%-*s %-18s %9llu %10llu %12llu %9llu %9llu %9llu %9llu", width, mode,
                  category, (unsigned long long)c.rays, (unsigned long long)c.identical,
                  (unsigned long long)c.identical_ignoring_zero_length,
                  (unsigned long long)c.missing_cell, (unsigned long long)c.spurious_cell,
                  (unsigned long long)c.rejection_mismatches, (unsigned long long)c.worst_ulps);
    out += line;
    if (outside) {
      std::snprintf(line, sizeof line, " %10llu %11llu %7llu %7llu %7llu", (unsigned long long)c.unparsable,
                    (unsigned long long)c.missing, (unsigned long long)c.crashes, (unsigned long long)c.hangs,
                    (unsigned long long)c.extra);
      out += line;
    }
    out += "\n";
  });
  out += fallback_line(tally) + "\n";
  return out;
}

std::string format_markdown(const Tally& tally, const std::vector<std::string>& names, bool outside,
                            const std::string& heading) {
  std::string out = "# " + heading + "\n\n";
  out += "Rays compared with the exact oracle, per mode and category. *identical*: the same\n"
         "list and times as the oracle's correctly rounded answer (or the same rejection);\n"
         "*ignoring zero-length*: the same indices once zero-length entries are dropped;\n"
         "*missing* / *spurious*: rays with an oracle index the mode never lists / a listed\n"
         "index the oracle never has; *worst ulps*: the largest time error where the\n"
         "positive-length lists match.\n";
  if (outside)
    out += "Outside candidates: *unparsable* / *unanswered*: rays whose answer could not be read / never\n"
           "came; *crashes*, *hangs*: times the program died / was killed at the timeout; *extra*:\n"
           "answers for no ray due.\n";
  out += "\n| mode | category | rays | identical | ignoring zero-length | missing cell | spurious cell "
         "| rejection differs | worst ulps |";
  out += outside ? " unparsable | unanswered | crashes | hangs | extra |\n|---|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|\n"
                 : "\n|---|---|---:|---:|---:|---:|---:|---:|---:|\n";
  for_each_row(tally, names, [&](const char* mode, const char* category, const Counts& c) {
    out += std::string("| ") + mode + " | " + category + " | " + std::to_string(c.rays) + " | " +
           percent(c.identical, c.rays) + " | " + percent(c.identical_ignoring_zero_length, c.rays) +
           " | " + percent(c.missing_cell, c.rays) + " | " + percent(c.spurious_cell, c.rays) + " | " +
           std::to_string(c.rejection_mismatches) + " | " + std::to_string(c.worst_ulps) + " |";
    if (outside)
      out += " " + std::to_string(c.unparsable) + " | " + std::to_string(c.missing) + " | " +
             std::to_string(c.crashes) + " | " + std::to_string(c.hangs) + " | " + std::to_string(c.extra) + " |";
    out += "\n";
  });
  out += "\n" + fallback_line(tally) + "\n";
  return out;
}

std::string format_json(const Tally& tally, const std::vector<std::string>& names, std::uint64_t seed,
                        double seconds, const std::string& extra_members) {
  std::string out = "{\n  \"seed\": " + std::to_string(seed) + ",\n  \"seconds\": " +
                    std::to_string(seconds) + ",\n  \"rows\": [\n";
  bool first = true;
  for_each_row(tally, names, [&](const char* mode, const char* category, const Counts& c) {
    out += first ? "" : ",\n";
    first = false;
    out += std::string("    {\"mode\": \"") + mode + "\", \"category\": \"" + category +
           "\", \"rays\": " + std::to_string(c.rays) + ", \"identical\": " + std::to_string(c.identical) +
           ", \"identical_ignoring_zero_length\": " + std::to_string(c.identical_ignoring_zero_length) +
           ", \"missing_cell\": " + std::to_string(c.missing_cell) +
           ", \"spurious_cell\": " + std::to_string(c.spurious_cell) +
           ", \"rejection_mismatches\": " + std::to_string(c.rejection_mismatches) +
           ", \"worst_ulps\": " + std::to_string(c.worst_ulps) + ", \"unparsable\": " + std::to_string(c.unparsable) +
           ", \"unanswered\": " + std::to_string(c.missing) + ", \"crashes\": " + std::to_string(c.crashes) +
           ", \"hangs\": " + std::to_string(c.hangs) + ", \"extra\": " + std::to_string(c.extra) + "}";
  });
  const exact::PathCounts& p = tally.exact_paths;
  out += "\n  ],\n  \"exact_fallbacks\": {\"roundings\": " + std::to_string(p.roundings) +
         ", \"rounding_fallbacks\": " + std::to_string(p.rounding_fallbacks) +
         ", \"tie_checks\": " + std::to_string(p.tie_checks) +
         ", \"tie_fallbacks\": " + std::to_string(p.tie_fallbacks) +
         ", \"locations\": " + std::to_string(p.locations) +
         ", \"location_fallbacks\": " + std::to_string(p.location_fallbacks) + "}" +
         (extra_members.empty() ? "" : ",\n  " + extra_members) + "\n}\n";
  return out;
}

}  // namespace celldda::gate
