// look_ahead.hpp: every cell the walk reports is visited once, in order, two cells late; a
// visit that stops the walk stops it at the same cell as without the look-ahead; a cursor's
// prefetch hooks hear of each cell first as a cell, then (one cell later) for its contents,
// both before its visit; a cursor without hooks works the same; and a walk looks ahead only for
// a cursor with hooks that does not decline it.
#include <gtest/gtest.h>

#include <algorithm>
#include <string>
#include <vector>

#include "celldda/points/look_ahead.hpp"

namespace celldda::points {
namespace {

Index3 cell_of(int n) { return {n, -n, 2 * n}; }

// Records every hook and visit as text, in the order they happen.
struct RecordingCursor {
  std::vector<std::string>* events;
  void prefetch_cell(const Index3& cell) { events->push_back("cell " + std::to_string(cell[0])); }
  void prefetch_contents(const Index3& cell) { events->push_back("contents " + std::to_string(cell[0])); }
};

struct PlainCursor {};

TEST(LookAhead, VisitsEveryCellInOrderAfterItsPrefetches) {
  for (int cells = 0; cells <= 5; ++cells) {
    std::vector<std::string> events;
    RecordingCursor cursor{&events};
    const auto visit = [&](const Index3& cell, double t) {
      EXPECT_EQ(cell, cell_of(static_cast<int>(t)));
      events.push_back("visit " + std::to_string(cell[0]));
      return true;
    };
    LookAhead<RecordingCursor, decltype(visit)> ahead(cursor, visit);
    for (int n = 0; n < cells; ++n) ASSERT_TRUE(ahead.push(cell_of(n), n));
    ASSERT_TRUE(ahead.finish());
    std::vector<std::string> expected;
    for (int n = 0; n < cells; ++n) {
      expected.push_back("cell " + std::to_string(n));
      if (n >= 1) expected.push_back("contents " + std::to_string(n - 1));
      if (n >= 2) expected.push_back("visit " + std::to_string(n - 2));
    }
    for (int n = std::max(0, cells - 2); n < cells; ++n) expected.push_back("visit " + std::to_string(n));
    EXPECT_EQ(events, expected) << cells << " cells";
  }
}

TEST(LookAhead, AVisitThatStopsEndsTheWalkAtThatCell) {
  for (int stop_at = 0; stop_at < 6; ++stop_at) {
    std::vector<int> visited;
    PlainCursor cursor;
    const auto visit = [&](const Index3& cell, double) {
      visited.push_back(cell[0]);
      return cell[0] != stop_at;
    };
    LookAhead<PlainCursor, decltype(visit)> ahead(cursor, visit);
    bool stopped = false;
    for (int n = 0; n < 6 && !stopped; ++n) stopped = !ahead.push(cell_of(n), n);
    if (!stopped) stopped = !ahead.finish();
    EXPECT_TRUE(stopped) << "stop at " << stop_at;
    std::vector<int> expected;
    for (int n = 0; n <= stop_at; ++n) expected.push_back(n);
    EXPECT_EQ(visited, expected) << "stop at " << stop_at;
  }
}

struct DecidingCursor {
  bool wanted;
  void prefetch_cell(const Index3&) {}
  bool looks_ahead() const { return wanted; }
};

TEST(LookAhead, IsWantedForACursorWithHooksThatDoesNotDeclineIt) {
  std::vector<std::string> events;
  EXPECT_TRUE(look_ahead_wanted(RecordingCursor{&events}));
  EXPECT_FALSE(look_ahead_wanted(PlainCursor{}));  // the delay alone would gain nothing
  EXPECT_TRUE(look_ahead_wanted(DecidingCursor{true}));
  EXPECT_FALSE(look_ahead_wanted(DecidingCursor{false}));
}

}  // namespace
}  // namespace celldda::points
