// A trained agent as an allocator (learners/agent_allocator.hpp): the views of
// --augment, candidates, the min_per_robot repair, and the training record's checks.
#include <gtest/gtest.h>

#include <set>

#include "agents/registry.hpp"
#include "env/error.hpp"
#include "env/generators.hpp"
#include "learners/agent_allocator.hpp"
#include "solvers/solve.hpp"
#include "test_support.hpp"

namespace mrta {

namespace {
Points unit_points(int n, std::uint64_t seed) {
  Pcg64 rng(seed);
  return uniform_points(n, rng);
}

ProblemDef problem(int robots) {
  ProblemDef p;
  p.robots = robots;
  return p;
}
}  // namespace

TEST(SymmetricView, TheEightViewsAreTheSquaresSymmetries) {
  Points p(1, 2);
  p << 0.1, 0.3;
  std::set<std::pair<double, double>> images;
  for (int v = 0; v < 8; ++v) {
    const Points q = symmetric_view(p, v);
    images.insert({q(0, 0), q(0, 1)});
    // Distances are kept: the centre stays the centre, and the point stays as far from it.
    EXPECT_NEAR((q.row(0).array() - 0.5).matrix().norm(), (p.row(0).array() - 0.5).matrix().norm(), 1e-15);
  }
  EXPECT_EQ(images.size(), 8u);
  EXPECT_TRUE(symmetric_view(p, 0).isApprox(p));
}

TEST(AgentAllocator, AugmentedCandidatesComeFromEveryViewGreedyFirst) {
  AgentAllocator plain(make_agent("mlp", {2, 3}, {{"hidden", "8"}}, 1));
  AgentAllocator augmented(make_agent("mlp", {2, 3}, {{"hidden", "8"}}, 1), {8, false});
  const Points points = unit_points(30, 2);
  const auto one = plain.candidates(points, problem(3), 5, 4);
  const auto eight = augmented.candidates(points, problem(3), 5, 4);
  ASSERT_EQ(one.size(), 4u);
  ASSERT_EQ(eight.size(), 32u);
  EXPECT_EQ(augmented.views(), 8);
  // View 0 is the input itself: its greedy candidate is allocate()'s.
  EXPECT_EQ(eight.front(), plain.allocate(points, problem(3), 0));
  EXPECT_EQ(one.front(), eight.front());
  // solve() keeps the best of all 32 plans: never worse than the plain greedy plan.
  Instance instance;
  instance.name = "u30";
  instance.waypoints = points;
  SolveDef def;
  def.problem = problem(3);
  const double greedy = solve(instance, def, plain).plan.cost;
  EXPECT_LE(solve(instance, def, augmented).plan.cost, greedy + 1e-12);
  EXPECT_THROW(AgentAllocator(make_agent("mlp", {2, 3}), {4, false}), Error);
}

TEST(AgentAllocator, EveryAllocationMeetsMinPerRobot) {
  // An untrained linear agent sends nearly everything to one robot.
  AgentAllocator allocator(make_agent("linear", {2, 4}, {}, 3));
  ProblemDef p = problem(4);
  p.min_per_robot = 5;
  const Points points = unit_points(40, 4);
  auto count = [](const std::vector<int>& labels, int k) { return std::count(labels.begin(), labels.end(), k); };
  for (const auto& labels : allocator.candidates(points, p, 1, 6))
    for (int k = 0; k < 4; ++k) EXPECT_GE(count(labels, k), 5) << "robot " << k;
  const auto greedy = allocator.allocate(points, p, 0);
  for (int k = 0; k < 4; ++k) EXPECT_GE(count(greedy, k), 5);
}

TEST(AgentAllocator, AModelIsNotRunOnAProblemItWasNotTrainedForUnlessForced) {
  auto agent = make_agent("fleet", {}, {{"dim", "8"}, {"heads", "2"}, {"ff", "8"}}, 1);
  TrainedFor record;
  record.objective = Objective::max;
  record.depot = DepotKind::shared;
  record.robots_min = 2;
  record.robots_max = 5;
  record.waypoints_min = record.waypoints_max = 30;
  agent->set_trained_for(record);
  AgentAllocator strict(std::move(agent));
  const Points points = unit_points(30, 5);
  ProblemDef depot = problem(3);
  depot.objective = Objective::max;
  depot.depot = DepotKind::shared;
  depot.depot_index = 0;
  const auto labels = strict.allocate(points, depot, 0);
  EXPECT_EQ(labels[0], -1);  // the depot is nobody's
  EXPECT_TRUE(strict.warnings().empty());

  ProblemDef free = depot;
  free.depot = DepotKind::none;
  const std::string message = test::error_of([&] { strict.allocate(points, free, 0); });
  EXPECT_NE(message.find("a shared depot"), std::string::npos) << message;
  EXPECT_NE(message.find("--force"), std::string::npos) << message;
  ProblemDef many = depot;
  many.robots = 8;
  EXPECT_NE(test::error_of([&] { strict.allocate(points, many, 0); }).find("K 2..5"), std::string::npos);

  auto forced_agent = make_agent("fleet", {}, {{"dim", "8"}, {"heads", "2"}, {"ff", "8"}}, 1);
  forced_agent->set_trained_for(record);
  AgentAllocator forced(std::move(forced_agent), {1, true});
  ProblemDef sum = many;
  sum.objective = Objective::sum;
  EXPECT_EQ(forced.allocate(unit_points(60, 6), sum, 0).size(), 60u);
  // Forced: the misfit is a warning instead, with the softer ones (objective, N).
  EXPECT_EQ(forced.warnings().size(), 3u);
}

TEST(AgentAllocator, DocksReachAnAgentWithRobotTokens) {
  AgentAllocator allocator(make_agent("fleet", {}, {{"dim", "8"}, {"heads", "2"}, {"ff", "8"}}, 2));
  const Points points = unit_points(25, 7);
  ProblemDef p = problem(2);
  p.depot = DepotKind::starts;
  EXPECT_THROW(allocator.allocate(points, p, 0), Error);  // no docks given
  Points docks(2, 2);
  docks << 0, 0, 1, 1;
  allocator.set_docks(docks);
  const auto a = allocator.allocate(points, p, 0);
  docks << 1, 1, 0, 0;  // the robots swap docks
  allocator.set_docks(docks);
  EXPECT_NE(allocator.allocate(points, p, 0), a);
}

}  // namespace mrta
