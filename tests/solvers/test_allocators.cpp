#include <gtest/gtest.h>

#include <algorithm>
#include <memory>
#include <string>

#include "allocator_testing.hpp"
#include "env/error.hpp"
#include "env/generators.hpp"
#include "solvers/allocator.hpp"
#include "solvers/kmeans_allocator.hpp"
#include "solvers/search_allocator.hpp"

namespace mrta {

using test::counts_of;

// 16 waypoints at most: every registered allocator takes them (exact-mtsp's limit).
TEST(Allocators, EveryRegisteredAllocatorGivesValidSeededLabels) {
  for (const auto& name : allocator_names()) {
    auto allocator = make_allocator(name);
    EXPECT_EQ(allocator->name(), name);
    for (std::uint64_t seed = 0; seed < 5; ++seed) {
      const Points p = uniform_instance(16, seed).waypoints;
      ProblemDef problem;
      problem.robots = 4;
      problem.min_per_robot = 3;
      const auto labels = allocator->allocate(p, problem, seed);
      ASSERT_EQ(labels.size(), 16u);
      const auto counts = counts_of(labels, 4);
      EXPECT_GE(*std::min_element(counts.begin(), counts.end()), 3) << name;
      EXPECT_EQ(labels, make_allocator(name)->allocate(p, problem, seed)) << name << " is not seeded";
    }
  }
}

TEST(Allocators, SharedDepotIsNotAllocated) {
  for (const auto& name : allocator_names()) {
    ProblemDef problem;
    problem.depot = DepotKind::shared;
    problem.depot_index = 7;
    const auto labels = make_allocator(name)->allocate(uniform_instance(17, 1).waypoints, problem, 1);
    EXPECT_EQ(labels[7], -1) << name;
    for (int i = 0; i < 17; ++i)
      if (i != 7) {
        EXPECT_GE(labels[i], 0) << name;
      }
  }
}

// The registered allocator, except that `search` gets 50 rounds instead of its
// 1000: the depot and min_per_robot hold after every move and kick, so fewer
// rounds test the same, and six 1000-round searches took 42 s under ASan.
std::unique_ptr<Allocator> allocator_for_test(const std::string& name) {
  if (name == "search") return std::make_unique<SearchAllocator>(SearchBudget{50, 0.0});
  return make_allocator(name);
}

// The same at a size where the allocators' own machinery (graphs, eigenvectors,
// L-BFGS, search moves) has room to go wrong; exact-mtsp stops at 16.
TEST(Allocators, SixtyWaypointsWithASharedDepotAndMinPerRobot) {
  for (const auto& name : allocator_names()) {
    if (name == "exact-mtsp") continue;
    for (std::uint64_t seed = 0; seed < 3; ++seed) {
      const Points p = uniform_instance(60, seed).waypoints;
      ProblemDef problem;
      problem.robots = 4;
      problem.min_per_robot = 12;
      problem.depot = DepotKind::shared;
      problem.depot_index = 13;
      const auto labels = allocator_for_test(name)->allocate(p, problem, seed);
      ASSERT_EQ(labels.size(), 60u) << name;
      EXPECT_EQ(labels[13], -1) << name;
      for (int i = 0; i < 60; ++i)
        if (i != 13) {
          EXPECT_GE(labels[i], 0) << name;
          EXPECT_LT(labels[i], 4) << name;
        }
      const auto counts = counts_of(labels, 4);
      EXPECT_GE(*std::min_element(counts.begin(), counts.end()), 12) << name;
      EXPECT_EQ(labels, allocator_for_test(name)->allocate(p, problem, seed)) << name << " is not seeded";
    }
  }
}

TEST(Allocators, UnknownNameListsKnownOnes) {
  try {
    make_allocator("dbscan");
    FAIL();
  } catch (const Error& e) {
    const std::string message = e.what();
    EXPECT_NE(message.find("dbscan"), std::string::npos);
    EXPECT_NE(message.find("kmeans"), std::string::npos);
    EXPECT_NE(message.find("random"), std::string::npos);
  }
}

TEST(KMeans, DuplicatePointsAndMinPerRobotAreHandled) {
  Points p(6, 2);
  p << 0.5, 0.5, 0.5, 0.5, 0.5, 0.5, 0.5, 0.5, 0.5, 0.5, 0.5, 0.5;  // all identical
  ProblemDef problem;
  problem.robots = 3;
  problem.min_per_robot = 2;
  const auto labels = make_allocator("kmeans")->allocate(p, problem, 0);
  EXPECT_EQ(counts_of(labels, 3), (std::vector<int>{2, 2, 2}));
}

TEST(EnforceMinPerRobot, FillsShortRobotsAndRejectsTheImpossible) {
  const Points p = uniform_instance(10, 4).waypoints;
  ProblemDef problem;
  problem.robots = 3;
  problem.min_per_robot = 3;
  std::vector<int> labels(10, 0);
  enforce_min_per_robot(p, problem, labels);
  const auto counts = counts_of(labels, 3);
  EXPECT_GE(*std::min_element(counts.begin(), counts.end()), 3);
  problem.min_per_robot = 4;  // 12 > 10
  EXPECT_THROW(enforce_min_per_robot(p, problem, labels), Error);
}

TEST(RandomAllocator, UsesEveryRobotRoughlyEvenly) {
  ProblemDef problem;
  problem.robots = 4;
  const auto labels = make_allocator("random")->allocate(uniform_instance(4000, 1).waypoints, problem, 9);
  for (int count : counts_of(labels, 4)) EXPECT_NEAR(count, 1000, 120);
}

}  // namespace mrta
