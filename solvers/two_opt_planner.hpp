// "two-opt", the default planner: 2-opt + Or-opt local search (LocalSearch)
// from a few deterministic starts, keeping the shortest local optimum.
// Starts: the greedy-edge tour, then nearest-neighbour tours from the anchor
// and from two more nodes spread evenly over the local indices. One start is
// hostage to its luck: over 50 seeded uniform cases each, greedy alone ends
// 3.0 % (n = 50) and 3.2 % (n = 100) above a long ILS run on average, 13 % and
// 7 % at worst; the four starts end 1.2 % and 2.3 % above on average, 3.7 %
// and 6.0 % at worst, for about 3× the time (~0.1–0.2 ms at n = 100).
// Deterministic: `seed` is unused.
#pragma once

#include "solvers/cycle_construct.hpp"
#include "solvers/cycle_local_search.hpp"
#include "solvers/cycle_planner.hpp"

namespace mrta {

class TwoOptPlanner : public CyclePlanner {
 public:
  static constexpr int nearest_starts = 3;  // besides the greedy start

  TwoOptPlanner() : CyclePlanner(3) {}
  std::string_view name() const override { return "two-opt"; }

 protected:
  void solve_cycle(const CycleProblem& problem, std::uint64_t seed, std::vector<int>& cycle) override;

  // The search, left holding the returned cycle, for subclasses to continue from.
  LocalSearch& search() { return search_; }

 private:
  LocalSearch search_;
  GreedyEdge greedy_;
  std::vector<int> start_;
  std::vector<unsigned char> visited_;
};

}  // namespace mrta
