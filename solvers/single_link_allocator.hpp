// "single-link": the parts of the waypoints' minimum spanning tree without its
// K − 1 longest edges (env/single_linkage.hpp), one per robot, then
// min_per_robot enforced. A baseline for min-sum with free depots, where it
// beats k-means on uniform and clustered instances alike; for makespan its
// unequal parts are a poor start (use kmeans or search there).
#pragma once

#include "solvers/allocator.hpp"

namespace mrta {

class SingleLinkAllocator final : public Allocator {
 public:
  std::string_view name() const override { return "single-link"; }
  std::vector<int> allocate(const Points& points, const ProblemDef& problem, std::uint64_t seed) override;
};

}  // namespace mrta
