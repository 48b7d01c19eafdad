#include <gtest/gtest.h>

#include <algorithm>

#include "env/error.hpp"
#include "env/generators.hpp"
#include "env/routing.hpp"

namespace mrta {

namespace {
// Every allocatable waypoint appears in exactly one route, on the robot it was given.
void expect_routes_match_labels(const Plan& plan, const std::vector<int>& labels, const ProblemDef& problem) {
  std::vector<int> seen(labels.size(), 0);
  for (int k = 0; k < problem.robots; ++k)
    for (int node : plan.routes[k]) {
      ASSERT_GE(node, 0);
      ASSERT_LT(node, static_cast<int>(labels.size()));
      EXPECT_EQ(labels[node], k);
      ++seen[node];
    }
  for (std::size_t i = 0; i < labels.size(); ++i)
    EXPECT_EQ(seen[i], problem.depot == DepotKind::shared && static_cast<int>(i) == problem.depot_index ? 0 : 1);
}

// `instance`'s waypoints followed by three docks, (0, 0), (1, 0), (0.5, 1).
Points with_three_docks(const Instance& instance) {
  Points nodes = instance.waypoints;
  const Eigen::Index n = nodes.rows();
  nodes.conservativeResize(n + 3, 2);
  nodes.bottomRows(3) << 0.0, 0.0, 1.0, 0.0, 0.5, 1.0;
  return nodes;
}
}  // namespace

TEST(ObjectiveCost, SumAndMax) {
  const std::vector<double> lengths = {1.5, 4.0, 2.5};
  EXPECT_DOUBLE_EQ(objective_cost(Objective::sum, lengths), 8.0);
  EXPECT_DOUBLE_EQ(objective_cost(Objective::max, lengths), 4.0);
  EXPECT_DOUBLE_EQ(objective_cost(Objective::max, {}), 0.0);
}

TEST(Router, RoutesFollowLabelsInEveryDepotMode) {
  const DistanceMatrix dist(with_three_docks(uniform_instance(30, 7)));
  std::vector<int> labels(30);
  for (int i = 0; i < 30; ++i) labels[i] = i % 3;

  for (DepotKind depot : {DepotKind::none, DepotKind::shared, DepotKind::starts})
    for (bool open : {false, true}) {
      ProblemDef problem;
      problem.depot = depot;
      problem.depot_index = depot == DepotKind::shared ? 4 : -1;
      problem.open = open;
      Router router(make_planner("two-opt"));
      Plan plan;
      router.route(dist, labels, problem, 1, plan);
      expect_routes_match_labels(plan, labels, problem);
      for (int k = 0; k < 3; ++k)
        EXPECT_NEAR(plan.route_lengths[k], tour_length(dist, plan.routes[k], tour_ends(problem, 30, k)), 1e-12);
      EXPECT_NEAR(plan.cost, objective_cost(Objective::sum, plan.route_lengths), 1e-12);
      EXPECT_FALSE(plan.degenerate);
    }
}

// A memo hands back the tours of subsets planned before: plans of samples
// sharing some robots' subsets are the same bits as planned alone, in every
// depot mode (a robot's dock is part of what the memo matches), and a planner
// whose tours depend on their seed never uses it.
TEST(Router, AMemoReusesToursWithoutChangingAPlan) {
  const DistanceMatrix dist(with_three_docks(uniform_instance(40, 9)));
  std::vector<std::vector<int>> samples(4, std::vector<int>(40));
  for (int i = 0; i < 40; ++i) samples[0][i] = i % 3;
  samples[1] = samples[0];
  samples[1][7] = (samples[1][7] + 1) % 3;  // robots 1 and 2 change, robot 0 keeps its subset
  samples[2] = samples[0];
  for (int i = 0; i < 40; ++i) samples[3][i] = (i + 1) % 3;  // the same three subsets, on other robots
  for (const char* planner : {"two-opt", "ils"})
    for (DepotKind depot : {DepotKind::none, DepotKind::shared, DepotKind::starts}) {
      ProblemDef problem;
      problem.depot = depot;
      problem.depot_index = depot == DepotKind::shared ? 4 : -1;
      Router alone(make_planner(planner)), shared(make_planner(planner));
      TourMemo memo;
      for (std::size_t s = 0; s < samples.size(); ++s) {
        Plan by_itself, with_memo;
        alone.route(dist, samples[s], problem, 10 + s, by_itself);
        shared.route(dist, samples[s], problem, 10 + s, with_memo, &memo);
        EXPECT_EQ(with_memo.routes, by_itself.routes) << planner << " sample " << s;
        EXPECT_EQ(with_memo.route_lengths, by_itself.route_lengths) << planner << " sample " << s;
        EXPECT_EQ(with_memo.cost, by_itself.cost);
      }
      std::vector<int> robot0;
      for (int i = 0; i < 40; ++i)
        if (samples[0][i] == 0 && !(depot == DepotKind::shared && i == 4)) robot0.push_back(i);
      const bool remembered = memo.find(tour_ends(problem, 40, 0), robot0) != nullptr;
      EXPECT_EQ(remembered, std::string(planner) == "two-opt") << planner;
    }
}

TEST(Router, DegenerateWhenARobotHasFewerThanMinPerRobot) {
  const Instance instance = uniform_instance(10, 2);
  const DistanceMatrix dist(instance.waypoints);
  std::vector<int> labels = {0, 0, 0, 0, 0, 0, 0, 0, 1, 1};  // robot 2 gets nothing
  ProblemDef problem;
  Router router(make_planner("two-opt"));
  Plan plan;
  router.route(dist, labels, problem, 0, plan);
  EXPECT_TRUE(plan.degenerate);
  EXPECT_EQ(plan.route_lengths[2], 0.0);

  labels = {0, 0, 0, 0, 0, 0, 0, 1, 1, 2};  // one each: fine at min 1, degenerate at min 2 (the authors' rule)
  router.route(dist, labels, problem, 0, plan);
  EXPECT_FALSE(plan.degenerate);
  problem.min_per_robot = 2;
  router.route(dist, labels, problem, 0, plan);
  EXPECT_TRUE(plan.degenerate);
}

TEST(Router, MaxObjectiveIsTheLongestRoute) {
  const Instance instance = uniform_instance(20, 3);
  const DistanceMatrix dist(instance.waypoints);
  std::vector<int> labels(20);
  for (int i = 0; i < 20; ++i) labels[i] = i < 14 ? 0 : 1 + i % 2;
  ProblemDef problem;
  problem.objective = Objective::max;
  Router router(make_planner("two-opt"));
  Plan plan;
  router.route(dist, labels, problem, 0, plan);
  EXPECT_DOUBLE_EQ(plan.cost, *std::max_element(plan.route_lengths.begin(), plan.route_lengths.end()));
}

TEST(ValidateLabels, RejectsWrongLengthAndOutOfRangeButIgnoresTheDepot) {
  ProblemDef problem;
  const std::vector<int> short_labels = {0, 1};
  EXPECT_THROW(validate_labels(short_labels, problem, 3, "test"), Error);
  const std::vector<int> out_of_range = {0, 3, 1};
  try {
    validate_labels(out_of_range, problem, 3, "test");
    FAIL() << "label 3 with K = 3 accepted";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("waypoint 1 has label 3"), std::string::npos) << e.what();
  }
  const std::vector<int> negative = {0, -1, 1};
  EXPECT_THROW(validate_labels(negative, problem, 3, "test"), Error);
  problem.depot = DepotKind::shared;
  problem.depot_index = 1;
  EXPECT_NO_THROW(validate_labels(negative, problem, 3, "test"));
}

TEST(ProblemDef, RejectsImpossibleProblems) {
  ProblemDef problem;
  problem.robots = 0;
  EXPECT_THROW(validate(problem, 10, 0, "k0"), Error);
  problem.robots = 5;
  EXPECT_THROW(validate(problem, 4, 0, "n<k"), Error);
  EXPECT_NO_THROW(validate(problem, 5, 0, "n=k"));
  problem.depot = DepotKind::shared;
  problem.depot_index = 5;
  EXPECT_THROW(validate(problem, 5, 0, "depot range"), Error);
  problem.depot_index = 0;
  EXPECT_THROW(validate(problem, 5, 0, "depot leaves 4 for 5"), Error);
  problem.depot = DepotKind::starts;
  EXPECT_THROW(validate(problem, 10, 4, "4 starts for 5"), Error);
  EXPECT_NO_THROW(validate(problem, 10, 5, "ok"));
  problem.min_per_robot = -1;
  EXPECT_THROW(validate(problem, 10, 5, "negative min"), Error);
  EXPECT_THROW(parse_objective("mean"), Error);
}

}  // namespace mrta
