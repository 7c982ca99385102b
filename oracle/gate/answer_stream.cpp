#include "answer_stream.hpp"

#include <cerrno>
#include <climits>
#include <cstdlib>
#include <cstring>

namespace celldda::gate {

namespace {

// A whole non-negative decimal number from `p`, advancing it; false when there is none.
bool read_count(const char*& p, std::uint64_t& out) {
  if (*p < '0' || *p > '9') return false;
  char* end = nullptr;
  errno = 0;
  out = std::strtoull(p, &end, 10);
  if (errno != 0) return false;
  p = end;
  return true;
}

bool skip_one_space(const char*& p) {
  if (*p != ' ') return false;
  ++p;
  return true;
}

// "i j k t_enter t_exit": three int32 and two numbers strtod reads, single spaces.
bool parse_entry(const std::string& line, Entry<double>& entry) {
  const char* p = line.c_str();
  for (int a = 0; a < 3; ++a) {
    char* end = nullptr;
    errno = 0;
    const long long value = std::strtoll(p, &end, 10);
    if (end == p || errno != 0 || value < INT32_MIN || value > INT32_MAX) return false;
    entry.ijk[a] = static_cast<std::int32_t>(value);
    p = end;
    if (!skip_one_space(p)) return false;
  }
  for (double* t : {&entry.t_enter, &entry.t_exit}) {
    if (*p == ' ' || *p == '\0') return false;
    char* end = nullptr;
    *t = std::strtod(p, &end);
    if (end == p) return false;
    p = end;
    if (t == &entry.t_enter && !skip_one_space(p)) return false;
  }
  return *p == '\0';
}

}  // namespace

AnswerStream::AnswerStream(std::uint64_t rays, std::uint64_t max_entries) : rays_(rays), max_entries_(max_entries) {}

void AnswerStream::close_open(Fault fault, const std::string& detail) {
  TextAnswer& answer = answers_.back();
  if (answer.fault == Fault::none || fault != Fault::none) {
    answer.fault = fault;
    if (fault != Fault::none) answer.detail = detail;
  }
  if (answer.fault != Fault::none) answer.entries.clear();
  open_ = false;
}

void AnswerStream::feed(const std::string& line) {
  if (skipping_extra_ > 0) {  // an extra answer's entries: counted once, with its header
    Entry<double> entry;
    if (parse_entry(line, entry)) {
      --skipping_extra_;
      return;
    }
    skipping_extra_ = 0;
  }
  if (open_) {
    Entry<double> entry;
    if (parse_entry(line, entry)) {
      TextAnswer& answer = answers_.back();
      answer.entries.push_back(entry);
      if (answer.entries.size() == expected_) close_open(Fault::none, "");
      return;
    }
    const std::uint64_t got = answers_.back().entries.size();
    close_open(Fault::unparsable, "answer has " + std::to_string(got) + " of " + std::to_string(expected_) +
                                      " entries, then '" + line.substr(0, 80) + "'");
    skipping_ = true;  // this ray is blamed; the line may still be the next header
  }
  header(line);
}

void AnswerStream::header(const std::string& line) {
  const bool is_ray = line.rfind("ray ", 0) == 0, is_error = line.rfind("error ", 0) == 0;
  const char* p = line.c_str() + (is_ray ? 4 : is_error ? 6 : 0);
  std::uint64_t number = 0, count = 0;
  bool truncated = false, ok = (is_ray || is_error) && read_count(p, number);
  if (ok && is_ray) {
    ok = skip_one_space(p) && read_count(p, count);
    if (ok && std::strcmp(p, " truncated") == 0) truncated = true;
    else ok = ok && *p == '\0';
  } else if (ok) {
    ok = skip_one_space(p) && *p != '\0';  // a reason, any text
  }
  if (!ok) {
    if (!skipping_) stray_ = true;  // a stray line: the next answer is not to be trusted
    skipping_ = true;
    return;
  }
  skipping_ = false;
  const std::uint64_t due = answers_.size();
  if (number < due || number >= rays_) {  // a repeat, or a ray never sent
    ++extra_;
    skipping_extra_ = is_ray ? count : 0;
    return;
  }
  for (std::uint64_t passed = due; passed < number; ++passed) {
    answers_.emplace_back();
    answers_.back().fault = Fault::unparsable;
    answers_.back().detail = "no answer: ray " + std::to_string(number) + " answered where ray " +
                             std::to_string(passed) + " was due";
  }
  answers_.emplace_back();
  TextAnswer& answer = answers_.back();
  answer.fault = Fault::none;
  answer.rejected = is_error;
  answer.truncated = truncated;
  if (stray_) {
    answer.fault = Fault::unparsable;
    answer.detail = "a line before its answer is not the trace format";
    stray_ = false;
  }
  if (is_ray && count > max_entries_) {
    answer.fault = Fault::unparsable;
    answer.detail = "announces " + std::to_string(count) + " entries, more than --max-cells";
    skipping_extra_ = count;  // its entries belong to no ray
    return;
  }
  if (is_ray && count > 0) {
    open_ = true;
    expected_ = count;
    answer.entries.reserve(static_cast<std::size_t>(count));
  }
}

void AnswerStream::finish() {
  if (open_)
    close_open(Fault::unparsable, "stream ended after " + std::to_string(answers_.back().entries.size()) +
                                      " of " + std::to_string(expected_) + " entries");
}

}  // namespace celldda::gate
