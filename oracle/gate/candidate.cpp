#include "candidate.hpp"

#include <cstdio>
#include <type_traits>

#include "candidate_process.hpp"

namespace celldda::gate {

namespace {

const char* convention_name(Convention convention) { return convention == Convention::cell ? "cell" : "node"; }
const char* precision_name(text::Precision precision) {
  return precision == text::Precision::float32 ? "float" : "double";
}

void replace_all(std::string& text, const std::string& field, const std::string& value) {
  for (std::size_t at = text.find(field); at != std::string::npos; at = text.find(field, at + value.size()))
    text.replace(at, field.size(), value);
}

// A text answer as T. Times printed in another precision make it unparsable: the contract
// prints the ray's precision.
template <class T>
CandidateAnswer<T> typed(const TextAnswer& text) {
  CandidateAnswer<T> out;
  out.fault = text.fault;
  out.detail = text.detail;
  if (out.fault != Fault::none) return out;
  if (text.rejected) {
    // A stand-in reason until match_rejection sees the oracle's.
    out.answer.result.error = RayError::non_finite;
    out.text_rejection = true;
    return out;
  }
  out.answer.result.truncated = text.truncated;
  out.answer.result.entries = text.entries.size();
  out.answer.entries.reserve(text.entries.size());
  for (const Entry<double>& e : text.entries) {
    const T enter = static_cast<T>(e.t_enter), exit = static_cast<T>(e.t_exit);
    if (static_cast<double>(enter) != e.t_enter || static_cast<double>(exit) != e.t_exit) {
      out.fault = Fault::unparsable;
      out.detail = std::is_same_v<T, float> ? "a time that is not a float" : "a time that is not a double";
      out.answer.entries.clear();
      return out;
    }
    out.answer.entries.push_back({e.ijk, enter, exit});
  }
  return out;
}

template <class T>
std::vector<CandidateAnswer<T>> outside_batch(const Candidate& candidate, Grid grid,
                                              const std::vector<std::array<double, 8>>& rays,
                                              std::uint64_t max_cells, RestartBudget& budget, BatchEvents& events) {
  const text::Precision precision = std::is_same_v<T, float> ? text::Precision::float32 : text::Precision::float64;
  const std::string command = candidate.command_for(grid, precision, max_cells);
  std::vector<TextAnswer> answers(rays.size());
  std::size_t next = 0;      // the first ray not settled
  bool isolate = false;      // after a failure: the first unsettled ray runs alone
  bool given_up = budget.exhausted();
  while (next < rays.size() && !given_up) {
    const std::size_t count = isolate ? 1 : rays.size() - next;
    std::vector<std::string> lines;
    for (std::size_t i = next; i < next + count; ++i) lines.push_back(ray_line(rays[i]));
    AnswerStream stream(count, max_cells);
    const ProcessEnd end =
        run_candidate_process(command, lines, candidate.outside.timeout_seconds, candidate.outside.stderr_path, stream);
    if (!end.timed_out) stream.finish();
    events.extra += stream.extra();
    const std::size_t settled = static_cast<std::size_t>(std::min<std::uint64_t>(stream.settled(), count));
    for (std::size_t i = 0; i < settled; ++i) answers[next + i] = stream.answers()[i];
    if (end.normal()) {
      for (std::size_t i = next + settled; i < next + count; ++i)
        answers[i].detail = "no answer: the output ended first (" + std::to_string(settled) + " of " +
                            std::to_string(count) + " answered)";
      next += count;
      isolate = false;
      continue;
    }
    const std::string what = end.describe(candidate.outside.timeout_seconds);
    (end.timed_out ? events.hangs : events.crashes) += 1;
    events.last = what + ", running `" + command + "`";
    if (settled == count) {  // it answered everything, then failed: the answers stand
      next += count;
      isolate = false;
      continue;
    }
    if (isolate) {  // it fails on this ray alone: that ray is lost
      answers[next].fault = Fault::missing;
      answers[next].detail = "no answer: " + what + " on this ray alone";
      ++next;
      isolate = false;
    } else {
      next += settled;
      isolate = true;
    }
    given_up = !budget.take();
  }
  for (std::size_t i = next; i < rays.size(); ++i)
    answers[i].detail = "no answer: candidate given up after its restarts";
  std::vector<CandidateAnswer<T>> typed_answers;
  typed_answers.reserve(rays.size());
  for (const TextAnswer& answer : answers) typed_answers.push_back(typed<T>(answer));
  return typed_answers;
}

}  // namespace

bool RestartBudget::take() {
  std::lock_guard<std::mutex> lock(mutex_);
  if (left_ == 0) {
    exhausted_ = true;
    return false;
  }
  --left_;
  return true;
}

std::string ray_line(const std::array<double, 8>& v) {
  char line[400];
  std::snprintf(line, sizeof line, "%a %a %a %a %a %a %a %a", v[0], v[1], v[2], v[3], v[4], v[5], v[6], v[7]);
  return line;
}

std::string Candidate::command_for(Grid grid, text::Precision precision, std::uint64_t max_cells) const {
  std::string text = command;
  replace_all(text, "{convention}", convention_name(grid.convention));
  replace_all(text, "{precision}", precision_name(precision));
  replace_all(text, "{level}", std::to_string(grid.level));
  replace_all(text, "{max_cells}", std::to_string(max_cells));
  return text;
}

std::string Candidate::reproduce_command(Grid grid, text::Precision precision, std::uint64_t max_cells) const {
  if (kind == CandidateKind::outside) return command_for(grid, precision, max_cells);
  return std::string(CELLDDA_TOOL_PATH " trace --mode ") + name + " --convention " + convention_name(grid.convention) +
         " --precision " + precision_name(precision) + " --level " + std::to_string(grid.level) + " --max-cells " +
         std::to_string(max_cells);
}

template <class T>
std::vector<CandidateAnswer<T>> answer_batch(const Candidate& candidate, Grid grid,
                                             const std::vector<std::array<double, 8>>& rays, std::uint64_t max_cells,
                                             RestartBudget& budget, BatchEvents& events) {
  if (candidate.kind == CandidateKind::outside)
    return outside_batch<T>(candidate, grid, rays, max_cells, budget, events);
  std::vector<CandidateAnswer<T>> answers(rays.size());
  for (std::size_t i = 0; i < rays.size(); ++i) {
    LibraryAnswer<T>& library = answers[i].answer;
    const Ray<T> ray = text::to_ray<T>(rays[i]);
    const auto sink = [&](const Entry<T>& e) { library.entries.push_back(e); };
#ifdef CELLDDA_HAVE_PEERS
    if (candidate.kind == CandidateKind::peer) {
      library.result = peers::trace_peer_with(candidate.peer, ray, grid, max_cells, sink);
      continue;
    }
#endif
    library.result = trace(ray, grid, candidate.mode, max_cells, sink);
  }
  return answers;
}

template std::vector<CandidateAnswer<float>> answer_batch<float>(const Candidate&, Grid,
                                                                 const std::vector<std::array<double, 8>>&,
                                                                 std::uint64_t, RestartBudget&, BatchEvents&);
template std::vector<CandidateAnswer<double>> answer_batch<double>(const Candidate&, Grid,
                                                                   const std::vector<std::array<double, 8>>&,
                                                                   std::uint64_t, RestartBudget&, BatchEvents&);

}  // namespace celldda::gate
