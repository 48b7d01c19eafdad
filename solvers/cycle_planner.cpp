#include "solvers/cycle_planner.hpp"

namespace mrta {

void CyclePlanner::plan(const DistanceMatrix& dist, std::span<const int> stops, TourEnds ends,
                        std::uint64_t seed, Tour& out) {
  problem_.build(dist, stops, ends);
  if (static_cast<int>(stops.size()) <= exact_stops_ || problem_.size() <= exact_nodes_)
    held_karp_.solve(problem_, cycle_);
  else
    solve_cycle(problem_, seed, cycle_);
  problem_.read_tour(cycle_, out.stops);
  // Measured on the original matrix: the local costs hold the dummy's offsets.
  out.length = tour_length(dist, out.stops, ends);
}

}  // namespace mrta
