#include "solvers/random_allocator.hpp"

#include <algorithm>

#include "env/rng.hpp"

namespace mrta {

std::vector<int> RandomAllocator::allocate(const Points& points, const ProblemDef& problem, std::uint64_t seed) {
  const int n = static_cast<int>(points.rows());
  Pcg64 rng(seed);
  std::vector<int> labels(n, -1);
  std::vector<int> counts(problem.robots);
  // Rejection keeps the draw uniform over valid allocations; when valid ones
  // are rare (K·min close to N) it gives up and lets the repair finish the job.
  constexpr int max_draws = 1000;
  for (int draw = 0; draw < max_draws; ++draw) {
    std::fill(counts.begin(), counts.end(), 0);
    for (int i = 0; i < n; ++i) {
      if (problem.depot == DepotKind::shared && i == problem.depot_index) continue;
      labels[i] = static_cast<int>(rng.below(static_cast<std::uint64_t>(problem.robots)));
      ++counts[labels[i]];
    }
    if (*std::min_element(counts.begin(), counts.end()) >= problem.min_per_robot) return labels;
  }
  enforce_min_per_robot(points, problem, labels);
  return labels;
}

}  // namespace mrta
