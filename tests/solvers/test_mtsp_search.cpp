#include <gtest/gtest.h>

#include <algorithm>

#include "env/error.hpp"
#include "env/generators.hpp"
#include "env/loaders.hpp"
#include "solvers/allocator.hpp"
#include "solvers/exact_mtsp.hpp"
#include "solvers/mtsp_search.hpp"
#include "solvers/search_allocator.hpp"
#include "solvers/solve.hpp"
#include "test_support.hpp"

namespace mrta {

namespace {

// Every problem shape the search must handle, on one instance with K starts.
std::vector<ProblemDef> problem_shapes(int waypoints) {
  std::vector<ProblemDef> shapes;
  for (Objective objective : {Objective::sum, Objective::max})
    for (DepotKind depot : {DepotKind::none, DepotKind::shared, DepotKind::starts})
      for (bool open : {false, true})
        for (int min_per_robot : {0, 1, 3}) {
          ProblemDef p;
          p.robots = 3;
          p.objective = objective;
          p.depot = depot;
          p.depot_index = depot == DepotKind::shared ? waypoints / 2 : -1;
          p.open = open;
          p.min_per_robot = min_per_robot;
          shapes.push_back(p);
        }
  return shapes;
}

Instance with_starts(Instance instance, std::uint64_t seed) {
  Pcg64 rng(seed);
  instance.starts = uniform_points(3, rng);
  return instance;
}

// A valid plan: each allocatable waypoint once, lengths as tour_length measures them.
void expect_valid(const Plan& plan, const DistanceMatrix& dist, const ProblemDef& problem, int waypoints,
                  const std::string& what) {
  ASSERT_EQ(static_cast<int>(plan.routes.size()), problem.robots) << what;
  std::vector<int> seen(static_cast<std::size_t>(waypoints), 0);
  for (std::size_t k = 0; k < plan.routes.size(); ++k) {
    for (int stop : plan.routes[k]) ++seen[static_cast<std::size_t>(stop)];
    EXPECT_NEAR(plan.route_lengths[k], tour_length(dist, plan.routes[k], tour_ends(problem, waypoints, static_cast<int>(k))),
                1e-9)
        << what << " robot " << k;
    EXPECT_GE(static_cast<int>(plan.routes[k].size()), problem.min_per_robot) << what;
  }
  for (int i = 0; i < waypoints; ++i)
    EXPECT_EQ(seen[static_cast<std::size_t>(i)], problem.depot == DepotKind::shared && i == problem.depot_index ? 0 : 1)
        << what << " waypoint " << i;
  EXPECT_NEAR(plan.cost, objective_cost(problem.objective, plan.route_lengths), 1e-9) << what;
  EXPECT_FALSE(plan.degenerate) << what;
}

std::string describe(const ProblemDef& p) {
  return std::string(to_string(p.objective)) + " depot " + std::to_string(static_cast<int>(p.depot)) +
         (p.open ? " open" : " closed") + " min " + std::to_string(p.min_per_robot);
}

// Refines the default plan of `instance` (waypoints and 3 starts) under every
// problem shape with `budget`: each result valid and no worse than its start.
void expect_valid_and_no_worse_on_every_shape(const Instance& instance, SearchBudget budget, std::uint64_t seed) {
  const Points unit = Normalisation::fit(instance.waypoints).apply(instance.waypoints);
  for (const ProblemDef& problem : problem_shapes(instance.size())) {
    const DistanceMatrix dist = plan_distances(instance, problem, Metric::euclidean);
    SolveDef def;
    def.problem = problem;
    const Plan start = solve(instance, def).plan;
    const Plan plan = search_mtsp(unit, dist, problem, start, budget, seed);
    expect_valid(plan, dist, problem, instance.size(), describe(problem));
    EXPECT_LE(plan.cost, start.cost + 1e-9) << describe(problem);
  }
}

}  // namespace

TEST(SearchBudget, ParsesRoundsAndTimes) {
  EXPECT_EQ(parse_search_budget("500").rounds, 500);
  EXPECT_EQ(parse_search_budget("500").seconds, 0.0);
  EXPECT_DOUBLE_EQ(parse_search_budget("50ms").seconds, 0.05);
  EXPECT_EQ(parse_search_budget("50ms").rounds, 0);
  EXPECT_DOUBLE_EQ(parse_search_budget("2s").seconds, 2.0);
  EXPECT_DOUBLE_EQ(parse_search_budget("1.5s").seconds, 1.5);
  for (const char* bad : {"", "0", "-3", "abc", "5x", "1.5", "ms", "s", "nans", "0ms"})
    EXPECT_NE(test::error_of([&] { parse_search_budget(bad); }).find("search budget '" + std::string(bad) + "'"),
              std::string::npos)
        << bad;
}

TEST(MtspSearch, NeverWorseThanItsStartAndAlwaysValid) {
  expect_valid_and_no_worse_on_every_shape(with_starts(uniform_instance(24, 3), 4), {30, 0.0}, 1);
}

TEST(MtspSearch, RepairsADegenerateStart) {
  const Instance instance = uniform_instance(20, 5);
  const Points unit = Normalisation::fit(instance.waypoints).apply(instance.waypoints);
  ProblemDef problem;
  problem.min_per_robot = 4;
  const DistanceMatrix dist(instance.waypoints);
  Plan start;
  start.routes.resize(3);
  for (int i = 0; i < 20; ++i) start.routes[0].push_back(i);  // one robot has everything
  expect_valid(search_mtsp(unit, dist, problem, start, {5, 0.0}, 2), dist, problem, 20, "repaired");
}

TEST(MtspSearch, SameSeedSamePlanUnderARoundBudget) {
  const Instance instance = uniform_instance(40, 6);
  SolveDef def;
  def.allocator = "search";
  def.seed = 9;
  const Solution a = solve(instance, def), b = solve(instance, def);
  EXPECT_EQ(a.plan.routes, b.plan.routes);
  EXPECT_EQ(a.plan.cost, b.plan.cost);
}

TEST(MtspSearch, ATimeBudgetCutsDescentsShortYetLeavesValidPlans) {
  // 2 ms stops descents and the polish wherever the clock says: every plan
  // they leave must still be whole, exactly measured and no worse than the start.
  expect_valid_and_no_worse_on_every_shape(with_starts(uniform_instance(60, 3), 5), {0, 0.002}, 3);
}

TEST(MtspSearch, ABudgetShorterThanTheFirstDescentGivesThatDescentsPlan) {
  // The first descent always completes; nothing after it may run once the
  // budget has passed, so the plan cannot depend on the clock.
  const Instance instance = uniform_instance(100, 7);
  const Points unit = Normalisation::fit(instance.waypoints).apply(instance.waypoints);
  ProblemDef problem;
  problem.robots = 5;
  problem.objective = Objective::max;
  problem.depot = DepotKind::shared;
  problem.depot_index = 0;
  const DistanceMatrix dist(instance.waypoints);
  SolveDef def;
  def.problem = problem;
  const Plan start = solve(instance, def).plan;
  const Plan a = search_mtsp(unit, dist, problem, start, {0, 1e-9}, 4);
  const Plan b = search_mtsp(unit, dist, problem, start, {0, 1e-9}, 4);
  EXPECT_EQ(a.routes, b.routes);
  EXPECT_LT(a.cost, start.cost);  // the descent did run
  // Rounds would have improved it: this instance tells a run that stopped after the descent from one that did not.
  EXPECT_LT(search_mtsp(unit, dist, problem, start, {50, 0.0}, 4).cost, a.cost);
}

TEST(MtspSearch, MinSumWithFreeDepotsEndsInOneLongTourAndTinyOnes) {
  // Free depots, sum objective: a tour of one waypoint costs nothing, so good
  // plans are one long tour and K-1 tiny ones (DESIGN.md's 98/1/1).
  const Instance instance = uniform_instance(60, 8);
  SolveDef def;
  def.allocator = "search";
  const Solution s = solve(instance, def);
  std::vector<std::size_t> sizes;
  for (const auto& route : s.plan.routes) sizes.push_back(route.size());
  std::sort(sizes.begin(), sizes.end());
  EXPECT_LE(sizes[1], 3u);
  EXPECT_GE(sizes[2], 54u);
  SolveDef kmeans;
  EXPECT_LT(s.plan.cost, 0.95 * solve(instance, kmeans).plan.cost);
}

TEST(MtspSearch, MinMaxBalancesTheTours) {
  const Instance instance = uniform_instance(60, 10);
  SolveDef def;
  def.allocator = "search";
  def.problem.objective = Objective::max;
  def.problem.depot = DepotKind::shared;
  def.problem.depot_index = 0;
  const Solution s = solve(instance, def);
  const auto [shortest, longest] = std::minmax_element(s.plan.route_lengths.begin(), s.plan.route_lengths.end());
  EXPECT_LT(*longest, 1.25 * *shortest);  // makespan-optimal tours come out nearly equal
  SolveDef kmeans = def;
  kmeans.allocator = "kmeans";
  EXPECT_LT(s.plan.cost, solve(instance, kmeans).plan.cost);
}

TEST(MtspSearch, RefineImprovesAnyAllocatorsPlan) {
  const Instance instance = uniform_instance(50, 11);
  for (const char* allocator : {"random", "kmeans"})
    for (Objective objective : {Objective::sum, Objective::max}) {
      SolveDef def;
      def.allocator = allocator;
      def.problem.objective = objective;
      const Solution plain = solve(instance, def);
      def.refine = SearchBudget{20, 0.0};
      const Solution refined = solve(instance, def);
      EXPECT_LT(refined.plan.cost, plain.plan.cost) << allocator;
      EXPECT_EQ(refined.labels, labels_of(refined.plan, 50));
    }
}

TEST(MtspSearch, FindsTheExactOptimumOnSmallInstancesOfEveryShape) {
  // exact-mtsp is the oracle: on 10 waypoints search must reach its optimum in
  // every objective, depot kind, open or closed, for several min_per_robot.
  ExactMtspAllocator exact;
  int cases = 0;
  for (std::uint64_t seed = 0; seed < 4; ++seed) {
    const Instance instance = with_starts(uniform_instance(10, 50 + seed), 60 + seed);
    const Points unit = Normalisation::fit(instance.waypoints).apply(instance.waypoints);
    for (const ProblemDef& problem : problem_shapes(10)) {
      const DistanceMatrix dist = plan_distances(instance, problem, Metric::euclidean);
      const Plan optimum = *exact.plan(unit, dist, problem, 0);
      SearchAllocator search({200, 0.0});
      const Plan found = *search.plan(unit, dist, problem, seed);
      EXPECT_NEAR(found.cost, optimum.cost, 1e-9 * (1 + optimum.cost)) << describe(problem) << " seed " << seed;
      ++cases;
    }
  }
  EXPECT_EQ(cases, 4 * 36);
}

TEST(MtspSearch, ReachesTheReferenceFigureOnKroA100) {
  MRTA_REQUIRE_TSPLIB(path, "kroA100.tsp");
  // Issue 4's reference: min-sum, free depots, min_per_robot 1, real
  // Euclidean distances, K=3: 20244.4 with routes of 98, 1 and 1 waypoints.
  SolveDef def;
  def.allocator = "search";
  const Solution s = solve(load_instance(path), def);
  EXPECT_LE(s.plan.cost, 20244.4 * 1.001);
  std::vector<std::size_t> sizes;
  for (const auto& route : s.plan.routes) sizes.push_back(route.size());
  std::sort(sizes.begin(), sizes.end());
  EXPECT_EQ(sizes, (std::vector<std::size_t>{1, 1, 98}));
}

}  // namespace mrta
