#include "solvers/two_opt_planner.hpp"

#include <limits>

namespace mrta {

void TwoOptPlanner::solve_cycle(const CycleProblem& problem, std::uint64_t, std::vector<int>& cycle) {
  const int n = problem.size();
  search_.load(problem);
  double best = std::numeric_limits<double>::infinity();
  for (int start = 0; start <= nearest_starts; ++start) {
    if (start == 0)
      greedy_.build(problem, search_.neighbour_lists(), search_.neighbours_per_node(), start_);
    else
      nearest_neighbour_cycle(problem, (problem.anchor() + (start - 1) * n / nearest_starts) % n, start_,
                              visited_);
    search_.set_cycle(start_);
    search_.optimise();
    if (const double length = search_.length(); length < best) {
      best = length;
      cycle.assign(search_.cycle().begin(), search_.cycle().end());
    }
  }
  // The full 2-opt scan only once, on the winner: the guarantee matters for the result alone.
  search_.set_cycle(cycle);
  search_.polish();
  cycle.assign(search_.cycle().begin(), search_.cycle().end());
}

std::unique_ptr<Planner> make_two_opt_planner() { return std::make_unique<TwoOptPlanner>(); }

}  // namespace mrta
