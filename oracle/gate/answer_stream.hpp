// Reads a candidate's answers in the trace text format (contract section 5) line by line, as
// they stream, and matches them to the rays sent, in order. Nothing a candidate prints is
// trusted: every line is checked, and a bad one costs the ray it belongs to, not the stream.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "celldda/ray.hpp"

namespace celldda::gate {

/// What became of one ray sent to a candidate.
enum class Fault : std::uint8_t {
  none,        ///< answered, and the answer parses
  unparsable,  ///< its answer has a line that is not the format, a wrong entry count, a time
               ///< not in the ray's precision, or the ray was passed over (a later number came)
  missing,     ///< no answer: the stream ended first, or the candidate died or hung on it
};

/// One answer as read, before it is compared: times are kept as the doubles printed.
struct TextAnswer {
  Fault fault = Fault::missing;
  std::string detail;  ///< why it is unparsable or missing
  bool rejected = false;  ///< `error n <reason>`
  bool truncated = false;
  std::vector<Entry<double>> entries;
};

/// The matching of answer lines to `rays` rays numbered 0..rays-1. Rules: an answer must
/// carry the number of the next ray due; an answer numbered n past it marks the rays passed
/// over unparsable and answers ray n (the stream resynchronises on numbers); a number already
/// answered or beyond the rays sent is an extra answer. A line that is neither a header nor,
/// inside an answer, an entry makes that answer unparsable (a stray line between answers, the
/// next one); lines up to the next header are then skipped. More than `max_entries` entries
/// make the answer unparsable (the candidate was told the cap).
class AnswerStream {
 public:
  AnswerStream(std::uint64_t rays, std::uint64_t max_entries);

  /// One line, without its newline.
  void feed(const std::string& line);
  /// The end of the stream: an answer still open is unparsable.
  void finish();

  /// Answers read so far, one per ray up to the furthest ray reached (faults included).
  const std::vector<TextAnswer>& answers() const { return answers_; }
  /// Rays before this one are settled (answered, or passed over).
  std::uint64_t settled() const { return answers_.size() - (open_ ? 1 : 0); }
  /// Answers for no ray due.
  std::uint64_t extra() const { return extra_; }

 private:
  void header(const std::string& line);
  void close_open(Fault fault, const std::string& detail);

  std::uint64_t rays_;
  std::uint64_t max_entries_;
  std::vector<TextAnswer> answers_;
  bool open_ = false;              // the last answer still expects entries
  std::uint64_t expected_ = 0;     // entries the open answer announced
  bool stray_ = false;             // a stray line came since the last answer: blame the next
  bool skipping_ = false;          // after a bad line: skip to the next header
  std::uint64_t skipping_extra_ = 0;  // entries of an extra answer still to skip
  std::uint64_t extra_ = 0;
};

}  // namespace celldda::gate
