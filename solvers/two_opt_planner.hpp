// "two-opt", the default planner: 2-opt + Or-opt local search (LocalSearch)
// from a few deterministic starts, keeping the shortest local optimum.
// Starts: the greedy-edge tour, then nearest-neighbour tours from the anchor
// and from two more nodes spread evenly over the local indices. One start is
// hostage to its luck: over 50 seeded uniform cases each, greedy alone ends
// 3.0 % (n = 50) and 3.2 % (n = 100) above a long ILS run on average, 13 % and
// 7 % at worst; the four starts end 1.2 % and 2.3 % above on average, 3.7 %
// and 6.0 % at worst, for about 3× the time (~0.1–0.2 ms at n = 100).
// Sparse problems (over CycleProblem::dense_nodes local nodes, distances from
// coordinates) start from greedy alone, with KdTree neighbour lists and no
// full 2-opt scan: near-linear per pass, ~5 % above optimal (docs/benchmarks.md).
//
// Small problems, where a local optimum depends most on the start and so on
// the order the stops come in:
//   - up to exact_nodes local nodes, Held–Karp: optimal, and faster than the
//     four starts at that size;
//   - tours from an origin, or open ones, up to small_nodes local nodes (the
//     shared-depot and dock routes of a fleet): then kicks_per_node · n
//     double-bridge kicks from a fixed seed, as in "ils". Over 60 uniform
//     cases × 10 stop orders of 8, 10 and 12 stops from a depot, open or
//     closed, the worst tour went from 1.9–8.4 % above the optimum to 0.0 %
//     (tests/solvers/test_planners.cpp).
// Free closed tours (training's) get no kicks, so the environment's hot path
// keeps its speed. Deterministic: `seed` is unused.
#pragma once

#include <array>
#include <span>

#include "env/rng.hpp"
#include "solvers/cycle_construct.hpp"
#include "solvers/cycle_local_search.hpp"
#include "solvers/cycle_planner.hpp"

namespace mrta {

class TwoOptPlanner : public CyclePlanner {
 public:
  static constexpr int nearest_starts = 3;   // besides the greedy start
  static constexpr int exact_nodes = 8;      // Held–Karp up to here
  static constexpr int small_nodes = 16;     // origin or open problems up to here get kicks
  static constexpr int kicks_per_node = 2;

  TwoOptPlanner() : CyclePlanner(3, exact_nodes) {}
  std::string_view name() const override { return "two-opt"; }

 protected:
  void solve_cycle(const CycleProblem& problem, std::uint64_t seed, std::vector<int>& cycle) override;
  bool ignores_seed() const override { return true; }  // its kicks use a fixed seed

  // Iterated local search from `best` (the search's current cycle, a local
  // optimum): a double-bridge kick of the best cycle, 2-opt + Or-opt from the
  // kick's eight ends, kept if no longer; `kicks` times, stopped early after
  // `seconds` if that is > 0 (kicks = 0: until then). Leaves `best` and the
  // search on the best cycle found, polished.
  void iterate_kicks(std::vector<int>& best, Pcg64& rng, int kicks, double seconds);

 private:
  void kick(std::span<const int> from, Pcg64& rng, std::vector<int>& to, std::array<int, 8>& ends);

  LocalSearch search_;
  GreedyEdge greedy_;
  Pcg64 kick_rng_;
  std::vector<int> start_, kicked_;
  std::vector<unsigned char> visited_;
};

// Spreads a 64-bit seed over a Pcg64 state (SplitMix64) without SeedSequence's heap use.
void seed_without_allocation(Pcg64& rng, std::uint64_t seed);

}  // namespace mrta
