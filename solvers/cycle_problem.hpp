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
//
// Dense problems, up to dense_nodes local nodes or over given distances (grid
// ones), hold the n×n local costs. Larger problems over distances from
// coordinates are sparse: a cost is read from the DistanceMatrix when asked
// (O(n) memory), and the planners find neighbours by the local coordinates
// (a KdTree) instead of scanning every pair.
#pragma once

#include <span>
#include <vector>

#include "solvers/planner.hpp"

namespace mrta {

class CycleProblem {
 public:
  // Up to here the n×n local costs are held: 2048² doubles are 32 MiB, and
  // planning a tour that size densely (neighbour scans, nearest-neighbour
  // starts, full 2-opt scans, all O(n²)) still takes well under a second.
  static constexpr int dense_nodes = 2048;

  // Rebuilds the local problem in place, reusing storage: O(m²) dense,
  // O(m) sparse; `dist` must outlive the problem's use when sparse.
  // Throws mrta::Error if a stop or the origin is not a node of `dist`,
  // a stop repeats, or a stop equals the origin.
  void build(const DistanceMatrix& dist, std::span<const int> stops, TourEnds ends);

  int size() const { return n_; }                 // local nodes n
  int stop_count() const { return m_; }           // stops m
  bool dense() const { return dense_; }
  double operator()(int i, int j) const {
    return dense_ ? cost_[static_cast<std::size_t>(i) * n_ + j] : computed(i, j);
  }
  const double* row(int i) const { return cost_.data() + static_cast<std::size_t>(i) * n_; }  // dense only
  // Largest entry, M included (sparse: an upper bound on it); scales tolerances.
  double max_cost() const { return max_cost_; }

  int origin() const { return origin_; }  // local index of the origin, or -1
  int dummy() const { return dummy_; }    // local index of the dummy, or -1
  // Sparse only: the coordinates of the local nodes with a place in the
  // distances (all but the dummy, which is last), one row each.
  const Points& coordinates() const { return coordinates_; }

  // Where a construction should start: the dummy when there is one (so a
  // nearest-neighbour walk leaves it for the origin first), else local node 0.
  int anchor() const { return dummy_ >= 0 ? dummy_ : 0; }

  // Reads a local cycle (a permutation of 0..n) back as the visiting order of
  // the original stops: starts after the origin (or the dummy), walks away from
  // the dummy, and never lists the origin or the dummy. `stops` is resized to m.
  void read_tour(std::span<const int> cycle, std::vector<int>& stops) const;

 private:
  double computed(int i, int j) const;  // sparse; out of line, so operator() inlines into dense hot loops

  bool dense_ = true;
  const DistanceMatrix* dist_ = nullptr;  // sparse: where the costs come from
  double big_ = 0.0;                      // sparse: the dummy's M
  Points coordinates_;                    // sparse: local real nodes' coordinates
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
