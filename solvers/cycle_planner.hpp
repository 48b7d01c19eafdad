// The shared frame of every registered planner: reduce the call to a
// CycleProblem, solve tiny problems exactly, hand the rest to the algorithm,
// read the cycle back as a tour and measure it with tour_length.
#pragma once

#include <algorithm>
#include <cstdint>
#include <memory>
#include <vector>

#include "solvers/cycle_held_karp.hpp"
#include "solvers/cycle_problem.hpp"
#include "solvers/planner.hpp"

namespace mrta {

class CyclePlanner : public Planner {
 public:
  using Planner::plan;
  void plan(const DistanceMatrix& dist, std::span<const int> stops, TourEnds ends, std::uint64_t seed,
            Tour& out) final;

 protected:
  // Calls with at most `exact_stops` stops, or at most `exact_nodes` local nodes
  // (stops plus an origin and an open end's dummy), go to Held–Karp instead of
  // solve_cycle. Every such call can then run without allocating.
  explicit CyclePlanner(int exact_stops, int exact_nodes = 0)
      : exact_stops_(exact_stops), exact_nodes_(exact_nodes) {
    held_karp_.reserve(std::max(exact_stops + 2, exact_nodes));
  }

  // Writes a cycle over `problem` (a permutation of 0..n) into `cycle`;
  // called only for problems Held–Karp does not take.
  virtual void solve_cycle(const CycleProblem& problem, std::uint64_t seed, std::vector<int>& cycle) = 0;

 private:
  int exact_stops_;
  int exact_nodes_;
  CycleProblem problem_;
  HeldKarp held_karp_;
  std::vector<int> cycle_;
};

// One factory per planner file; planner.cpp registers them by name.
std::unique_ptr<Planner> make_exact_planner();
std::unique_ptr<Planner> make_nearest_planner();
std::unique_ptr<Planner> make_two_opt_planner();
std::unique_ptr<Planner> make_ils_planner(const PlannerOptions& options);

}  // namespace mrta
