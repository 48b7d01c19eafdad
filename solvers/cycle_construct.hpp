// Tour constructions on a CycleProblem. Each writes a cycle (a permutation of
// 0..n) into `cycle`, reusing the caller's scratch; deterministic (ties go to
// the lowest index).
#pragma once

#include <span>
#include <vector>

#include "env/kd_tree.hpp"
#include "solvers/cycle_problem.hpp"

namespace mrta {

// From `start`, always on to the cheapest unvisited node: O(n²) dense; on
// sparse problems the nearest by planar distance (a KdTree with the visited
// points removed), O(n log n) typically.
void nearest_neighbour_cycle(const CycleProblem& problem, int start, std::vector<int>& cycle,
                             std::vector<unsigned char>& visited);

// Greedy edge matching: take edges cheapest first whenever both ends have
// degree < 2 and no subtour closes, until the edges form one cycle. Typically
// 15–20 % above optimal against nearest neighbour's 25 %, and a better start
// for local search. Candidates are each node's `neighbours` (n×k, nearest
// first) and then every pair of fragment ends: O(nk log nk + f² log f) for f
// fragments. On sparse problems the ends are first joined by rounds over
// their nearest other ends (a KdTree), cheapest first, until few are left:
// O(nk log nk + f log f) per round, each round joining many fragments.
class GreedyEdge {
 public:
  void build(const CycleProblem& problem, std::span<const int> neighbours, int k, std::vector<int>& cycle);

 private:
  struct Edge {
    double cost;
    int i, j;
  };
  static constexpr int join_neighbours = 8;  // ends a sparse round pairs each end with
  static constexpr int all_pairs_ends = 64;  // at most this many ends left: every pair

  void take_cheapest(std::vector<Edge>& edges);
  void join_nearby_ends(const CycleProblem& problem);
  int find(int node);

  std::vector<Edge> edges_;
  std::vector<int> degree_, parent_, link_;  // link_: two slots per node, -1 = free
  std::vector<int> ends_;
  std::vector<KdTree::Neighbour> found_;
  int taken_ = 0;
};

}  // namespace mrta
