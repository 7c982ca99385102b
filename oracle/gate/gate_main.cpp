// celldda-gate: the library-versus-oracle differential gate. Traces a seeded corpus in every
// selected mode, compares each answer with the exact oracle, prints a summary per mode and
// category, writes it as Markdown and JSON, and exits non-zero when exact mode differs.
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <map>
#include <mutex>
#include <string>
#include <sys/stat.h>
#include <thread>
#include <vector>

#include "case_files.hpp"
#include "celldda/trace.hpp"
#include "comparison.hpp"
#include "failure_report.hpp"
#include "gate_corpus.hpp"
#include "tally.hpp"

namespace celldda::gate {
namespace {

const char* const usage =
    "usage: celldda-gate [options]\n"
    "\n"
    "Compares the library's modes with the exact oracle on a seeded corpus of hard rays\n"
    "(categories: uniform, half-integer, integer, near-boundary, lattice-direction,\n"
    "huge-coordinate, tiny-direction, long, boundary-plane, degenerate, invalid, far-origin,\n"
    "subnormal-direction, product-extremes; both conventions, both precisions, levels 0,\n"
    "3, 7). Prints a table per mode and category, writes it to DIR/gate-summary.md and\n"
    "DIR/gate-summary.json, and exits 1 when exact mode differs from the oracle on any ray\n"
    "(0 otherwise, 2 for bad arguments).\n"
    "\n"
    "options:\n"
    "  --rays N        rays to check (default 1000000)\n"
    "  --seconds S     stop starting rays after S seconds (default: no limit)\n"
    "  --seed X        corpus seed (default 20261213); ray i depends on (X, i) only\n"
    "  --first I       number of the first ray (default 0), to replay part of a run\n"
    "  --modes LIST    comma-separated modes among exact,seed,fast (default all)\n"
    "  --threads K     worker threads (default: every core)\n"
    "  --max-cells N   cap per ray, for the library and the oracle alike (default 200000)\n"
    "  --cases PATH    also replay the hard cases in PATH (a file, or a folder of *.txt),\n"
    "                  each in both conventions, both precisions and levels 0, 3, 7;\n"
    "                  repeatable; with --rays 0 only the cases run\n"
    "  --out DIR       where the summaries go (default gate)\n"
    "  --quiet         no progress bar\n"
    "  -h, --help      this text\n";

struct Options {
  std::uint64_t rays = 1000000;
  double seconds = 0;  // 0: no limit
  std::uint64_t seed = 20261213;
  std::uint64_t first = 0;
  bool modes[mode_count] = {true, true, true};
  unsigned threads = std::max(1u, std::thread::hardware_concurrency());
  std::uint64_t max_cells = 200000;
  std::string out = "gate";
  std::vector<std::string> cases;
  bool quiet = false;
};

int bad_arguments(const std::string& message) {
  std::fprintf(stderr, "celldda-gate: %s\ntry 'celldda-gate --help'\n", message.c_str());
  return 2;
}

bool parse_number(const char* text, double& out) {
  char* end = nullptr;
  out = std::strtod(text, &end);
  return end != text && *end == '\0' && out >= 0;
}

// Returns -1 to go on, else the exit status.
int parse(int argc, char** argv, Options& o) {
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    if (arg == "-h" || arg == "--help") {
      std::fputs(usage, stdout);
      return 0;
    }
    if (arg == "--quiet") {
      o.quiet = true;
      continue;
    }
    if (i + 1 == argc) return bad_arguments("unknown option or missing value: " + arg);
    const char* value = argv[++i];
    double number = 0;
    const bool numeric = parse_number(value, number);
    if (arg == "--rays" && numeric) o.rays = static_cast<std::uint64_t>(number);
    else if (arg == "--seconds" && numeric && number > 0) o.seconds = number;
    else if (arg == "--seed" && numeric) o.seed = std::strtoull(value, nullptr, 10);
    else if (arg == "--first" && numeric) o.first = std::strtoull(value, nullptr, 10);
    else if (arg == "--threads" && numeric && number >= 1 && number <= 256) o.threads = static_cast<unsigned>(number);
    else if (arg == "--max-cells" && numeric && number >= 1) o.max_cells = static_cast<std::uint64_t>(number);
    else if (arg == "--out") o.out = value;
    else if (arg == "--cases") o.cases.push_back(value);
    else if (arg == "--modes") {
      std::fill(std::begin(o.modes), std::end(o.modes), false);
      std::string list = std::string(value) + ",";
      for (std::size_t start = 0, comma; (comma = list.find(',', start)) != std::string::npos; start = comma + 1) {
        Mode mode;
        if (!parse_mode(list.substr(start, comma - start).c_str(), mode))
          return bad_arguments("--modes takes exact, seed and fast, not " + std::string(value));
        o.modes[static_cast<int>(mode)] = true;
      }
    } else {
      return bad_arguments("bad option or value: " + arg + " " + value);
    }
  }
  return -1;
}

// Failures kept for the report: the first few by ray number, so runs print the same ones.
class Failures {
 public:
  static constexpr std::size_t kept = 5;
  void add(std::uint64_t number, std::string report) {
    std::lock_guard<std::mutex> lock(mutex_);
    reports_.emplace(number, std::move(report));
    if (reports_.size() > kept) reports_.erase(std::prev(reports_.end()));
  }
  void print() const {
    for (const auto& [number, report] : reports_) std::fputs(report.c_str(), stdout);
  }

