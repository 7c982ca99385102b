// celldda-gate: the differential gate. Traces a seeded corpus with every candidate (celldda's
// modes, OpenVDB's and NanoVDB's traversals, outside programs through the trace text format),
// compares each answer with the exact oracle, prints a summary per candidate and category,
// writes it as Markdown, JSON and JUnit, shrinks failing rays, then runs the tree stage
// (tree_stage.hpp: the tree queries on the built-in scenes against the brute force), and exits
// non-zero when a required candidate or the tree stage differs.
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <csignal>
#include <memory>
#include <optional>
#include <tuple>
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

#include "candidate.hpp"
#include "case_files.hpp"
#include "celldda/trace.hpp"
#include "ci_outputs.hpp"
#include "comparison.hpp"
#include "failure_report.hpp"
#include "gate_corpus.hpp"
#include "shrink.hpp"
#include "tally.hpp"
#include "points_stage.hpp"
#include "tree_stage.hpp"

#ifdef CELLDDA_HAVE_PEERS
#define PEER_MODES ",\n                  openvdb-dda,nanovdb-dda,nanovdb-hdda"
#else
#define PEER_MODES " (built without OpenVDB and NanoVDB)"
#endif

namespace celldda::gate {
namespace {

const char* const usage =
    "usage: celldda-gate [options]\n"
    "\n"
    "Compares candidate traversals with the exact oracle on a seeded corpus of hard rays\n"
    "(categories: uniform, half-integer, integer, near-boundary, lattice-direction,\n"
    "huge-coordinate, tiny-direction, long, boundary-plane, degenerate, invalid, far-origin,\n"
    "subnormal-direction, product-extremes; both conventions, both precisions, levels 0,\n"
    "3, 7). The candidates are celldda's modes, OpenVDB's and NanoVDB's traversals (linked\n"
    "in), and outside programs that speak the trace text format (--candidate). Prints a\n"
    "table per candidate and category, writes it to DIR/gate-summary.md and\n"
    "DIR/gate-summary.json, shrinks failing rays and prints them. Then the tree stage\n"
    "(--tree-rays) checks the library's tree queries on the built-in scenes against the\n"
    "oracle's brute force. Exits 1 when a required candidate differs from the oracle on\n"
    "any ray, crashed, hung or printed answers for no ray, or the tree stage finds a\n"
    "difference (0 otherwise, 2 for bad arguments).\n"
    "\n"
    "options:\n"
    "  --rays N        rays to check (default 1000000)\n"
    "  --seconds S     stop starting rays after S seconds (default: no limit)\n"
    "  --seed X        corpus seed (default 20261213); ray i depends on (X, i) only\n"
    "  --first I       number of the first ray (default 0), to replay part of a run\n"
    "  --modes LIST    comma-separated built-in candidates among exact,seed,fast" PEER_MODES "\n"
    "                  (default exact,seed,fast)\n"
    "  --candidate NAME='COMMAND'\n"
    "                  an outside candidate: COMMAND (run by /bin/sh) reads ray lines on\n"
    "                  standard input and prints the trace format (contract section 5),\n"
    "                  answering in order; {convention} {precision} {level} {max_cells} in\n"
    "                  it are replaced per grid. Repeatable. Rays go in batches through a\n"
    "                  pipe, one process per batch and grid, its input closed at the end\n"
    "  --require LIST  candidates that must be identical for exit 0 (default exact, when\n"
    "                  run); repeatable\n"
    "  --batch N       rays a worker takes at once when outside candidates run (default\n"
    "                  4096; a batch is split by grid and precision)\n"
    "  --candidate-timeout S   seconds an outside candidate may take on one batch before\n"
    "                  it is killed and counted as a hang (default 60)\n"
    "  --candidate-restarts N  restarts an outside candidate gets after crashes and hangs\n"
    "                  over the run before it is given up (default 20)\n"
    "  --shrink K      failing rays shrunk per candidate and category (default 3; 0: none);\n"
    "                  the other failing cases are reported with the ray as found\n"
    "  --shrink-evaluations N  rays tried per shrink (default 400; an outside candidate\n"
    "                  runs one process per round of tries)\n"
    "  --junit FILE    also write JUnit XML: a test case per candidate, category, grid\n"
    "  --save-failures DIR  write each shrunk failing ray as a case file (oracle/cases/)\n"
    "  --threads K     worker threads (default: every core)\n"
    "  --max-cells N   cap per ray, for the library and the oracle alike (default 200000)\n"
    "  --cases PATH    also replay the hard cases in PATH (a file, or a folder of *.txt),\n"
    "                  each in both conventions, both precisions and levels 0, 3, 7;\n"
    "                  repeatable; with --rays 0 only the cases run\n"
    "  --tree-rays N   the tree stage: every tree query of the library on the built-in\n"
    "                  scenes (celldda scene's kinds), N seeded rays per scene grid in index\n"
    "                  space and N in world space, each in both conventions and precisions\n"
    "                  through both adapters (OpenVDB, NanoVDB), compared with the oracle's\n"
    "                  brute force; any difference fails the gate (default 2000; 0: off)\n"
    "  --tree-kinds LIST  the scene kinds the tree stage builds (default: all)\n"
    "  --tree-corrupt QUERY  testing the gate: the library's first item of QUERY (active,\n"
    "                  active-whole, first, spans, nodes, zero-crossing) is nudged by one\n"
    "                  ulp before the comparison, which must then fail\n"
    "  --point-rays N  the points stage: first, all and any hit on the point-clusters\n"
    "                  scene's PointIndexGrid (three radius sets), N seeded world rays a set,\n"
    "                  compared with a brute force over every point; any difference fails\n"
    "                  the gate (default 5000; 0: off)\n"
    "  --out DIR       where the summaries and the candidates' standard error go\n"
    "                  (default gate)\n"
    "  --quiet         no progress bar\n"
    "  -h, --help      this text\n";

struct Options {
  std::uint64_t rays = 1000000;
  double seconds = 0;  // 0: no limit
  std::uint64_t seed = 20261213;
  std::uint64_t first = 0;
  std::vector<Candidate> candidates;  // built-in ones first, in --modes order
  std::vector<std::string> required;
  bool required_given = false;
  std::uint64_t batch = 4096;
  OutsideSettings outside;
  std::uint64_t shrink = 3;
  std::uint64_t shrink_evaluations = 400;
  std::string junit, save_failures;
  unsigned threads = std::max(1u, std::thread::hardware_concurrency());
  std::uint64_t max_cells = 200000;
  std::string out = "gate";
  std::vector<std::string> cases;
  TreeStageOptions tree;  // its seed and threads are the run's
  PointsStageOptions points;  // its seed is the run's
  bool quiet = false;
  bool has_outside() const {
    for (const Candidate& c : candidates)
      if (c.kind == CandidateKind::outside) return true;
    return false;
  }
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

// A built-in candidate by name: a mode or a peer.
bool built_in(const std::string& name, Candidate& candidate) {
  candidate.name = name;
  if (parse_mode(name.c_str(), candidate.mode)) {
    candidate.kind = CandidateKind::mode;
    return true;
  }
#ifdef CELLDDA_HAVE_PEERS
  if (peers::parse_peer(name.c_str(), candidate.peer)) {
    candidate.kind = CandidateKind::peer;
    return true;
  }
#endif
  return false;
}

std::vector<std::string> split(const std::string& list) {
  std::vector<std::string> parts;
  std::string text = list + ",";
  for (std::size_t start = 0, comma; (comma = text.find(',', start)) != std::string::npos; start = comma + 1)
    parts.push_back(text.substr(start, comma - start));
  return parts;
}

bool has_candidate(const Options& o, const std::string& name) {
  for (const Candidate& c : o.candidates)
    if (c.name == name) return true;
  return false;
}

// Returns -1 to go on, else the exit status.
int parse(int argc, char** argv, Options& o) {
  std::vector<std::string> modes = {"exact", "seed", "fast"};
  std::vector<Candidate> outside;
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
    else if (arg == "--batch" && numeric && number >= 1) o.batch = static_cast<std::uint64_t>(number);
    else if (arg == "--candidate-timeout" && numeric && number > 0) o.outside.timeout_seconds = number;
    else if (arg == "--candidate-restarts" && numeric) o.outside.restarts = static_cast<std::uint64_t>(number);
    else if (arg == "--shrink" && numeric) o.shrink = static_cast<std::uint64_t>(number);
    else if (arg == "--shrink-evaluations" && numeric && number >= 1)
      o.shrink_evaluations = static_cast<std::uint64_t>(number);
    else if (arg == "--junit" && *value != '\0') o.junit = value;
    else if (arg == "--save-failures" && *value != '\0') o.save_failures = value;
    else if (arg == "--out") o.out = value;
    else if (arg == "--cases") o.cases.push_back(value);
    else if (arg == "--tree-rays" && numeric) o.tree.rays = static_cast<std::uint64_t>(number);
    else if (arg == "--tree-kinds") o.tree.kinds = split(value);
    else if (arg == "--point-rays" && numeric) o.points.rays = static_cast<std::uint64_t>(number);
    else if (arg == "--tree-corrupt") {
      const auto& queries = tree_stage_queries();
      if (std::find(queries.begin(), queries.end(), value) == queries.end())
        return bad_arguments(std::string("--tree-corrupt takes a query name, not ") + value);
      o.tree.corrupt = value;
    } else if (arg == "--modes") modes = split(value);
    else if (arg == "--require") {
      o.required_given = true;
      for (const std::string& name : split(value)) o.required.push_back(name);
    } else if (arg == "--candidate") {
      const std::string spec = value;
      const std::size_t equals = spec.find('=');
      Candidate candidate;
      if (equals == std::string::npos || equals == 0 || equals + 1 == spec.size())
        return bad_arguments("--candidate takes NAME='COMMAND', not " + spec);
      candidate.name = spec.substr(0, equals);
      candidate.command = spec.substr(equals + 1);
      candidate.kind = CandidateKind::outside;
      if (built_in(candidate.name, candidate))
        return bad_arguments("--candidate " + candidate.name + ": the name of a built-in mode");
      candidate.kind = CandidateKind::outside;
      outside.push_back(candidate);
    } else {
      return bad_arguments("bad option or value: " + arg + " " + value);
    }
  }
  for (const std::string& name : modes) {
    Candidate candidate;
    if (!built_in(name, candidate))
      return bad_arguments("--modes takes exact, seed, fast" PEER_MODES ", not " + name);
    if (!has_candidate(o, name)) o.candidates.push_back(candidate);
  }
  for (Candidate& candidate : outside) {
    if (has_candidate(o, candidate.name)) return bad_arguments("two candidates named " + candidate.name);
    candidate.outside = o.outside;
    candidate.outside.stderr_path = o.out + "/candidate-" + candidate.name + ".stderr";
    o.candidates.push_back(candidate);
  }
  if (!o.required_given && has_candidate(o, "exact")) o.required = {"exact"};
  for (const std::string& name : o.required)
    if (!has_candidate(o, name)) return bad_arguments("--require " + name + ": no such candidate runs");
  return -1;
}

bool is_required(const Options& o, const std::string& name) {
  return std::find(o.required.begin(), o.required.end(), name) != o.required.end();
}

// What the run keeps besides the table: the last misbehaviour of each outside candidate.
struct RunState {
  explicit RunState(const Options& o) {
    for (const Candidate& c : o.candidates) budgets.push_back(std::make_unique<RestartBudget>(c.outside.restarts));
    last_events.resize(o.candidates.size());
  }
  std::vector<std::unique_ptr<RestartBudget>> budgets;
  std::mutex mutex;
  std::vector<std::string> last_events;
};

// The rays of one batch that share a grid and precision, with their oracle answers.
struct Group {
  std::vector<std::uint64_t> numbers;
  std::vector<CorpusRay> rays;
};

template <class T>
void check_group(const Options& o, const Group& group, Tally& tally, RunState& state) {
  const Grid grid = group.rays.front().grid;
  std::vector<std::array<double, 8>> values;
  std::vector<RoundedAnswer<T>> references;
  for (const CorpusRay& ray : group.rays) {
    values.push_back(ray.values);
    references.push_back(round_answer<T>(oracle::trace(text::to_ray<T>(ray.values), grid, o.max_cells)));
  }
  for (std::size_t c = 0; c < o.candidates.size(); ++c) {
    const Candidate& candidate = o.candidates[c];
    BatchEvents events;
    std::vector<CandidateAnswer<T>> answers =
        answer_batch<T>(candidate, grid, values, o.max_cells, *state.budgets[c], events);
    for (std::size_t i = 0; i < values.size(); ++i) {
      CandidateAnswer<T>& answer = answers[i];
      match_rejection(answer, references[i].error);
      const Comparison comparison =
          answer.fault != Fault::none ? faulted(answer.fault) : compare(answer.answer, references[i]);
      const CorpusRay& ray = group.rays[i];
      tally.counts[c][static_cast<int>(ray.category)].add(comparison);
      CaseCounts& counts = tally.cases[{c, ray.category, grid.convention, ray.precision, grid.level}];
      ++counts.rays;
      if (!comparison.identical) counts.add_failure(group.numbers[i], ray);
      if (candidate.kind == CandidateKind::mode && candidate.mode == Mode::exact)
        tally.exact_paths += answer.answer.result.path_counts;
    }
    if (events.crashes + events.hangs + events.extra == 0) continue;
    // Misbehaviour belongs to the batch: it is counted with the batch's last ray's category.
    const CorpusRay& last = group.rays.back();
    tally.counts[c][static_cast<int>(last.category)].add(events);
    tally.cases[{c, last.category, grid.convention, last.precision, grid.level}].events +=
        events.crashes + events.hangs + events.extra;
    std::lock_guard<std::mutex> lock(state.mutex);
    if (!events.last.empty()) state.last_events[c] = events.last;
  }
}

// Splits a batch by grid and precision, in ray order within each.
void check_batch(const Options& o, const std::vector<std::uint64_t>& numbers, const std::vector<CorpusRay>& rays,
                 Tally& tally, RunState& state) {
  std::map<std::tuple<int, unsigned, int>, Group> groups;
  for (std::size_t i = 0; i < rays.size(); ++i) {
    Group& group = groups[{static_cast<int>(rays[i].grid.convention), rays[i].grid.level,
                           static_cast<int>(rays[i].precision)}];
    group.numbers.push_back(numbers[i]);
    group.rays.push_back(rays[i]);
  }
  for (const auto& [key, group] : groups) {
    if (group.rays.front().precision == text::Precision::float32) check_group<float>(o, group, tally, state);
    else check_group<double>(o, group, tally, state);
  }
}

// Evaluates `candidate` on rays shaped like `like` (its grid, precision and category).
template <class T>
std::vector<std::optional<FailureShape>> shapes_of(const Options& o, const Candidate& candidate, const CorpusRay& like,
                                                   const std::vector<std::array<double, 8>>& rays,
                                                   RestartBudget& budget) {
  BatchEvents events;
  std::vector<CandidateAnswer<T>> answers = answer_batch<T>(candidate, like.grid, rays, o.max_cells, budget, events);
  std::vector<std::optional<FailureShape>> shapes;
  for (std::size_t i = 0; i < rays.size(); ++i) {
    const RoundedAnswer<T> reference =
        round_answer<T>(oracle::trace(text::to_ray<T>(rays[i]), like.grid, o.max_cells));
    match_rejection(answers[i], reference.error);
    const Comparison comparison =
        answers[i].fault != Fault::none ? faulted(answers[i].fault) : compare(answers[i].answer, reference);
    if (comparison.identical) shapes.emplace_back();
    else shapes.push_back(shape_of(answers[i].answer.entries, reference, comparison));
  }
  return shapes;
}

// The failure of case `key`: its first failing ray, shrunk when `shrink`, with its lists.
template <class T>
Failure make_failure(const Options& o, const CaseKey& key, const CaseCounts& counts, bool shrink, RunState& state) {
  const Candidate& candidate = o.candidates[key.candidate];
  RestartBudget& budget = *state.budgets[key.candidate];
  Failure f;
  f.candidate = key.candidate;
  f.number = counts.first_failure;
  f.original = counts.first_failing_ray;
  f.shrunk = f.original.values;
  const std::vector<std::optional<FailureShape>> found = shapes_of<T>(o, candidate, f.original, {f.shrunk}, budget);
  // An outside candidate may answer differently the second time (or be given up): the shape
  // then stays the unknown kind of the run, and the ray is not shrunk.
  f.shape = found[0] ? *found[0] : FailureShape{FailureShape::Kind::fault, Fault::missing};
  if (shrink && found[0]) {
    const EvaluateBatch evaluate = [&](const std::vector<std::array<double, 8>>& rays) {
      return shapes_of<T>(o, candidate, f.original, rays, budget);
    };
    f.shrunk = shrink_ray(f.original.values, std::is_same_v<T, float>, f.shape, evaluate, o.shrink_evaluations);
    f.was_shrunk = true;
  }
  BatchEvents events;
  std::vector<CandidateAnswer<T>> answer = answer_batch<T>(candidate, f.original.grid, {f.shrunk}, o.max_cells,
                                                           budget, events);
  const RoundedAnswer<T> reference =
      round_answer<T>(oracle::trace(text::to_ray<T>(f.shrunk), f.original.grid, o.max_cells));
  match_rejection(answer[0], reference.error);
  const Comparison comparison =
      answer[0].fault != Fault::none ? faulted(answer[0].fault) : compare(answer[0].answer, reference);
  f.lists = side_by_side(answer[0], reference, comparison);
  f.reproduce = reproduce_line(candidate, f.original, f.shrunk, o.max_cells);
  return f;
}

// Every failing case's first ray, the first --shrink of each candidate and category shrunk.
std::map<CaseKey, Failure> collect_failures(const Options& o, const Tally& total, RunState& state) {
  std::map<std::pair<std::size_t, Category>, std::vector<std::pair<std::uint64_t, CaseKey>>> by_category;
  for (const auto& [key, counts] : total.cases)
    if (counts.failures > 0) by_category[{key.candidate, key.category}].push_back({counts.first_failure, key});
  std::map<CaseKey, Failure> failures;
  for (auto& [candidate_category, keys] : by_category) {
    std::sort(keys.begin(), keys.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
    for (std::size_t i = 0; i < keys.size(); ++i) {
      const CaseKey& key = keys[i].second;
      const CaseCounts& counts = total.cases.at(key);
      if (i >= o.shrink) {  // reported as found, without running the candidate again
        Failure& f = failures[key];
        f.candidate = key.candidate;
        f.number = counts.first_failure;
        f.original = counts.first_failing_ray;
        f.shrunk = f.original.values;
        f.shape = {FailureShape::Kind::fault, Fault::none};
        f.lists = "  (lists: run the reproducing command)\n";
        f.reproduce = reproduce_line(o.candidates[key.candidate], f.original, f.shrunk, o.max_cells);
        continue;
      }
      failures[key] = counts.first_failing_ray.precision == text::Precision::float32
                          ? make_failure<float>(o, key, counts, true, state)
                          : make_failure<double>(o, key, counts, true, state);
    }
  }
  return failures;
}

void print_progress(std::uint64_t done, std::uint64_t total, double elapsed, bool terminal);
bool write_file(const std::string& path, const std::string& text);

int run(const Options& o) {
  std::vector<CorpusRay> cases;
  std::string error;
  if (!load_case_rays(o.cases, cases, error)) return bad_arguments(error);
  mkdir(o.out.c_str(), 0777);
  const std::uint64_t total_rays = cases.size() + o.rays;
  std::printf("celldda-gate: %zu case rays, then seed %llu rays %llu..%llu, %u threads\n", cases.size(),
              (unsigned long long)o.seed, (unsigned long long)o.first,
              (unsigned long long)(o.first + o.rays) - 1, o.threads);
  std::vector<std::string> names;
  for (const Candidate& c : o.candidates) {
    names.push_back(c.name);
#ifdef CELLDDA_HAVE_PEERS
    if (c.kind == CandidateKind::peer)
      std::printf("candidate %s: %s, built against %s\n", c.name.c_str(), peers::peer_name(c.peer),
                  peers::peer_library(c.peer));
#endif
    if (c.kind == CandidateKind::outside) std::printf("candidate %s: %s\n", c.name.c_str(), c.command.c_str());
  }
  std::fflush(stdout);
  const auto start = std::chrono::steady_clock::now();
  const auto elapsed = [&] { return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(); };
  std::atomic<std::uint64_t> next{0}, done{0};
  std::atomic<unsigned> running{o.threads};
  std::vector<Tally> tallies(o.threads, Tally(o.candidates.size()));
  RunState state(o);
  // Outside candidates answer a batch per process start: large batches amortise the start.
  const std::uint64_t chunk = o.has_outside() ? o.batch : 64;
  std::vector<std::thread> workers;
  for (unsigned w = 0; w < o.threads; ++w) {
    workers.emplace_back([&, w] {
      for (;;) {
        const std::uint64_t begin = next.fetch_add(chunk);
        if (begin >= total_rays || (o.seconds > 0 && elapsed() > o.seconds)) break;
        std::vector<std::uint64_t> numbers;
        std::vector<CorpusRay> rays;
        for (std::uint64_t i = begin; i < std::min(total_rays, begin + chunk); ++i) {
          // Case rays are numbered from 0 before the corpus's, which keep their own numbers.
          const bool is_case = i < cases.size();
          numbers.push_back(is_case ? i : o.first + (i - cases.size()));
          rays.push_back(is_case ? cases[i] : corpus_ray(o.seed, numbers.back()));
        }
        check_batch(o, numbers, rays, tallies[w], state);
        done.fetch_add(rays.size(), std::memory_order_relaxed);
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

  Tally total(o.candidates.size());
  for (const Tally& t : tallies) total += t;
  const double seconds = elapsed();
  const bool outside = o.has_outside();
  std::printf("checked %llu rays in %.1f s\n\n%s", (unsigned long long)total.rays(), seconds,
              format_text(total, names, outside).c_str());
  for (std::size_t c = 0; c < o.candidates.size(); ++c)
    if (state.budgets[c]->exhausted())
      std::printf("candidate %s given up after %llu restarts; last: %s\n", names[c].c_str(),
                  (unsigned long long)o.candidates[c].outside.restarts, state.last_events[c].c_str());
    else if (!state.last_events[c].empty())
      std::printf("candidate %s misbehaved; last: %s\n", names[c].c_str(), state.last_events[c].c_str());
  // The tree stage, after the corpus: its table and verdict, and its section of the summaries.
  TreeStageOptions tree = o.tree;
  tree.seed = o.seed;
  tree.threads = o.threads;
  const bool tree_ran = tree.rays > 0;
  const TreeStageResult tree_result = tree_ran ? run_tree_stage(tree) : TreeStageResult{};
  if (tree_ran) std::printf("\n%s", tree_stage_text(tree_result, tree).c_str());
  // The points stage, after the tree stage.
  PointsStageOptions points = o.points;
  points.seed = o.seed;
  const bool points_ran = points.rays > 0;
  const PointsStageResult points_result = points_ran ? run_points_stage(points) : PointsStageResult{};
  if (points_ran) std::printf("\n%s", points_stage_text(points_result).c_str());
  const std::string md = o.out + "/gate-summary.md", json = o.out + "/gate-summary.json";
  const std::string tree_md = tree_ran ? tree_stage_markdown(tree_result, tree) : "";
  const std::string points_md = points_ran ? points_stage_markdown(points_result) : "";
  std::string extra_json = tree_ran ? "\"tree_stage\": " + tree_stage_json(tree_result, tree) : "";
  if (points_ran)
    extra_json += (extra_json.empty() ? "" : ", ") + std::string("\"points_stage\": ") + points_stage_json(points_result);
  if (!write_file(md, format_markdown(total, names, outside, "celldda differential gate") + tree_md + points_md) ||
      !write_file(json, format_json(total, names, o.seed, seconds, extra_json)))
    std::fprintf(stderr, "celldda-gate: cannot write %s or %s\n", md.c_str(), json.c_str());
  else
    std::printf("\nwrote %s and %s\n", md.c_str(), json.c_str());

  const std::map<CaseKey, Failure> failures = collect_failures(o, total, state);
  // Reports are printed for the candidates the user asked about: required or outside ones,
  // the first few failing cases of each (every failing case is in the JUnit file).
  constexpr std::size_t printed_per_candidate = 5;
  std::vector<std::size_t> printed(o.candidates.size(), 0);
  for (const auto& [key, failure] : failures) {
    const Candidate& candidate = o.candidates[key.candidate];
    if (!is_required(o, candidate.name) && candidate.kind != CandidateKind::outside) continue;
    if (printed[key.candidate]++ >= printed_per_candidate) continue;
    std::printf("\n%s", failure_report(failure, candidate.name).c_str());
  }
  if (!o.save_failures.empty()) {
    for (const auto& [key, failure] : failures)
      if (!save_failure_case(o.save_failures, failure, names[key.candidate], o.seed, error))
        std::fprintf(stderr, "celldda-gate: %s\n", error.c_str());
    std::printf("\nsaved %zu failing rays as case files in %s\n", failures.size(), o.save_failures.c_str());
  }
  if (!o.junit.empty()) {
    if (write_file(o.junit, junit_xml(total, names, failures, seconds)))
      std::printf("wrote %s\n", o.junit.c_str());
    else
      std::fprintf(stderr, "celldda-gate: cannot write %s\n", o.junit.c_str());
  }

  int status = 0;
  for (std::size_t c = 0; c < o.candidates.size(); ++c) {
    if (!is_required(o, names[c])) continue;
    const Counts counts = total.candidate_total(c);
    if (counts.conforms()) {
      std::printf("PASS: %s identical to the oracle on all %llu rays\n", names[c].c_str(),
                  (unsigned long long)counts.rays);
      continue;
    }
    std::printf("FAIL: %s differs from the oracle on %llu of %llu rays (%llu crashes, %llu hangs, %llu extra "
                "answers)\n",
                names[c].c_str(), (unsigned long long)counts.differences(), (unsigned long long)counts.rays,
                (unsigned long long)counts.crashes, (unsigned long long)counts.hangs,
                (unsigned long long)counts.extra);
    status = 1;
  }
  // A stage built without OpenVDB is skipped (said above), neither passed nor failed.
  if (tree_ran && tree_result.built && !tree_result.passed()) status = 1;
  if (points_ran && points_result.built && !points_result.passed()) status = 1;
  return status;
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

}  // namespace
}  // namespace celldda::gate

int main(int argc, char** argv) {
  // A candidate that exits before reading all its input must not kill the gate.
  std::signal(SIGPIPE, SIG_IGN);
  celldda::gate::Options options;
  const int stop = celldda::gate::parse(argc, argv, options);
  if (stop >= 0) return stop;
  return celldda::gate::run(options);
}
