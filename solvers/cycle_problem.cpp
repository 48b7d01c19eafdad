#include "solvers/cycle_problem.hpp"

#include <algorithm>
#include <string>

#include "env/error.hpp"

namespace mrta {

void CycleProblem::build(const DistanceMatrix& dist, std::span<const int> stops, TourEnds ends) {
  const int nodes = dist.size();
  const int m = static_cast<int>(stops.size());
  if (ends.origin < -1 || ends.origin >= nodes)
    throw Error("planner: origin " + std::to_string(ends.origin) + " is not a node of the " +
                std::to_string(nodes) + "-node distance matrix (use -1 for none)");
  seen_.resize(static_cast<std::size_t>(nodes), 0);
  // Validate before anything else so a bad call leaves seen_ all zero.
  for (int i = 0; i < m; ++i) {
    const int s = stops[i];
    std::string problem;
    if (s < 0 || s >= nodes)
      problem = "is not a node of the " + std::to_string(nodes) + "-node distance matrix";
    else if (s == ends.origin)
      problem = "is the origin";
    else if (seen_[s])
      problem = "appears twice";
    if (!problem.empty()) {
      for (int j = 0; j < i; ++j) seen_[stops[j]] = 0;
      throw Error("planner: stop " + std::to_string(s) + " (position " + std::to_string(i) + ") " + problem);
    }
    seen_[s] = 1;
  }
  for (int s : stops) seen_[s] = 0;

  const bool has_origin = ends.origin >= 0;
  const bool has_dummy = ends.open;
  m_ = m;
  origin_ = has_origin ? 0 : -1;
  n_ = m + (has_origin ? 1 : 0) + (has_dummy ? 1 : 0);
  dummy_ = has_dummy ? n_ - 1 : -1;

  global_.clear();
  if (has_origin) global_.push_back(ends.origin);
  global_.insert(global_.end(), stops.begin(), stops.end());
  if (has_dummy) global_.push_back(-1);

  const int real = has_dummy ? n_ - 1 : n_;  // nodes with a place in `dist`
  dense_ = n_ <= dense_nodes || dist.coordinates() == nullptr;
  if (!dense_) {
    dist_ = &dist;
    cost_.clear();
    const Points& points = *dist.coordinates();
    coordinates_.resize(real, 2);
    for (int i = 0; i < real; ++i) coordinates_.row(i) = points.row(global_[i]);
    max_cost_ = dist.bound(std::span<const int>(global_.data(), static_cast<std::size_t>(real)));
    // As below, with the bound in place of the largest distance.
    big_ = has_dummy ? real * max_cost_ + 1.0 : 0.0;
    max_cost_ = std::max(max_cost_, big_);
    return;
  }
  dist_ = nullptr;
  coordinates_.resize(0, 2);
  cost_.resize(static_cast<std::size_t>(n_) * n_);
  double max_real = 0.0;
  for (int i = 0; i < real; ++i) {
    double* to = cost_.data() + static_cast<std::size_t>(i) * n_;
    if (dist.dense()) {  // the matrix's row, read directly: this loop is the O(m²) of small problems
      const double* from = dist.row(global_[i]);
      for (int j = 0; j < real; ++j) to[j] = from[global_[j]];
    } else {
      for (int j = 0; j < real; ++j) to[j] = dist(global_[i], global_[j]);
    }
    for (int j = 0; j < real; ++j) max_real = std::max(max_real, to[j]);
  }
  max_cost_ = max_real;
  if (has_dummy) {
    // A path over the real nodes has real-1 legs, each at most max_real, so
    // big exceeds every path length; with an origin, any cycle that leaves the
    // dummy for two stops then costs more than any through the edge
    // dummy-origin. Without one, every cycle pays big twice: a constant.
    const double big = real * max_real + 1.0;
    for (int i = 0; i < n_; ++i) {
      const double d = i == dummy_ ? 0.0 : i == origin_ ? 0.0 : big;
      cost_[static_cast<std::size_t>(dummy_) * n_ + i] = d;
      cost_[static_cast<std::size_t>(i) * n_ + dummy_] = d;
    }
    max_cost_ = std::max(max_cost_, big);
  }
}

double CycleProblem::computed(int i, int j) const {
  if (i == dummy_ || j == dummy_) return i == j || i == origin_ || j == origin_ ? 0.0 : big_;
  return (*dist_)(global_[i], global_[j]);
}

void CycleProblem::read_tour(std::span<const int> cycle, std::vector<int>& stops) const {
  stops.clear();
  if (n_ == 0) return;
  const int start = origin_ >= 0 ? origin_ : dummy_ >= 0 ? dummy_ : 0;
  const int at = static_cast<int>(std::find(cycle.begin(), cycle.end(), start) - cycle.begin());
  // Leave the origin away from the dummy, so the dummy-origin edge closes the path.
  const int step = dummy_ >= 0 && cycle[(at + 1) % n_] == dummy_ ? n_ - 1 : 1;
  for (int k = 0, p = at; k < n_; ++k, p = (p + step) % n_)
    if (cycle[p] != origin_ && cycle[p] != dummy_) stops.push_back(global_[cycle[p]]);
}

}  // namespace mrta
