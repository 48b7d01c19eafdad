#include "solvers/search_allocator.hpp"

#include "env/rng.hpp"
#include "solvers/kmeans_allocator.hpp"
#include "solvers/planner.hpp"

namespace mrta {

std::optional<Plan> SearchAllocator::plan(const Points& points, const DistanceMatrix& dist, const ProblemDef& problem,
                                          std::uint64_t seed) {
  const auto labels = KMeansAllocator().allocate(points, problem, derive_seed(seed, 0));
  Router router(make_planner("two-opt"));
  Plan start;
  router.route(dist, labels, problem, derive_seed(seed, 1), start);
  return search_mtsp(points, dist, problem, start, budget_, derive_seed(seed, 2));
}

}  // namespace mrta
