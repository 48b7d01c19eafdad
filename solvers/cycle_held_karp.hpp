// Held–Karp dynamic programme: an optimal cycle over a CycleProblem.
// O(2^n · n²) time and O(2^n · n) memory, so meant for n <= 14 local nodes
// (12 stops plus an origin and a dummy: about 1.4 M relaxations, ~1 MB).
#pragma once

#include <cstdint>
#include <vector>

#include "solvers/cycle_problem.hpp"

namespace mrta {

class HeldKarp {
 public:
  static constexpr int max_nodes = 14;

  // Writes an optimal cycle (a permutation of 0..n, starting at 0) into `cycle`.
  // Requires problem.size() <= max_nodes. Ties go to the lowest index, so the
  // result is deterministic. Reuses its tables: no allocation once warmed up.
  void solve(const CycleProblem& problem, std::vector<int>& cycle);

  // Sizes the tables for problems of up to `nodes` local nodes now, so solve() never allocates.
  void reserve(int nodes);

 private:
  std::vector<double> best_;        // [subset of nodes 1..n-1][last node]: cheapest path from 0
  std::vector<std::int8_t> prev_;   // the node before `last` on that path
};

}  // namespace mrta
