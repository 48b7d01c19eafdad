#include "env/kd_tree.hpp"

#include <algorithm>
#include <numeric>

namespace mrta {

namespace {
bool before(const KdTree::Neighbour& a, const KdTree::Neighbour& b) {
  return a.squared_distance < b.squared_distance ||
         (a.squared_distance == b.squared_distance && a.index < b.index);
}
}  // namespace

KdTree::KdTree(const Points& points) {
  const int n = static_cast<int>(points.rows());
  x_.resize(static_cast<std::size_t>(n));
  y_.resize(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) {
    x_[i] = points(i, 0);
    y_[i] = points(i, 1);
  }
  order_.resize(static_cast<std::size_t>(n));
  std::iota(order_.begin(), order_.end(), 0);
  leaf_of_.assign(static_cast<std::size_t>(n), -1);
  removed_.assign(static_cast<std::size_t>(n), 0);
  if (n > 0) {
    nodes_.reserve(static_cast<std::size_t>(2 * (n / leaf_size + 1)));
    build(0, n);
  }
}

int KdTree::build(int begin, int end) {
  Node node{x_[order_[begin]], y_[order_[begin]], x_[order_[begin]], y_[order_[begin]], begin, end, order_[begin],
            end - begin};
  for (int p = begin; p < end; ++p) {
    const int i = order_[p];
    node.min_x = std::min(node.min_x, x_[i]);
    node.max_x = std::max(node.max_x, x_[i]);
    node.min_y = std::min(node.min_y, y_[i]);
    node.max_y = std::max(node.max_y, y_[i]);
    node.low_index = std::min(node.low_index, i);
  }
  const int at = static_cast<int>(nodes_.size());
  nodes_.push_back(node);
  if (end - begin <= leaf_size) {
    for (int p = begin; p < end; ++p) leaf_of_[order_[p]] = at;
    return at;
  }
  // Split at the median of the wider side; equal coordinates split by index.
  const std::vector<double>& axis = node.max_x - node.min_x >= node.max_y - node.min_y ? x_ : y_;
  const int mid = begin + (end - begin) / 2;
  std::nth_element(order_.begin() + begin, order_.begin() + mid, order_.begin() + end,
                   [&](int a, int b) { return axis[a] < axis[b] || (axis[a] == axis[b] && a < b); });
  const int left = build(begin, mid);
  const int right = build(mid, end);
  nodes_[at].left = left;
  nodes_[at].right = right;
  nodes_[left].parent = nodes_[right].parent = at;
  return at;
}

void KdTree::remove(int i) {
  if (removed_[i]) return;
  removed_[i] = 1;
  // low_index stays: a bound below the lowest index left is still a bound.
  for (int at = leaf_of_[i]; at >= 0; at = nodes_[at].parent) --nodes_[at].alive;
}

void KdTree::nearest(double x, double y, int k, int exclude, std::vector<Neighbour>& out) const {
  out.clear();
  if (k <= 0 || nodes_.empty() || nodes_[0].alive == 0) return;
  search(0, x, y, k, exclude, out);
}

void KdTree::search(int at, double x, double y, int k, int exclude, std::vector<Neighbour>& best) const {
  const Node& node = nodes_[at];
  if (node.left < 0) {
    for (int p = node.begin; p < node.end; ++p) {
      const int i = order_[p];
      if (i == exclude || removed_[i]) continue;
      const Neighbour candidate{squared_distance(x, y, x_[i], y_[i]), i};
      if (static_cast<int>(best.size()) == k) {
        if (!before(candidate, best.back())) continue;
        best.pop_back();
      }
      best.insert(std::upper_bound(best.begin(), best.end(), candidate, before), candidate);
    }
    return;
  }
  // The nearest a point of a box can be to (x, y); a box that cannot beat the
  // k-th best, not even by a tie won on index, is skipped.
  auto bound = [&](const Node& box) {
    const double dx = x < box.min_x ? box.min_x - x : x > box.max_x ? x - box.max_x : 0.0;
    const double dy = y < box.min_y ? box.min_y - y : y > box.max_y ? y - box.max_y : 0.0;
    return squared_distance(dx, dy, 0.0, 0.0);  // the same arithmetic as a point's, so never above it
  };
  auto worth = [&](const Node& box, double lower) {
    if (box.alive == 0) return false;
    if (static_cast<int>(best.size()) < k) return true;
    const Neighbour& worst = best.back();
    return lower < worst.squared_distance || (lower == worst.squared_distance && box.low_index < worst.index);
  };
  const double to_left = bound(nodes_[node.left]), to_right = bound(nodes_[node.right]);
  const int first = to_left <= to_right ? node.left : node.right;
  const int second = first == node.left ? node.right : node.left;
  const double first_bound = first == node.left ? to_left : to_right;
  const double second_bound = first == node.left ? to_right : to_left;
  if (worth(nodes_[first], first_bound)) search(first, x, y, k, exclude, best);
  if (worth(nodes_[second], second_bound)) search(second, x, y, k, exclude, best);
}

}  // namespace mrta