 private:
  std::mutex mutex_;
  std::map<std::uint64_t, std::string> reports_;
};

template <class T>
void check_ray(const Options& o, std::uint64_t number, const CorpusRay& corpus, Tally& tally, Failures& failures) {
  const Ray<T> ray = text::to_ray<T>(corpus.values);
  const RoundedAnswer<T> reference = round_answer<T>(oracle::trace(ray, corpus.grid, o.max_cells));
  LibraryAnswer<T> library;
  for (int m = 0; m < mode_count; ++m) {
    if (!o.modes[m]) continue;
    library.entries.clear();
    library.result = trace(ray, corpus.grid, static_cast<Mode>(m), o.max_cells,
                           [&](const Entry<T>& e) { library.entries.push_back(e); });
    const Comparison comparison = compare(library, reference);
    tally.counts[m][static_cast<int>(corpus.category)].add(comparison);
    if (static_cast<Mode>(m) != Mode::exact) continue;
    tally.exact_paths += library.result.path_counts;
    if (!comparison.identical) failures.add(number, failure_report(number, corpus, library, reference, comparison));
  }
}

void print_progress(std::uint64_t done, std::uint64_t total, double elapsed, bool terminal) {
  const double share = total == 0 ? 1.0 : static_cast<double>(done) / static_cast<double>(total);
  const double rate = elapsed > 0 ? static_cast<double>(done) / elapsed : 0;
  const int filled = static_cast<int>(share * 30);
  std::fprintf(stderr, "%s[%.*s%*s] %5.1f%% %llu/%llu rays, %.0f rays/s, ETA %.0f s%s",
               terminal ? "\r" : "", filled, "##############################", 30 - filled, "", 100 * share,
               (unsigned long long)done, (unsigned long long)total, rate,
               rate > 0 ? static_cast<double>(total - done) / rate : 0.0, terminal ? "" : "\n");
  std::fflush(stderr);
}

bool write_file(const std::string& path, const std::string& text) {
  std::ofstream file(path);
  file << text;
  return static_cast<bool>(file);
}

int run(const Options& o) {
  std::vector<CorpusRay> cases;
  std::string error;
  if (!load_case_rays(o.cases, cases, error)) return bad_arguments(error);
  const std::uint64_t total_rays = cases.size() + o.rays;
  std::printf("celldda-gate: %zu case rays, then seed %llu rays %llu..%llu, %u threads\n", cases.size(),
              (unsigned long long)o.seed, (unsigned long long)o.first,
              (unsigned long long)(o.first + o.rays) - 1, o.threads);
  const auto start = std::chrono::steady_clock::now();
  const auto elapsed = [&] { return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(); };
  std::atomic<std::uint64_t> next{0}, done{0};
  std::atomic<unsigned> running{o.threads};
  std::vector<Tally> tallies(o.threads);
  Failures failures;
  constexpr std::uint64_t chunk = 64;
  std::vector<std::thread> workers;
  for (unsigned w = 0; w < o.threads; ++w) {
    workers.emplace_back([&, w] {
      for (;;) {
        const std::uint64_t begin = next.fetch_add(chunk);
        if (begin >= total_rays || (o.seconds > 0 && elapsed() > o.seconds)) break;
        for (std::uint64_t i = begin; i < std::min(total_rays, begin + chunk); ++i) {
          // Case rays are numbered from 0 before the corpus's, which keep their own numbers.
          const bool is_case = i < cases.size();
          const std::uint64_t number = is_case ? i : o.first + (i - cases.size());
          const CorpusRay corpus = is_case ? cases[i] : corpus_ray(o.seed, number);
          if (corpus.precision == text::Precision::float32)
            check_ray<float>(o, number, corpus, tallies[w], failures);
          else
            check_ray<double>(o, number, corpus, tallies[w], failures);
          done.fetch_add(1, std::memory_order_relaxed);
        }
      }
      running.fetch_sub(1);
    });
  }
  const bool terminal = !o.quiet && isatty(STDERR_FILENO);
  // Redrawn five times a second on a terminal; a line every ten seconds in a log.
  for (double last = -1e9; running.load() > 0;) {
    std::this_thread::sleep_for(std::chrono::milliseconds(200));
    const double now = elapsed();
    if (!o.quiet && (terminal || now - last >= 10)) {
      print_progress(done.load(), total_rays, now, terminal);
      last = now;
    }
  }
  for (std::thread& w : workers) w.join();
  if (!o.quiet) {
    print_progress(done.load(), total_rays, elapsed(), terminal);
    if (terminal) std::fputs("\n", stderr);
  }

  Tally total;
  for (const Tally& t : tallies) total += t;
  const double seconds = elapsed();
  std::printf("checked %llu rays in %.1f s\n\n%s", (unsigned long long)total.rays(), seconds, format_text(total).c_str());
  mkdir(o.out.c_str(), 0777);
  const std::string md = o.out + "/gate-summary.md", json = o.out + "/gate-summary.json";
  if (!write_file(md, format_markdown(total, "celldda differential gate")) || !write_file(json, format_json(total, o.seed, seconds)))
    std::fprintf(stderr, "celldda-gate: cannot write %s or %s\n", md.c_str(), json.c_str());
  else
    std::printf("\nwrote %s and %s\n", md.c_str(), json.c_str());
  if (!o.modes[static_cast<int>(Mode::exact)]) return 0;
  const std::uint64_t differences = total.mode_total(static_cast<int>(Mode::exact)).differences();
  if (differences == 0) {
    std::printf("PASS: exact mode identical to the oracle on all %llu rays\n", (unsigned long long)total.rays());
    return 0;
  }
  std::printf("\n");
  failures.print();
  std::printf("FAIL: exact mode differs from the oracle on %llu of %llu rays (first %zu shown)\n",
              (unsigned long long)differences, (unsigned long long)total.rays(), Failures::kept);
  return 1;
}

}  // namespace
}  // namespace celldda::gate

int main(int argc, char** argv) {
  celldda::gate::Options options;
  const int stop = celldda::gate::parse(argc, argv, options);
  if (stop >= 0) return stop;
  return celldda::gate::run(options);
}
