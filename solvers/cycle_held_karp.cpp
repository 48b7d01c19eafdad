#include "solvers/cycle_held_karp.hpp"

#include <cassert>
#include <limits>

namespace mrta {

void HeldKarp::reserve(int nodes) {
  assert(nodes <= max_nodes);
  if (nodes <= 3) return;  // solved without tables
  const std::size_t entries = (std::size_t{1} << (nodes - 1)) * static_cast<std::size_t>(nodes - 1);
  best_.reserve(entries);
  prev_.reserve(entries);
}

void HeldKarp::solve(const CycleProblem& problem, std::vector<int>& cycle) {
  const int n = problem.size();
  assert(n <= max_nodes);
  assert(problem.dense());  // max_nodes is far below CycleProblem::dense_nodes
  const double* costs = problem.row(0);  // the n×n local costs, read directly in the hot loop
  cycle.clear();
  if (n == 0) return;
  cycle.push_back(0);
  if (n <= 3) {  // every cycle over three nodes or fewer is the same cycle
    for (int i = 1; i < n; ++i) cycle.push_back(i);
    return;
  }
  // Node 0 is fixed as the start; bit j of a subset stands for node j + 1.
  const int k = n - 1;
  const std::size_t subsets = std::size_t{1} << k;
  constexpr double inf = std::numeric_limits<double>::infinity();
  best_.assign(subsets * k, inf);
  prev_.resize(subsets * k);
  for (int j = 0; j < k; ++j) best_[(std::size_t{1} << j) * k + j] = problem(0, j + 1);
  for (std::size_t set = 1; set < subsets; ++set)
    for (int j = 0; j < k; ++j) {
      if (!(set >> j & 1)) continue;
      const double here = best_[set * k + j];
      if (here == inf) continue;
      for (int next = 0; next < k; ++next) {
        if (set >> next & 1) continue;
        const std::size_t to = (set | std::size_t{1} << next) * k + next;
        const double via = here + costs[static_cast<std::size_t>(j + 1) * n + next + 1];
        if (via < best_[to]) {
          best_[to] = via;
          prev_[to] = static_cast<std::int8_t>(j);
        }
      }
    }
  const std::size_t full = subsets - 1;
  int last = 0;
  double best_cycle = inf;
  for (int j = 0; j < k; ++j) {
    const double total = best_[full * k + j] + problem(j + 1, 0);
    if (total < best_cycle) {
      best_cycle = total;
      last = j;
    }
  }
  // Walk the predecessors back from the last node, then reverse into visiting order.
  cycle.resize(static_cast<std::size_t>(n));
  std::size_t set = full;
  for (int pos = n - 1; pos >= 1; --pos) {
    cycle[pos] = last + 1;
    if (pos == 1) break;  // a one-node subset has no predecessor but 0
    const int before = prev_[set * k + last];
    set &= ~(std::size_t{1} << last);
    last = before;
  }
}

}  // namespace mrta
