#include "solvers/single_link_allocator.hpp"

#include "env/single_linkage.hpp"

namespace mrta {

std::vector<int> SingleLinkAllocator::allocate(const Points& points, const ProblemDef& problem, std::uint64_t) {
  return allocate_by_clustering(points, problem, [&](const Points& x) { return single_linkage(x, problem.robots); });
}

}  // namespace mrta
