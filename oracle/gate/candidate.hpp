// A candidate the gate checks against the oracle: one of celldda's modes, a peer (OpenVDB's or
// NanoVDB's traversal, linked in), or an outside program speaking the trace text format
// (`--candidate NAME='COMMAND'`), run in batches of rays that share a grid and a precision.
#pragma once

#include <atomic>
#include <cstdint>
#include <mutex>
#include <string>
#include <vector>

#include "answer_stream.hpp"
#include "celldda/trace.hpp"
#include "celldda/trace_text.hpp"
#include "comparison.hpp"
#ifdef CELLDDA_HAVE_PEERS
#include "celldda_peers/peers.hpp"
#endif

namespace celldda::gate {

/// What kind of traversal a candidate is.
enum class CandidateKind : std::uint8_t { mode, peer, outside };

/// How an outside candidate is run.
struct OutsideSettings {
  double timeout_seconds = 60;  ///< per batch: a candidate silent that long is killed
  std::uint64_t restarts = 20;  ///< starts after a crash or a hang, over the whole run
  std::string stderr_path = "/dev/null";  ///< where its standard error goes (appended)
};

/// One candidate of the gate.
struct Candidate {
  std::string name;  ///< in the tables: exact, seed, fast, openvdb-dda, ..., or the user's
  CandidateKind kind = CandidateKind::mode;
  Mode mode = Mode::exact;  ///< kind mode
#ifdef CELLDDA_HAVE_PEERS
  peers::Peer peer = peers::Peer::openvdb_dda;  ///< kind peer
#endif
  std::string command;  ///< kind outside: the template ({convention} {precision} {level} {max_cells})
  OutsideSettings outside;

  /// The command line for one grid and precision, every template field replaced.
  std::string command_for(Grid grid, text::Precision precision, std::uint64_t max_cells) const;
  /// A command line that prints this candidate's answer to the ray line on standard input.
  std::string reproduce_command(Grid grid, text::Precision precision, std::uint64_t max_cells) const;
};

/// One ray's answer from a candidate, ready to compare.
template <class T>
struct CandidateAnswer {
  LibraryAnswer<T> answer;
  Fault fault = Fault::none;
  std::string detail;  ///< why the answer is unparsable or missing
  /// A rejection in the text format: its reason is the candidate's own wording, so any
  /// rejection matches the oracle's (match_rejection).
  bool text_rejection = false;
};

/// Gives a text rejection the oracle's reason when the oracle rejects the ray too.
template <class T>
void match_rejection(CandidateAnswer<T>& answer, RayError oracle_error) {
  if (answer.text_rejection && oracle_error != RayError::none) answer.answer.result.error = oracle_error;
}

/// What happened to an outside candidate's processes over a batch.
struct BatchEvents {
  std::uint64_t crashes = 0;  ///< exited with a status above 1 or killed by a signal
  std::uint64_t hangs = 0;    ///< killed at the timeout
  std::uint64_t extra = 0;    ///< answers for no ray due
  std::string last;           ///< what the last crash or hang was, for the report
};

/// A run-wide allowance of restarts for one outside candidate, shared by the threads.
class RestartBudget {
 public:
  explicit RestartBudget(std::uint64_t restarts) : left_(restarts) {}
  /// Takes one restart; false once none is left (the candidate is then given up).
  bool take();
  bool exhausted() const { return exhausted_.load(); }

 private:
  std::mutex mutex_;
  std::uint64_t left_;
  std::atomic<bool> exhausted_{false};
};

/// The answers of `candidate` to `rays` (values in precision T), all at `grid`, in order.
/// An outside candidate gets them as one batch through a pipe; when it dies or hangs it is
/// started again from the first unanswered ray, first on that ray alone (so the ray it fails
/// on is the one marked missing, even if it buffered its output), then on the rest.
template <class T>
std::vector<CandidateAnswer<T>> answer_batch(const Candidate& candidate, Grid grid,
                                             const std::vector<std::array<double, 8>>& rays, std::uint64_t max_cells,
                                             RestartBudget& budget, BatchEvents& events);

/// A ray as a line of the trace input format, each value in %a (exact in either precision).
std::string ray_line(const std::array<double, 8>& values);

}  // namespace celldda::gate
