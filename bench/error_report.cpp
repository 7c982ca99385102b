// celldda-bench-errors: the error beside the time. Traces every ray set once with every
// implementation (untimed) and compares each list with the exact oracle's, writing the
// figures of error_figures.hpp as JSON.
//   celldda-bench-errors [--seed=N] [--quick] [--out=FILE]   (JSON to standard output by default)
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <iostream>
#include <string>
#include <type_traits>
#include <vector>

#include "celldda_oracle/oracle.hpp"
#include "error_figures.hpp"
#include "implementations.hpp"
#include "ray_sets.hpp"

namespace celldda::bench {
namespace {

template <class T>
T rounded(const CGAL::Exact_rational& t) {
  if constexpr (std::is_same_v<T, float>) {
    return oracle::round_to_float(t);
  } else {
    return oracle::round_to_double(t);
  }
}

template <class T>
std::vector<RoundedEntry<T>> exact_list(const Ray<T>& ray, Convention convention) {
  const oracle::Answer answer = oracle::trace(ray, Grid{convention, 0}, max_entries);
  if (answer.error != RayError::none || answer.truncated) {
    std::fprintf(stderr, "celldda-bench-errors: the oracle cut or rejected a ray of the set\n");
    std::exit(1);
  }
  std::vector<RoundedEntry<T>> list;
  list.reserve(answer.entries.size());
  for (const oracle::ExactEntry& e : answer.entries)
    list.push_back({e.ijk, rounded<T>(e.t_enter), rounded<T>(e.t_exit), e.t_enter == e.t_exit});
  return list;
}

void write_figures(std::ostream& out, const char* implementation, Convention convention,
                   const char* precision, RaySet set, const ErrorFigures& f, bool& first) {
  const exact::PathCounts& p = f.path_counts();
  out << (first ? "" : ",\n") << "    {\"implementation\": \"" << implementation
      << "\", \"convention\": \"" << (convention == Convention::cell ? "cell" : "node")
      << "\", \"precision\": \"" << precision << "\", \"ray_set\": \"" << ray_set_name(set)
      << "\", \"rays\": " << f.rays() << ", \"differs\": " << f.differs()
      << ", \"differs_ignoring_zero_length\": " << f.differs_ignoring_zero_length()
      << ", \"missing\": " << f.missing() << ", \"spurious\": " << f.spurious()
      << ", \"truncated\": " << f.truncated() << ", \"rejected\": " << f.rejected()
      << ", \"median_ulps\": " << f.median_ulps() << ", \"worst_ulps\": " << f.worst_ulps()
      << ", \"rays_with_fallback\": " << f.rays_with_fallback()
      << ", \"path_counts\": {\"roundings\": " << p.roundings
      << ", \"rounding_fallbacks\": " << p.rounding_fallbacks << ", \"tie_checks\": " << p.tie_checks
      << ", \"tie_fallbacks\": " << p.tie_fallbacks << ", \"locations\": " << p.locations
      << ", \"location_fallbacks\": " << p.location_fallbacks << "}}";
  first = false;
}

template <class T>
void measure(std::ostream& out, std::uint64_t seed, bool quick, bool& first) {
  const char* precision = std::is_same_v<T, float> ? "float" : "double";
  const std::vector<Implementation<T>> implementations = all_implementations<T>();
  for (RaySet set : all_ray_sets) {
    const std::vector<Ray<T>> rays = make_ray_set<T>(set, seed, quick);
    for (Convention convention : {Convention::cell, Convention::node}) {
      std::fprintf(stderr, "errors: %s %s %s (%zu rays)\n", ray_set_name(set),
                   convention == Convention::cell ? "cell" : "node", precision, rays.size());
      std::vector<std::vector<RoundedEntry<T>>> exact;
      exact.reserve(rays.size());
      for (const Ray<T>& ray : rays) exact.push_back(exact_list(ray, convention));
      for (const Implementation<T>& implementation : implementations) {
        ErrorFigures figures;
        for (std::size_t r = 0; r < rays.size(); ++r)
          figures.add(exact[r], implementation.trace_one(rays[r], convention, max_entries));
        write_figures(out, implementation.name, convention, precision, set, figures, first);
      }
    }
  }
}

}  // namespace
}  // namespace celldda::bench

int main(int argc, char** argv) {
  using namespace celldda::bench;
  std::uint64_t seed = default_seed;
  bool quick = false;
  std::string out_path;
  for (int i = 1; i < argc; ++i) {
    if (read_ray_set_flag(argv[i], seed, quick)) continue;
    if (std::strncmp(argv[i], "--out=", 6) == 0) {
      out_path = argv[i] + 6;
    } else {
      std::fprintf(stderr, "usage: celldda-bench-errors [--seed=N] [--quick] [--out=FILE]\n");
      return 2;
    }
  }
  std::fprintf(stderr, "errors: seed %llu%s\n", static_cast<unsigned long long>(seed),
               quick ? " (quick)" : "");
  std::ofstream file;
  if (!out_path.empty()) file.open(out_path);
  std::ostream& out = out_path.empty() ? std::cout : file;
  out << "{\n  \"seed\": " << seed << ",\n  \"quick\": " << (quick ? "true" : "false")
      << ",\n  \"max_entries\": " << max_entries << ",\n  \"ray_counts\": {";
  for (RaySet set : all_ray_sets)
    out << (set == all_ray_sets[0] ? "" : ", ") << "\"" << ray_set_name(set) << "\": " << ray_count(set, quick);
  out << "},\n  \"results\": [\n";
  bool first = true;
  measure<double>(out, seed, quick, first);
  measure<float>(out, seed, quick, first);
  out << "\n  ]\n}\n";
  return out ? 0 : 1;
}
