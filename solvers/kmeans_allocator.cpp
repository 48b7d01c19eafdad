#include "solvers/kmeans_allocator.hpp"

#include "env/kmeans.hpp"

namespace mrta {

std::vector<int> KMeansAllocator::allocate(const Points& points, const ProblemDef& problem, std::uint64_t seed) {
  return allocate_by_clustering(points, problem, [&](const Points& x) { return kmeans(x, problem.robots, seed); });
}

}  // namespace mrta
