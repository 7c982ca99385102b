// The points stage's verdict and summaries (points_stage.hpp), built with or without OpenVDB.
#include <cstdio>
#include <string>

#include "points_stage.hpp"

namespace celldda::gate {

bool PointsStageResult::passed() const {
  if (!built || !setup_error.empty()) return false;
  for (const PointsRow& row : rows)
    if (row.differences != 0) return false;
  return true;
}

#ifndef CELLDDA_HAVE_TREE_STAGE
PointsStageResult run_points_stage(const PointsStageOptions&) { return {}; }
#endif

namespace {

std::string row_line(const PointsRow& row, const char* format) {
  char line[256];
  std::snprintf(line, sizeof line, format, row.grid.c_str(), row.radii.c_str(), row.lookup.c_str(),
                row.walk.c_str(), (unsigned long long)row.points,
                (long long)row.reach, (unsigned long long)row.rays, (unsigned long long)row.rays_hit,
                (unsigned long long)row.hits, (unsigned long long)row.differences);
  return line;
}

}  // namespace

std::string points_stage_text(const PointsStageResult& result) {
  if (!result.built) return "points stage: SKIPPED (built without OpenVDB): not passed\n";
  std::string text = "points stage: point-clusters scene, world rays, first/all/any hit against the brute force\n";
  text += "grid            radii                          lookup        walk   points  reach    rays  with hits    hits  differences\n";
  for (const PointsRow& row : result.rows)
    text += row_line(row, "%-15s %-30s %-12s %-5s %7llu %6lld %7llu %10llu %7llu %12llu\n");
  for (const std::string& failure : result.failures) text += failure + "\n";
  char seconds[64];
  std::snprintf(seconds, sizeof seconds, " (%.1f s)\n", result.seconds);
  if (!result.setup_error.empty()) return text + "points stage: FAIL: " + result.setup_error + "\n";
  return text + (result.passed() ? "points stage: PASS" : "points stage: FAIL") + seconds;
}

std::string points_stage_markdown(const PointsStageResult& result) {
  std::string md = "\n## Points stage\n\n";
  if (!result.built) return md + "Skipped: this build has no OpenVDB (not passed).\n";
  md += "First, all and any hit on the point-clusters scene's PointIndexGrid and PointDataGrid, world "
        "rays, against a brute force over every point in CGAL's CORE::Expr.\n\n"
        "| grid | radii | lookup | walk | points | reach | rays | with hits | hits | differences |\n"
        "| --- | --- | --- | --- | --- | --- | --- | --- | --- | --- |\n";
  for (const PointsRow& row : result.rows)
    md += row_line(row, "| %s | %s | %s | %s | %llu | %lld | %llu | %llu | %llu | %llu |\n");
  if (!result.setup_error.empty()) md += "\nSet-up error: " + result.setup_error + "\n";
  return md + (result.passed() ? "\nPASS\n" : "\nFAIL\n");
}

std::string points_stage_json(const PointsStageResult& result) {
  std::string json = std::string("{\"built\": ") + (result.built ? "true" : "false") +
                     ", \"passed\": " + (result.passed() ? "true" : "false") + ", \"rows\": [";
  for (std::size_t r = 0; r < result.rows.size(); ++r)
    json += (r ? ", " : "") + row_line(result.rows[r],
                                       "{\"grid\": \"%s\", \"radii\": \"%s\", \"lookup\": \"%s\", \"walk\": \"%s\", \"points\": %llu, \"reach\": %lld, \"rays\": %llu, "
                                       "\"rays_hit\": %llu, \"hits\": %llu, \"differences\": %llu}");
  return json + "]}";
}

}  // namespace celldda::gate
