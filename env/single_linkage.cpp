#include "env/single_linkage.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <string>

#include "env/error.hpp"

namespace mrta {

namespace {

struct TreeEdge {
  double length;
  Eigen::Index parent, child;  // child joined the tree through parent
};

// Prim's algorithm: n − 1 edges of a minimum spanning tree.
std::vector<TreeEdge> spanning_tree(const Eigen::MatrixXd& points) {
  const Eigen::Index n = points.rows();
  std::vector<TreeEdge> edges;
  if (n < 2) return edges;
  edges.reserve(static_cast<std::size_t>(n - 1));
  std::vector<bool> joined(static_cast<std::size_t>(n), false);
  Eigen::VectorXd reach = Eigen::VectorXd::Constant(n, std::numeric_limits<double>::infinity());
  std::vector<Eigen::Index> via(static_cast<std::size_t>(n), 0);
  Eigen::Index last = 0;
  joined[0] = true;
  for (Eigen::Index step = 1; step < n; ++step) {
    Eigen::Index next = -1;
    for (Eigen::Index i = 0; i < n; ++i) {
      if (joined[static_cast<std::size_t>(i)]) continue;
      const double d = (points.row(i) - points.row(last)).squaredNorm();
      if (d < reach(i)) {
        reach(i) = d;
        via[static_cast<std::size_t>(i)] = last;
      }
      if (next < 0 || reach(i) < reach(next)) next = i;
    }
    joined[static_cast<std::size_t>(next)] = true;
    edges.push_back({std::sqrt(reach(next)), via[static_cast<std::size_t>(next)], next});
    last = next;
  }
  return edges;
}

// Union-find root of i, halving the path on the way.
Eigen::Index root(std::vector<Eigen::Index>& up, Eigen::Index i) {
  auto parent = [&](Eigen::Index j) -> Eigen::Index& { return up[static_cast<std::size_t>(j)]; };
  while (parent(i) != i) {
    parent(i) = parent(parent(i));
    i = parent(i);
  }
  return i;
}

}  // namespace

std::vector<int> single_linkage(const Eigen::MatrixXd& points, int k) {
  if (k < 1) throw Error("single linkage: " + std::to_string(k) + " parts; need at least 1");
  const Eigen::Index n = points.rows();
  std::vector<TreeEdge> edges = spanning_tree(points);
  // Keep the n − k shortest edges; the k − 1 longest (ties: the later child) are cut.
  std::stable_sort(edges.begin(), edges.end(), [](const TreeEdge& a, const TreeEdge& b) {
    return a.length < b.length || (a.length == b.length && a.child < b.child);
  });
  const std::size_t kept = n > k ? static_cast<std::size_t>(n - k) : 0;
  std::vector<Eigen::Index> up(static_cast<std::size_t>(n));
  std::iota(up.begin(), up.end(), Eigen::Index{0});
  for (std::size_t e = 0; e < kept; ++e) up[static_cast<std::size_t>(root(up, edges[e].parent))] = root(up, edges[e].child);
  std::vector<int> labels(static_cast<std::size_t>(n), -1), part_of_root(static_cast<std::size_t>(n), -1);
  int parts = 0;
  for (Eigen::Index i = 0; i < n; ++i) {
    int& part = part_of_root[static_cast<std::size_t>(root(up, i))];
    if (part < 0) part = parts++;
    labels[static_cast<std::size_t>(i)] = part;
  }
  return labels;
}

}  // namespace mrta
