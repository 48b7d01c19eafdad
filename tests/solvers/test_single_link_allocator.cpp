// The "single-link" allocator: registered, and on min-sum with free depots
// below k-means on uniform and clustered instances alike (seeded instances,
// the same planner), which is what it is for.
#include <gtest/gtest.h>

#include <algorithm>

#include "env/generators.hpp"
#include "solvers/allocator.hpp"
#include "solvers/solve.hpp"

namespace mrta {
namespace {

double mean_cost(const std::string& allocator, bool clustered, int robots) {
  double total = 0;
  for (std::uint64_t seed = 1; seed <= 6; ++seed) {
    const Instance instance = clustered ? clustered_instance(100, seed) : uniform_instance(100, seed);
    SolveDef def;
    def.allocator = allocator;
    def.problem.robots = robots;
    def.problem.min_per_robot = 0;
    total += solve(instance, def).plan.cost;
  }
  return total / 6;
}

TEST(SingleLinkAllocator, IsRegisteredByName) {
  const auto names = allocator_names();
  EXPECT_NE(std::find(names.begin(), names.end(), "single-link"), names.end());
  EXPECT_EQ(make_allocator("single-link")->name(), "single-link");
}

TEST(SingleLinkAllocator, BeatsKMeansOnMinSumWithFreeDepots) {
  for (bool clustered : {false, true})
    for (int robots : {3, 5}) {
      const double single = mean_cost("single-link", clustered, robots), kmeans = mean_cost("kmeans", clustered, robots);
      EXPECT_LT(single, kmeans) << (clustered ? "clustered" : "uniform") << " K=" << robots;
    }
}

}  // namespace
}  // namespace mrta
