// Every TourEnds mode reduced to one shape: a symmetric cycle over a small
// local cost matrix, so each planner algorithm only ever solves cycles.
//
// Local nodes, n of them, in this order:
//   [origin]  stops[0..m)  [dummy]
//   closed, no origin : m nodes, the cycle over the stops itself
//   closed, origin    : m+1 nodes, the cycle through the origin
//   open, no origin   : m+1 nodes; the dummy is at a constant M from every
//                       stop, so a cycle through it costs 2M + a Hamiltonian
//                       path with free ends
//   open, origin      : m+2 nodes; the dummy is at 0 from the origin and at M
//                       from every stop; M exceeds any path length, so an
//                       optimal cycle uses the edge dummy-origin and costs
//                       M + the path from the origin
// A constant M rather than 0 keeps the dummy out of every neighbour list and
// makes greedy constructions reach it last, when it joins the path's two ends.
// Costs are in the distance units of the matrix.
#pragma once

#include <span>
#include <vector>

#include "solvers/planner.hpp"

namespace mrta {

class CycleProblem {
 public:
  // Rebuilds the local problem in place, reusing storage. O(m²).
  // Throws mrta::Error if a stop or the origin is not a node of `dist`,
  // a stop repeats, or a stop equals the origin.
  void build(const DistanceMatrix& dist, std::span<const int> stops, TourEnds ends);

  int size() const { return n_; }                 // local nodes n
  int stop_count() const { return m_; }           // stops m
  double operator()(int i, int j) const { return cost_[static_cast<std::size_t>(i) * n_ + j]; }
  const double* row(int i) const { return cost_.data() + static_cast<std::size_t>(i) * n_; }
  double max_cost() const { return max_cost_; }  // largest entry, M included; scales tolerances

  // Where a construction should start: the dummy when there is one (so a
  // nearest-neighbour walk leaves it for the origin first), else local node 0.
  int anchor() const { return dummy_ >= 0 ? dummy_ : 0; }

  // Reads a local cycle (a permutation of 0..n) back as the visiting order of
  // the original stops: starts after the origin (or the dummy), walks away from
  // the dummy, and never lists the origin or the dummy. `stops` is resized to m.
  void read_tour(std::span<const int> cycle, std::vector<int>& stops) const;

 private:
  int n_ = 0;
  int m_ = 0;
  int origin_ = -1;  // local index of the origin, or -1
  int dummy_ = -1;   // local index of the dummy, or -1
  double max_cost_ = 0.0;
  std::vector<double> cost_;         // n×n, row-major
  std::vector<int> global_;          // local node -> node of the distance matrix (-1 for the dummy)
  std::vector<unsigned char> seen_;  // per matrix node, for the repeat check; all zero between calls
};

}  // namespace mrta
