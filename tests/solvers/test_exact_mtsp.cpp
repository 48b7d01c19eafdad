// exact-mtsp: optimal against a brute-force enumerator of every labelling on
// many seeded small cases, in every objective, depot kind, open/closed and
// min_per_robot; never worse than kmeans + two-opt; its limits and errors.
#include <gtest/gtest.h>

#include <algorithm>
#include <bit>
#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "env/error.hpp"
#include "env/generators.hpp"
#include "env/rng.hpp"
#include "env/task_allocation_env.hpp"
#include "solvers/allocator.hpp"
#include "solvers/exact_mtsp.hpp"
#include "solvers/planner.hpp"
#include "solvers/solve.hpp"
#include "test_support.hpp"

namespace mrta {

namespace {

struct Case {
  Instance instance;
  ProblemDef problem;
};

std::string describe(const Case& c) {
  const ProblemDef& p = c.problem;
  const char* depot = p.depot == DepotKind::none ? "none" : p.depot == DepotKind::shared ? "shared" : "starts";
  return c.instance.name + " K=" + std::to_string(p.robots) + " " + std::string(to_string(p.objective)) +
         " depot=" + depot + (p.open ? " open" : " closed") + " min=" + std::to_string(p.min_per_robot);
}

// `allocatable_count` waypoints to share (plus a random shared depot), uniform
// on the unit square; with `duplicate_share`, some points copy an earlier one.
Case random_case(int allocatable_count, ProblemDef problem, std::uint64_t seed, double duplicate_share = 0.0) {
  Pcg64 rng(seed);
  const int n = allocatable_count + (problem.depot == DepotKind::shared ? 1 : 0);
  Case c;
  c.instance.name = "case-s" + std::to_string(seed) + "-n" + std::to_string(n);
  c.instance.waypoints = uniform_points(n, rng);
  auto below = [&rng](int bound) { return static_cast<int>(rng.below(static_cast<std::uint64_t>(bound))); };
  for (int i = 1; i < n; ++i)
    if (rng.uniform() < duplicate_share) c.instance.waypoints.row(i) = c.instance.waypoints.row(below(i));
  if (problem.depot == DepotKind::shared) problem.depot_index = below(n);
  c.instance.starts = problem.depot == DepotKind::starts ? uniform_points(problem.robots, rng) : Points(0, 2);
  c.problem = problem;
  return c;
}

std::vector<int> allocatable_nodes(const ProblemDef& problem, int waypoints) {
  std::vector<int> nodes;
  for (int i = 0; i < waypoints; ++i)
    if (problem.depot != DepotKind::shared || i != problem.depot_index) nodes.push_back(i);
  return nodes;
}

struct Optimum {
  double cost = 0.0;   // the best objective over every allowed labelling
  double total = 0.0;  // the least sum of route lengths among labellings that tie with that cost
};

// Every labelling of the allocatable waypoints to K robots with at least
// min_per_robot each; each route's length by the exact planner (memoised per
// robot and subset, so K·2^n plans instead of K^(n+1)).
Optimum brute_force(const Case& c, const DistanceMatrix& dist) {
  const ProblemDef& problem = c.problem;
  const int waypoints = c.instance.size(), k_count = problem.robots;
  const std::vector<int> nodes = allocatable_nodes(problem, waypoints);
  const int n = static_cast<int>(nodes.size());
  auto planner = make_planner("exact");
  std::vector<std::vector<double>> length(static_cast<std::size_t>(k_count), std::vector<double>(1u << n));
  for (int k = 0; k < k_count; ++k)
    for (unsigned set = 0; set < (1u << n); ++set) {
      std::vector<int> stops;
      for (int i = 0; i < n; ++i)
        if (set >> i & 1) stops.push_back(nodes[i]);
      length[k][set] = planner->plan(dist, stops, tour_ends(problem, waypoints, k)).length;
    }
  // Visits every labelling (a base-K counter) that keeps min_per_robot.
  auto for_each_labelling = [&](auto&& visit) {
    std::vector<int> label(static_cast<std::size_t>(n), 0);
    std::vector<unsigned> sets(static_cast<std::size_t>(k_count));
    std::vector<double> lengths(static_cast<std::size_t>(k_count));
    while (true) {
      std::fill(sets.begin(), sets.end(), 0u);
      for (int i = 0; i < n; ++i) sets[label[i]] |= 1u << i;
      bool ok = true;
      for (int k = 0; k < k_count; ++k) {
        ok = ok && std::popcount(sets[k]) >= problem.min_per_robot;
        lengths[k] = length[k][sets[k]];
      }
      if (ok) visit(lengths);
      int i = 0;
      while (i < n && ++label[i] == k_count) label[i++] = 0;
      if (i == n) break;
    }
  };
  constexpr double inf = std::numeric_limits<double>::infinity();
  Optimum best{inf, inf};
  for_each_labelling([&](const std::vector<double>& l) {
    best.cost = std::min(best.cost, objective_cost(problem.objective, l));
  });
  for_each_labelling([&](const std::vector<double>& l) {
    // A tie as exact-mtsp counts one: within 1e-12 relative. (Real near-ties
    // exist: 3.5e-11 apart in 1 of ~3000 random cases.)
    if (objective_cost(problem.objective, l) <= best.cost * (1 + 1e-12))
      best.total = std::min(best.total, objective_cost(Objective::sum, l));
  });
  return best;
}

double tolerance(double value) { return 1e-9 * std::max(1.0, std::abs(value)); }

// What every plan of exact-mtsp must be, whatever the case: a valid,
// non-degenerate plan whose lengths and cost are those of its routes.
void expect_consistent(const Plan& plan, const Case& c, const DistanceMatrix& dist) {
  const ProblemDef& problem = c.problem;
  const int waypoints = c.instance.size();
  ASSERT_EQ(static_cast<int>(plan.routes.size()), problem.robots);
  ASSERT_EQ(plan.route_lengths.size(), plan.routes.size());
  std::vector<int> seen(static_cast<std::size_t>(waypoints), 0);
  for (int k = 0; k < problem.robots; ++k) {
    EXPECT_GE(static_cast<int>(plan.routes[k].size()), problem.min_per_robot) << "robot " << k;
    for (int stop : plan.routes[k]) {
      ASSERT_GE(stop, 0);
      ASSERT_LT(stop, waypoints);
      ++seen[stop];
    }
    EXPECT_NEAR(plan.route_lengths[k], tour_length(dist, plan.routes[k], tour_ends(problem, waypoints, k)),
                tolerance(plan.route_lengths[k]))
        << "robot " << k;
  }
  for (int i = 0; i < waypoints; ++i)
    EXPECT_EQ(seen[i], problem.depot == DepotKind::shared && i == problem.depot_index ? 0 : 1) << "waypoint " << i;
  EXPECT_DOUBLE_EQ(plan.cost, objective_cost(problem.objective, plan.route_lengths));
  EXPECT_FALSE(plan.degenerate);
}

Plan exact_plan(const Case& c, const DistanceMatrix& dist) {
  return *ExactMtspAllocator().plan(c.instance.waypoints, dist, c.problem, 0);
}

void expect_optimal(const Case& c) {
  SCOPED_TRACE(describe(c));
  const DistanceMatrix dist = plan_distances(c.instance, c.problem, Metric::euclidean);
  const Plan plan = exact_plan(c, dist);
  expect_consistent(plan, c, dist);
  const Optimum optimum = brute_force(c, dist);
  EXPECT_NEAR(plan.cost, optimum.cost, tolerance(optimum.cost));
  // For max, the makespan-optimal plan with the least total length.
  EXPECT_NEAR(objective_cost(Objective::sum, plan.route_lengths), optimum.total, tolerance(optimum.total));
}

std::vector<ProblemDef> every_mode() {
  std::vector<ProblemDef> modes;
  for (Objective objective : {Objective::sum, Objective::max})
    for (DepotKind depot : {DepotKind::none, DepotKind::shared, DepotKind::starts})
      for (bool open : {false, true})
        for (int min_per_robot : {0, 1, 2}) {
          ProblemDef p;
          p.objective = objective;
          p.depot = depot;
          p.open = open;
          p.min_per_robot = min_per_robot;
          modes.push_back(p);
        }
  return modes;
}

}  // namespace

TEST(ExactMtsp, MatchesBruteForceInEveryMode) {
  std::uint64_t seed = 0;
  for (ProblemDef mode : every_mode())
    for (int repeat = 0; repeat < 4; ++repeat, ++seed) {
      Pcg64 rng(derive_seed(1234, seed));
      mode.robots = 1 + static_cast<int>(rng.below(4));  // 1..4
      const int fewest = std::max(mode.robots, mode.robots * mode.min_per_robot);
      const int n = fewest + static_cast<int>(rng.below(static_cast<std::uint64_t>(8 - fewest + 1)));  // ..8
      expect_optimal(random_case(n, mode, seed, repeat == 3 ? 0.4 : 0.0));
    }
}

TEST(ExactMtsp, AsManyWaypointsAsRobots) {
  std::uint64_t seed = 100;
  for (ProblemDef mode : every_mode()) {
    mode.robots = 3 + static_cast<int>(seed % 2);
    if (mode.min_per_robot > 1) continue;
    const Case c = random_case(mode.robots, mode, seed++);
    expect_optimal(c);
    if (mode.min_per_robot == 1) {
      const Plan plan = exact_plan(c, plan_distances(c.instance, c.problem, Metric::euclidean));
      for (const auto& route : plan.routes) EXPECT_EQ(route.size(), 1u) << describe(c);
    }
  }
}

TEST(ExactMtsp, DuplicatePoints) {
  // Every point the same: all routes are 0 long without depots.
  ProblemDef problem;
  problem.robots = 3;
  problem.min_per_robot = 2;
  Case same = random_case(7, problem, 5);
  for (int i = 1; i < 7; ++i) same.instance.waypoints.row(i) = same.instance.waypoints.row(0);
  const DistanceMatrix dist = plan_distances(same.instance, problem, Metric::euclidean);
  const Plan plan = exact_plan(same, dist);
  expect_consistent(plan, same, dist);
  EXPECT_EQ(plan.cost, 0.0);
  expect_optimal(same);
  // Heavy duplication, with a shared depot and with starts.
  for (DepotKind depot : {DepotKind::shared, DepotKind::starts}) {
    problem.depot = depot;
    problem.objective = depot == DepotKind::shared ? Objective::max : Objective::sum;
    expect_optimal(random_case(8, problem, 6, 0.7));
  }
}

TEST(ExactMtsp, RoutesAreOptimalToursOfTheirOwnWaypoints) {
  // The exact planner on the plan's own labels gives the same lengths.
  Router router(make_planner("exact"));
  std::uint64_t seed = 300;
  for (ProblemDef mode : every_mode()) {
    mode.robots = 3;
    const Case c = random_case(12, mode, seed++);
    SCOPED_TRACE(describe(c));
    const DistanceMatrix dist = plan_distances(c.instance, c.problem, Metric::euclidean);
    const Plan plan = exact_plan(c, dist);
    Plan replanned;
    router.route(dist, labels_of(plan, c.instance.size()), c.problem, 0, replanned);
    for (int k = 0; k < 3; ++k)
      EXPECT_NEAR(plan.route_lengths[k], replanned.route_lengths[k], tolerance(replanned.route_lengths[k]));
  }
}

TEST(ExactMtsp, TheEnvironmentScoresTheOptimalAllocationAtTheOptimum) {
  // env.step with the exact planner on exact-mtsp's labels gives R0 equal to
  // the optimum (in unit-square units: the environment normalises).
  std::uint64_t seed = 400;
  for (ProblemDef mode : every_mode()) {
    mode.robots = 3;
    const Case c = random_case(11, mode, seed++);
    SCOPED_TRACE(describe(c));
    const Plan plan = exact_plan(c, plan_distances(c.instance, c.problem, Metric::euclidean));
    EnvDef def;
    def.problem = c.problem;
    def.planner = "exact";
    TaskAllocationEnv env(def, {c.instance});
    const Observation& obs = env.reset(0);
    Labels labels(1, c.instance.size());
    const auto row = labels_of(plan, c.instance.size());
    for (int n = 0; n < c.instance.size(); ++n) labels(0, n) = row[static_cast<std::size_t>(n)];
    const StepResult& result = env.step(labels);
    EXPECT_NEAR(result.r0(0) * obs.info.scales[0], plan.cost, tolerance(plan.cost));
    EXPECT_FALSE(result.degenerate(0));
  }
}

TEST(ExactMtsp, SolveIsNeverWorseThanKmeansAndTwoOpt) {
  std::uint64_t seed = 500;
  for (ProblemDef mode : every_mode()) {
    if (mode.min_per_robot == 0) continue;  // kmeans leaves nobody empty either way
    mode.robots = 2 + static_cast<int>(seed % 3);
    const Case c = random_case(10 + static_cast<int>(seed % 4), mode, seed);
    SCOPED_TRACE(describe(c));
    SolveDef def;
    def.problem = c.problem;
    def.seed = seed++;
    const Solution kmeans = solve(c.instance, def);
    def.allocator = "exact-mtsp";
    const Solution exact = solve(c.instance, def);
    EXPECT_FALSE(kmeans.plan.degenerate);
    EXPECT_LE(exact.plan.cost, kmeans.plan.cost + tolerance(kmeans.plan.cost));
    EXPECT_EQ(exact.labels, labels_of(exact.plan, c.instance.size()));
    expect_consistent(exact.plan, c, plan_distances(c.instance, c.problem, Metric::euclidean));
  }
}

TEST(ExactMtsp, SolveWithTheRegisteredNameBeatsKmeansOnTheCliCase) {
  // `mrta solve --random 12 --robots 3 --allocator exact-mtsp`: the same instance through solve().
  SolveDef def;
  def.problem.robots = 3;
  const Instance instance = uniform_instance(12, 0);
  const Solution kmeans = solve(instance, def);
  def.allocator = "exact-mtsp";
  const Solution exact = solve(instance, def);
  EXPECT_LE(exact.plan.cost, kmeans.plan.cost + tolerance(kmeans.plan.cost));
  EXPECT_EQ(exact.labels.size(), 12u);
  EXPECT_EQ(make_allocator("exact-mtsp")->name(), "exact-mtsp");
}

TEST(ExactMtsp, IsDeterministic) {
  ProblemDef problem;
  problem.robots = 3;
  problem.objective = Objective::max;
  problem.min_per_robot = 0;
  const Case c = random_case(11, problem, 9, 0.3);  // duplicates: many ties
  const DistanceMatrix dist = plan_distances(c.instance, problem, Metric::euclidean);
  const Plan a = exact_plan(c, dist);
  const Plan b = *make_allocator("exact-mtsp")->plan(c.instance.waypoints, dist, problem, 77);
  EXPECT_EQ(a.routes, b.routes);
  EXPECT_EQ(a.route_lengths, b.route_lengths);
}

TEST(ExactMtsp, SixteenWaypointsAreTheLimit) {
  ProblemDef problem;
  problem.robots = 2;
  problem.depot = DepotKind::shared;
  // 17 points with a shared depot: 16 allocatable, solved.
  const Case at_limit = random_case(16, problem, 11);
  const DistanceMatrix dist = plan_distances(at_limit.instance, at_limit.problem, Metric::euclidean);
  expect_consistent(exact_plan(at_limit, dist), at_limit, dist);
  // 17 allocatable: an error naming the limit, free or shared.
  for (DepotKind depot : {DepotKind::none, DepotKind::shared}) {
    problem.depot = depot;
    const Case over = random_case(17, problem, 12);
    const std::string message = test::error_of([&] {
      ExactMtspAllocator().plan(over.instance.waypoints,
                                plan_distances(over.instance, over.problem, Metric::euclidean), over.problem, 0);
    });
    EXPECT_NE(message.find("at most 16"), std::string::npos) << message;
    EXPECT_NE(message.find("got 17"), std::string::npos) << message;
  }
}

TEST(ExactMtsp, RejectsWhatCannotBeSolved) {
  ProblemDef problem;
  problem.robots = 3;
  problem.min_per_robot = 3;
  const Points points = uniform_instance(8, 1).waypoints;
  const DistanceMatrix dist(points);
  EXPECT_NE(test::error_of([&] { ExactMtspAllocator().plan(points, dist, problem, 0); }).find("min_per_robot 3"),
            std::string::npos);
  problem.min_per_robot = 1;
  problem.depot = DepotKind::starts;  // no starts in the matrix
  EXPECT_NE(test::error_of([&] { ExactMtspAllocator().plan(points, dist, problem, 0); }).find("start positions"),
            std::string::npos);
  // allocate() has no starts to plan on, but free depots work through it.
  EXPECT_NE(test::error_of([&] { ExactMtspAllocator().allocate(points, problem, 0); }).find("exact-mtsp"),
            std::string::npos);
  problem.depot = DepotKind::none;
  const auto labels = ExactMtspAllocator().allocate(points, problem, 0);
  EXPECT_EQ(labels, labels_of(*ExactMtspAllocator().plan(points, dist, problem, 0), 8));
}

}  // namespace mrta
