// One library answer against the oracle's: what the gate's tables count.
#pragma once

#include <cstdint>
#include <vector>

#include "answer_stream.hpp"
#include "celldda/trace.hpp"
#include "celldda_oracle/oracle.hpp"

namespace celldda::gate {

/// The oracle's answer with its times rounded to the ray's precision, computed once per ray
/// and compared with every mode.
template <class T>
struct RoundedAnswer {
  RayError error = RayError::none;
  bool truncated = false;
  std::vector<Entry<T>> entries;
  std::vector<bool> zero_length;  ///< rounded t_enter == t_exit, per entry: the test a
                                  ///< library answer, which has only rounded times, can take
};

template <class T>
RoundedAnswer<T> round_answer(const oracle::Answer& answer);

/// A library answer and its path counts.
template <class T>
struct LibraryAnswer {
  TraceResult result;
  std::vector<Entry<T>> entries;
};

/// How a library answer relates to the oracle's.
struct Comparison {
  bool rejected = false;             ///< the oracle rejected the ray
  bool rejection_differs = false;    ///< the library's RayError is not the oracle's
  bool identical = false;            ///< same list, same times, same cut (or the same
                                     ///< rejection): what exact mode owes
  bool identical_cells = false;      ///< same indices in the same order, times aside
  bool identical_ignoring_zero_length = false;  ///< same indices once zero-length entries go
  bool missing_cell = false;         ///< an oracle index the library never lists
  bool spurious_cell = false;        ///< a library index the oracle never lists
  bool times_compared = false;       ///< the positive-length lists match, so times align
  std::uint64_t worst_ulps = 0;      ///< largest time error there, in ulps of T
  std::size_t first_difference = 0;  ///< entry index of the first difference
  Fault fault = Fault::none;         ///< an outside candidate's answer was unparsable or missing
};

/// The comparison of an answer that could not be read: nothing about it is identical.
Comparison faulted(Fault fault);

template <class T>
Comparison compare(const LibraryAnswer<T>& library, const RoundedAnswer<T>& oracle);

/// Distance in ulps of T between two finite values (counting representable values between).
template <class T>
std::uint64_t ulp_distance(T a, T b);

}  // namespace celldda::gate
