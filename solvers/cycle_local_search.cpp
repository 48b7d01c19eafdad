#include "solvers/cycle_local_search.hpp"

#include <algorithm>
#include <utility>

namespace mrta {

void LocalSearch::load(const CycleProblem& problem) {
  problem_ = &problem;
  n_ = problem.size();
  costs_ = problem.dense() ? problem.row(0) : nullptr;
  k_ = std::min(neighbour_count, n_ - 1);
  eps_ = 1e-10 * problem.max_cost();
  neighbours_.resize(static_cast<std::size_t>(n_) * k_);
  for (int i = 0; problem.dense() && i < n_; ++i) {
    // Insertion into a sorted list of the k best so far: few inserts once it fills.
    const double* costs = problem.row(i);
    int* list = neighbours_.data() + static_cast<std::size_t>(i) * k_;
    double listed[neighbour_count];  // costs of `list`, kept beside it for the hot comparison
    int filled = 0;
    for (int j = 0; j < n_; ++j) {
      const double c = costs[j];
      if (j == i || (filled == k_ && c >= listed[k_ - 1])) continue;
      int at = filled < k_ ? filled++ : k_ - 1;
      // Strictly cheaper moves up, so ties keep index order: lists, and results, are deterministic.
      for (; at > 0 && listed[at - 1] > c; --at) {
        list[at] = list[at - 1];
        listed[at] = listed[at - 1];
      }
      list[at] = j;
      listed[at] = c;
    }
  }
  if (!problem.dense()) load_sparse_neighbours(problem);
  tour_.resize(static_cast<std::size_t>(n_));
  pos_.resize(static_cast<std::size_t>(n_));
  queue_.resize(static_cast<std::size_t>(n_));
  queued_.resize(static_cast<std::size_t>(n_));
}

// The lists a dense load would give, but by planar distance (ties to the lower
// index) from a KdTree: the dummy, at M from every stop, lists local nodes
// 0..k-1, the origin first when there is one, and the origin, at 0 from the
// dummy, lists it first.
void LocalSearch::load_sparse_neighbours(const CycleProblem& problem) {
  const KdTree tree(problem.coordinates());
  const int origin = problem.origin(), dummy = problem.dummy();
  for (int i = 0; i < tree.size(); ++i) {
    int* list = neighbours_.data() + static_cast<std::size_t>(i) * k_;
    const bool dummy_first = i == origin && dummy >= 0;
    if (dummy_first) *list++ = dummy;
    tree.nearest(i, dummy_first ? k_ - 1 : k_, found_);
    for (const KdTree::Neighbour& found : found_) *list++ = found.index;
  }
  if (dummy >= 0)
    for (int s = 0; s < k_; ++s) neighbours_[static_cast<std::size_t>(dummy) * k_ + s] = s;
}

void LocalSearch::set_cycle(std::span<const int> cycle, bool activate_all) {
  std::fill(queued_.begin(), queued_.end(), 0);
  head_ = queued_count_ = 0;
  for (int p = 0; p < n_; ++p) place(p, cycle[p]);
  if (activate_all)
    for (int p = 0; p < n_; ++p) activate(tour_[p]);
}

void LocalSearch::activate(int node) {
  if (queued_[node]) return;
  queued_[node] = 1;
  const int tail = head_ + queued_count_++;
  queue_[tail < n_ ? tail : tail - n_] = node;  // a ring of n slots: head_ and the count are each below n
}

double LocalSearch::length() const {
  double total = 0.0;
  for (int p = 0; p < n_; ++p) total += cost(tour_[p], tour_[p + 1 == n_ ? 0 : p + 1]);
  return total;
}

void LocalSearch::optimise() {
  while (queued_count_ > 0) {
    const int a = queue_[head_];
    head_ = head_ + 1 == n_ ? 0 : head_ + 1;
    --queued_count_;
    queued_[a] = 0;
    // A node that moved stays active: it may have a further move.
    if (improve_two_opt(a) || improve_or_opt(a)) activate(a);
  }
}

void LocalSearch::polish() {
  do optimise();
  while (problem_->dense() && full_two_opt_scan());
}

bool LocalSearch::improve_two_opt(int a) {
  double best_gain = eps_;
  int best_c = -1;
  bool best_forward = true;
  for (const bool forward : {true, false}) {
    const int b = forward ? next(a) : prev(a);
    const double ab = cost(a, b);
    for (const int c : neighbours(a)) {
      const double ac = cost(a, c);
      if (ac >= ab) break;  // a gain needs one new edge shorter than the old one it replaces
      const int d = forward ? next(c) : prev(c);
      if (c == b || d == a) continue;
      const double gain = ab + cost(c, d) - ac - cost(b, d);
      if (gain > best_gain) {
        best_gain = gain;
        best_c = c;
        best_forward = forward;
      }
    }
  }
  if (best_c < 0) return false;
  const int c = best_c;
  const int b = best_forward ? next(a) : prev(a);
  const int d = best_forward ? next(c) : prev(c);
  // Forward: a b ... c d becomes a c ... b d. Backward: b a ... d c becomes b d ... a c.
  if (best_forward)
    reverse(pos_[b], pos_[c]);
  else
    reverse(pos_[a], pos_[d]);
  activate(b);
  activate(c);
  activate(d);
  return true;
}

bool LocalSearch::improve_or_opt(int a) {
  double best_gain = eps_;
  int best_first = -1, best_length = 0, best_u = -1, best_v = -1;
  bool best_reversed = false;
  for (int length = 1; length <= 3 && length + 3 <= n_; ++length) {
    // Segments with `a` at either end: starting at a, or ending at a.
    for (const bool a_first : {true, false}) {
      if (length == 1 && !a_first) break;
      int first = a, last = a;
      for (int s = 1; s < length; ++s) {
        if (a_first)
          last = next(last);
        else
          first = prev(first);
      }
      const int p = prev(first), nx = next(last);
      const double removal = cost(p, first) + cost(last, nx) - cost(p, nx);
      if (removal <= best_gain) continue;
      // Whether node lies in the segment: its offset from `first` along the cycle, without a division.
      const int first_at = pos_[first];
      auto inside = [&](int node) {
        const int offset = pos_[node] - first_at;
        return (offset < 0 ? offset + n_ : offset) < length;
      };
      for (const int x : {first, last}) {
        if (x == last && length == 1) break;
        for (const int c : neighbours(x)) {
          if (cost(x, c) >= removal) break;  // even a free second edge could not pay
          if (inside(c)) continue;
          // Insert between u and v = next(u) with x next to c: c is u or v.
          for (const bool c_is_u : {true, false}) {
            const int u = c_is_u ? c : prev(c), v = c_is_u ? next(c) : c;
            if (inside(u) || inside(v)) continue;
            // head follows u, tail precedes v.
            const bool reversed = c_is_u ? x == last : x == first;
            const int head = reversed ? last : first, tail = reversed ? first : last;
            const double gain = removal - (cost(u, head) + cost(tail, v) - cost(u, v));
            if (gain > best_gain) {
              best_gain = gain;
              best_first = first;
              best_length = length;
              best_u = u;
              best_v = v;
              best_reversed = reversed;
            }
          }
        }
      }
    }
  }
  if (best_first < 0) return false;
  const int p = prev(best_first);
  int last = best_first;
  for (int s = 1; s < best_length; ++s) last = next(last);
  const int nx = next(last);
  move_segment(best_first, best_length, best_u, best_v, best_reversed);
  for (const int node : {p, nx, best_first, last, best_u, best_v}) activate(node);
  return true;
}

bool LocalSearch::full_two_opt_scan() {
  for (int i = 0; i + 2 < n_; ++i) {
    const int a = tour_[i], b = tour_[i + 1];
    const double ab = cost(a, b);
    // j = n-1 with i = 0 would pick the edge (tour[n-1], tour[0]) next to (a, b).
    for (int j = i + 2; j < (i == 0 ? n_ - 1 : n_); ++j) {
      const int c = tour_[j], d = tour_[j + 1 == n_ ? 0 : j + 1];
      if (ab + cost(c, d) - cost(a, c) - cost(b, d) > eps_) {
        reverse(i + 1, j);
        for (const int node : {a, b, c, d}) activate(node);
        return true;
      }
    }
  }
  return false;
}

void LocalSearch::reverse(int from, int to) {
  int length = (to - from + n_) % n_ + 1;
  if (2 * length > n_) {  // the complement gives the same cycle with fewer swaps
    const int complement_from = (to + 1) % n_;
    to = (from - 1 + n_) % n_;
    from = complement_from;
    length = n_ - length;
  }
  for (int s = 0; s < length / 2; ++s) {
    const int x = tour_[from], y = tour_[to];
    place(from, y);
    place(to, x);
    from = from + 1 == n_ ? 0 : from + 1;
    to = to == 0 ? n_ - 1 : to - 1;
  }
}

void LocalSearch::move_segment(int first, int length, int u, int v, bool reversed) {
  int segment[3];
  const int at = pos_[first];
  for (int s = 0; s < length; ++s) segment[s] = tour_[(at + s) % n_];
  if (reversed) std::reverse(segment, segment + length);
  // The cycle reads first..last, nx..u, v..p: shift whichever stretch is shorter
  // over the segment's old place, and drop the segment into the gap between u and v.
  const int to_u = (pos_[u] - (at + length) % n_ + n_) % n_ + 1;  // nodes nx..u
  const int to_p = n_ - length - to_u;                             // nodes v..p
  int gap;
  if (to_u <= to_p) {
    for (int s = 0; s < to_u; ++s) place((at + s) % n_, tour_[(at + length + s) % n_]);
    gap = (at + to_u) % n_;
  } else {
    const int from = pos_[v];
    for (int s = to_p - 1; s >= 0; --s) place((from + s + length) % n_, tour_[(from + s) % n_]);
    gap = from;
  }
  for (int s = 0; s < length; ++s) place((gap + s) % n_, segment[s]);
}

}  // namespace mrta
