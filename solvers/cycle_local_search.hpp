// 2-opt and Or-opt local search on a cycle of a CycleProblem.
//
// The cycle is an array of local nodes plus each node's position in it. Moves
// are found from an active node through its nearest-neighbour list and
// applied at once (best move for that node); a node with no improving move
// turns inactive (its don't-look bit) until a move touches it again.
//   2-opt : replace edges (a,b), (c,d) by (a,c), (b,d); reverses the shorter side
//   Or-opt: move a segment of 1–3 nodes, either way round, between two
//           neighbouring nodes elsewhere; shifts the shorter stretch between
// polish() adds a full O(n²) 2-opt scan on dense problems, so its result is
// 2-opt-optimal over every pair of edges, not only over the neighbour lists.
// Sparse problems (CycleProblem::dense() false, thousands of nodes) skip that
// scan and take their neighbour lists from a KdTree, so a pass is near-linear.
// Costs are the problem's; a move counts only if it gains more than a
// tolerance relative to the largest cost, so rounding cannot make it cycle.
#pragma once

#include <span>
#include <vector>

#include "env/kd_tree.hpp"
#include "solvers/cycle_problem.hpp"

namespace mrta {

class LocalSearch {
 public:
  static constexpr int neighbour_count = 10;  // per node; 8–12 trade speed for quality

  // Binds the problem (kept by reference until the next load) and builds the
  // neighbour lists: O(n² + n k log n) dense, by cost; O(n log n + n k) sparse,
  // by planar distance of the coordinates.
  void load(const CycleProblem& problem);

  // Takes `cycle` (a permutation of 0..n) as the current tour. With
  // activate_all false every node starts inactive: activate() the few a kick touched.
  void set_cycle(std::span<const int> cycle, bool activate_all = true);
  void activate(int node);

  void optimise();  // improves from active nodes until none is left
  void polish();    // optimise() and (dense) full 2-opt scans until neither improves

  double length() const;  // current cycle, O(n)
  std::span<const int> neighbour_lists() const { return neighbours_; }  // n×k, nearest first
  int neighbours_per_node() const { return k_; }
  std::span<const int> cycle() const { return tour_; }

 private:
  int next(int node) const { return tour_[pos_[node] + 1 == n_ ? 0 : pos_[node] + 1]; }
  int prev(int node) const { return tour_[pos_[node] == 0 ? n_ - 1 : pos_[node] - 1]; }
  // Dense problems' costs are read from their array directly: a branch on
  // this member predicts perfectly, where the problem's own branch sits
  // behind a pointer the hot loops would reload.
  double cost(int i, int j) const {
    return costs_ ? costs_[static_cast<std::size_t>(i) * n_ + j] : (*problem_)(i, j);
  }
  std::span<const int> neighbours(int node) const {
    return {neighbours_.data() + static_cast<std::size_t>(node) * k_, static_cast<std::size_t>(k_)};
  }

  void load_sparse_neighbours(const CycleProblem& problem);
  bool improve_two_opt(int a);
  bool improve_or_opt(int a);
  bool full_two_opt_scan();
  void place(int position, int node) {
    tour_[position] = node;
    pos_[node] = position;
  }
  void reverse(int from, int to);  // positions, inclusive, walking forward
  void move_segment(int first, int length, int u, int v, bool reversed);

  const CycleProblem* problem_ = nullptr;
  const double* costs_ = nullptr;  // dense: the n×n costs; sparse: null
  int n_ = 0;
  int k_ = 0;                         // neighbours per node: min(neighbour_count, n-1)
  double eps_ = 0.0;                  // smallest gain that counts
  std::vector<int> neighbours_;       // n×k, nearest first
  std::vector<int> tour_, pos_;       // position -> node, node -> position
  std::vector<int> queue_;            // ring buffer of active nodes, capacity n
  std::vector<unsigned char> queued_;
  std::vector<KdTree::Neighbour> found_;  // scratch of load_sparse_neighbours
  int head_ = 0, queued_count_ = 0;
};

}  // namespace mrta
