#include "solvers/cycle_construct.hpp"

#include <algorithm>

namespace mrta {

namespace {
// By planar distance over a KdTree whose visited points are removed. The
// dummy, at M from every stop, comes last (or first when it is the start,
// followed by the origin or local node 0, as the dense walk does).
void sparse_nearest_neighbour_cycle(const CycleProblem& problem, int start, std::vector<int>& cycle) {
  const Points& at = problem.coordinates();
  const int dummy = problem.dummy();
  const int real = static_cast<int>(at.rows());
  KdTree tree(at);
  std::vector<KdTree::Neighbour> found;
  cycle.clear();
  int here = start;
  if (start == dummy) {
    cycle.push_back(dummy);
    here = problem.origin() >= 0 ? problem.origin() : 0;
  }
  for (int step = 0;; ++step) {
    cycle.push_back(here);
    tree.remove(here);
    if (step + 1 == real) break;
    tree.nearest(at(here, 0), at(here, 1), 1, -1, found);
    here = found.front().index;
  }
  if (dummy >= 0 && start != dummy) cycle.push_back(dummy);
}
}  // namespace

void nearest_neighbour_cycle(const CycleProblem& problem, int start, std::vector<int>& cycle,
                             std::vector<unsigned char>& visited) {
  if (!problem.dense()) return sparse_nearest_neighbour_cycle(problem, start, cycle);
  const int n = problem.size();
  cycle.clear();
  if (n == 0) return;
  visited.assign(static_cast<std::size_t>(n), 0);
  int here = start;
  visited[here] = 1;
  cycle.push_back(here);
  for (int step = 1; step < n; ++step) {
    int next = -1;
    const double* costs = problem.row(here);  // dense: read the row directly in this O(n²) loop
    for (int j = 0; j < n; ++j)
      if (!visited[j] && (next < 0 || costs[j] < costs[next])) next = j;
    visited[next] = 1;
    cycle.push_back(next);
    here = next;
  }
}

int GreedyEdge::find(int node) {
  while (parent_[node] != node) node = parent_[node] = parent_[parent_[node]];  // path halving
  return node;
}

void GreedyEdge::take_cheapest(std::vector<Edge>& edges) {
  std::sort(edges.begin(), edges.end(), [](const Edge& a, const Edge& b) {
    return a.cost < b.cost || (a.cost == b.cost && (a.i < b.i || (a.i == b.i && a.j < b.j)));
  });
  const int n = static_cast<int>(degree_.size());
  for (const Edge& e : edges) {
    if (taken_ == n - 1) return;  // one path through every node: only the closing edge is left
    if (degree_[e.i] == 2 || degree_[e.j] == 2) continue;
    const int ri = find(e.i), rj = find(e.j);
    if (ri == rj) continue;  // would close a subtour
    parent_[ri] = rj;
    link_[2 * e.i + degree_[e.i]++] = e.j;
    link_[2 * e.j + degree_[e.j]++] = e.i;
    ++taken_;
  }
}

// Each round pairs every end of a real node with its nearest other ends and
// takes those edges cheapest first. A round always joins two fragments: the
// cheapest pair of ends of different fragments found is free when its turn
// comes, as every edge before it lies within a fragment.
void GreedyEdge::join_nearby_ends(const CycleProblem& problem) {
  const Points& coordinates = problem.coordinates();
  const int real = static_cast<int>(coordinates.rows());
  Points at;
  for (;;) {
    ends_.clear();
    for (int i = 0; i < real; ++i)
      if (degree_[i] < 2) ends_.push_back(i);
    if (ends_.size() <= static_cast<std::size_t>(all_pairs_ends)) return;
    at.resize(static_cast<Eigen::Index>(ends_.size()), 2);
    for (std::size_t e = 0; e < ends_.size(); ++e) at.row(static_cast<Eigen::Index>(e)) = coordinates.row(ends_[e]);
    const KdTree tree(at);
    edges_.clear();
    for (int e = 0; e < tree.size(); ++e) {
      tree.nearest(e, join_neighbours, found_);
      for (const KdTree::Neighbour& found : found_) {
        const int a = ends_[e], b = ends_[found.index];
        if (find(a) != find(b)) edges_.push_back({problem(a, b), std::min(a, b), std::max(a, b)});
      }
    }
    const int before = taken_;
    take_cheapest(edges_);
    if (taken_ == before) return;  // not reached (see above); the pairs below finish regardless
  }
}

void GreedyEdge::build(const CycleProblem& problem, std::span<const int> neighbours, int k,
                       std::vector<int>& cycle) {
  const int n = problem.size();
  degree_.assign(static_cast<std::size_t>(n), 0);
  link_.assign(2 * static_cast<std::size_t>(n), -1);
  parent_.resize(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) parent_[i] = i;
  taken_ = 0;

  // A pair listed by both ends comes twice; the second copy is always refused,
  // as its ends then share a fragment or are full.
  edges_.clear();
  for (int i = 0; i < n; ++i)
    for (int s = 0; s < k; ++s) {
      const int j = neighbours[static_cast<std::size_t>(i) * k + s];
      edges_.push_back({problem(i, j), std::min(i, j), std::max(i, j)});
    }
  take_cheapest(edges_);
  if (!problem.dense()) join_nearby_ends(problem);

  // Join the fragments: every pair of ends of different fragments, cheapest first.
  ends_.clear();
  for (int i = 0; i < n; ++i)
    if (degree_[i] < 2) ends_.push_back(i);
  edges_.clear();
  for (std::size_t a = 0; a < ends_.size(); ++a)
    for (std::size_t b = a + 1; b < ends_.size(); ++b)
      if (find(ends_[a]) != find(ends_[b])) edges_.push_back({problem(ends_[a], ends_[b]), ends_[a], ends_[b]});
  take_cheapest(edges_);

  // Walk the Hamiltonian path from one of its two ends; the cycle closes by itself.
  cycle.clear();
  int here = 0;
  while (n > 1 && degree_[here] == 2) ++here;
  for (int from = -1; cycle.size() < static_cast<std::size_t>(n);) {
    cycle.push_back(here);
    const int next = link_[2 * here] != from ? link_[2 * here] : link_[2 * here + 1];
    from = here;
    here = next;
  }
}

}  // namespace mrta
