// Test support: one tree view, many threads. Each query keeps its state on its own stack, so
// rays traced by four threads at once through one view give, bit for bit, what one thread
// gives; shared by the adapter tests.
#pragma once

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstddef>
#include <thread>
#include <vector>

#include "celldda/ray.hpp"
#include "celldda/tree/tree_queries.hpp"

namespace celldda::testing {

/// Traces `rays` (cell convention, tiles expanded) through `view` alone, then in four threads
/// at once, and expects identical lists: indices, levels and times with their signs. Expects
/// the rays to meet more active voxels than there are rays, so the comparison says something.
template <class View>
void expect_threads_agree(const View& view, const std::vector<Ray<double>>& rays) {
  using Lists = std::vector<std::vector<tree::ActiveEntry<double>>>;
  const auto trace_all = [&](Lists& lists) {
    lists.assign(rays.size(), {});
    for (std::size_t i = 0; i < rays.size(); ++i)
      tree::for_each_active(view, rays[i], Convention::cell, tree::Tiles::expanded,
                            [&](const tree::ActiveEntry<double>& e) {
                              lists[i].push_back(e);
                              return true;
                            });
  };
  const auto same_bits = [](double a, double b) { return a == b && std::signbit(a) == std::signbit(b); };
  Lists alone;
  trace_all(alone);
  std::size_t active = 0;
  for (const auto& list : alone) active += list.size();
  EXPECT_GT(active, rays.size());
  std::array<Lists, 4> together;
  std::vector<std::thread> threads;
  for (auto& lists : together) threads.emplace_back([&] { trace_all(lists); });
  for (auto& thread : threads) thread.join();
  for (const auto& lists : together)
    for (std::size_t i = 0; i < rays.size(); ++i) {
      ASSERT_EQ(lists[i].size(), alone[i].size()) << "ray " << i;
      for (std::size_t j = 0; j < lists[i].size(); ++j)
        ASSERT_TRUE(lists[i][j].ijk == alone[i][j].ijk && lists[i][j].level == alone[i][j].level &&
                    same_bits(lists[i][j].t_enter, alone[i][j].t_enter) &&
                    same_bits(lists[i][j].t_exit, alone[i][j].t_exit))
            << "ray " << i << " entry " << j;
    }
}

}  // namespace celldda::testing
