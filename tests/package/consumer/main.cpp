// Traces the contract's zero-length example through the installed headers; exits 0 when the
// answer is the contract's.
#include <celldda/celldda.hpp>

#include <cstdio>
#include <vector>

int main() {
  const celldda::Ray<double> ray{{0.5, 0.5, 0.5}, {1, -1, 0}, 0, 1};
  std::vector<celldda::Entry<double>> list;
  const auto result = celldda::trace(ray, {celldda::Convention::node, 0}, celldda::Mode::exact, 16,
                                     [&](const celldda::Entry<double>& e) { list.push_back(e); });
  const bool ok = result.error == celldda::RayError::none && list.size() == 3 &&
                  list[1].ijk == celldda::Index3{1, 0, 0} && list[1].t_enter == 0.5 &&
                  list[1].t_exit == 0.5;
  std::printf("%s: %zu entries\n", ok ? "ok" : "wrong", list.size());
  return ok ? 0 : 1;
}
