// One run of an outside candidate: `/bin/sh -c COMMAND` in its own process group, ray lines
// written to its standard input through a pipe while its answers are read from its standard
// output as they stream, under a deadline. Whatever it does (dies, hangs, floods, closes its
// input early), the run ends by the deadline, the process is reaped and every descriptor is
// closed.
#pragma once

#include <string>
#include <vector>

#include "answer_stream.hpp"

namespace celldda::gate {

/// How a run ended.
struct ProcessEnd {
  bool timed_out = false;  ///< killed at the deadline (with its process group)
  int exit_status = -1;    ///< when it exited: its status
  int signal = 0;          ///< when a signal killed it (not the gate's at the deadline)
  /// Exit status 0 or 1 (the trace format's statuses for "all whole" and "some rejected").
  bool normal() const { return !timed_out && signal == 0 && (exit_status == 0 || exit_status == 1); }
  /// "exit status 3", "signal 11 (SIGSEGV)", "no answer within 5 s (killed)".
  std::string describe(double timeout_seconds) const;
};

/// Runs `command` on `lines` (one ray each, without newlines), feeding every complete output
/// line to `answers`, and closing its standard input after the last. The candidate's standard
/// error is appended to `stderr_path` ("/dev/null" to drop it). SIGPIPE must be ignored by the
/// caller (the gate ignores it at start); the candidate gets the default disposition back.
ProcessEnd run_candidate_process(const std::string& command, const std::vector<std::string>& lines,
                                 double timeout_seconds, const std::string& stderr_path, AnswerStream& answers);

}  // namespace celldda::gate
