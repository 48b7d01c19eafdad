// A 2-d tree over a point set: the k nearest points to a query in
// O(log n + k) expected time, for the planners' neighbour lists at large N
// (solvers/cycle_local_search.hpp) where the n² scan of all pairs is too slow.
//
// Nearness is squared planar distance, squared_distance() below, and ties go
// to the lower index, so a query returns exactly what a brute-force sort of
// all points by (squared distance, index) would: duplicates and collinear
// points included (tests/env/test_kd_tree.cpp).
#pragma once

#include <cmath>
#include <span>
#include <vector>

#include "env/instance.hpp"

namespace mrta {

// One fused multiply-add, spelled out: left to the compiler, dx² + dy² may
// be contracted one way in one place and another way elsewhere, and a tie
// (or the pruning bound) would then differ in the last bit.
inline double squared_distance(double xi, double yi, double xj, double yj) {
  const double dx = xi - xj, dy = yi - yj;
  return std::fma(dx, dx, dy * dy);
}

class KdTree {
 public:
  struct Neighbour {
    double squared_distance;
    int index;  // row of the points the tree was built on
  };

  KdTree() = default;
  // points: n×2, copied. O(n log n).
  explicit KdTree(const Points& points);

  int size() const { return static_cast<int>(x_.size()); }

  // The min(k, n - left out) points nearest to (x, y), nearest first, ties to
  // the lower index, leaving out point `exclude` (-1: none) and removed ones.
  // Writes `out`, reusing its storage; k >= 0.
  void nearest(double x, double y, int k, int exclude, std::vector<Neighbour>& out) const;
  // The k nearest to point i of the set, itself left out.
  void nearest(int i, int k, std::vector<Neighbour>& out) const { nearest(x_[i], y_[i], k, i, out); }

  // Leaves point i out of later queries (a nearest-neighbour walk's visited
  // points): O(log n). Removing a removed point does nothing.
  void remove(int i);

 private:
  struct Node {
    double min_x, min_y, max_x, max_y;  // bounding box of the node's points
    int begin, end;                     // its points: order_[begin, end)
    int low_index;                      // the lowest point index below it, for ties at the pruning bound
    int alive;                          // its points not removed
    int parent = -1;
    int left = -1, right = -1;          // children, or -1 for a leaf
  };
  static constexpr int leaf_size = 8;

  int build(int begin, int end);
  void search(int node, double x, double y, int k, int exclude, std::vector<Neighbour>& best) const;

  std::vector<double> x_, y_;
  std::vector<int> order_;  // point indices, grouped by node
  std::vector<Node> nodes_;
  std::vector<int> leaf_of_;                // per point: its leaf
  std::vector<unsigned char> removed_;      // per point
};

}  // namespace mrta
