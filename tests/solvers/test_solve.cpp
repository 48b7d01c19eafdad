// solve(): what the allocator is shown (SolveDef::frame) and given distances.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "env/error.hpp"
#include "env/generators.hpp"
#include "env/rng.hpp"
#include "solvers/allocator.hpp"
#include "solvers/solve.hpp"

namespace mrta {

namespace {
// Sends waypoint i to robot i mod K and remembers the points it was shown.
class RecordingAllocator final : public Allocator {
 public:
  std::string_view name() const override { return "recording"; }
  std::vector<int> allocate(const Points& points, const ProblemDef& problem, std::uint64_t) override {
    seen = points;
    std::vector<int> labels(static_cast<std::size_t>(points.rows()));
    for (std::size_t i = 0; i < labels.size(); ++i) labels[i] = static_cast<int>(i) % problem.robots;
    return labels;
  }
  Points seen;
};

Instance four_points() {
  Instance instance;
  instance.name = "four";
  instance.waypoints = Points(4, 2);
  instance.waypoints << 2, 1, 4, 1, 2, 3, 4, 3;
  return instance;
}
}  // namespace

TEST(Solve, AllocatorSeesTheFittedUnitSquareOrTheGivenFrame) {
  SolveDef def;
  def.problem.robots = 2;
  RecordingAllocator recorder;
  solve(four_points(), def, recorder);
  // Fitted: the minimum at the origin, the 2 m extent as the unit.
  EXPECT_EQ(recorder.seen.row(3), Eigen::RowVector2d(1, 1));

  def.frame = Normalisation{};
  def.frame->scale = 20.0;  // a 20 m workspace from its corner
  const Solution s = solve(four_points(), def, recorder);
  EXPECT_EQ(recorder.seen.row(0), Eigen::RowVector2d(0.1, 0.05));
  EXPECT_EQ(recorder.seen.row(3), Eigen::RowVector2d(0.2, 0.15));
  // Costs stay in the instance's units whatever the frame.
  EXPECT_DOUBLE_EQ(s.plan.route_lengths[0], 4.0);  // (2, 1) and (2, 3), there and back
}

TEST(Solve, GivenDistancesOfTheWrongSizeAreAnErrorNamingTheInstance) {
  SolveDef def;
  def.problem.robots = 2;
  RecordingAllocator recorder;
  const DistanceMatrix three(Points::Zero(3, 2));
  EXPECT_THROW(solve(four_points(), def, recorder, three), Error);
  const Solution s = solve(four_points(), def, recorder, DistanceMatrix::from_entries(4, std::vector<double>(16, 0.0), "zeros"));
  EXPECT_EQ(s.plan.cost, 0.0);
}

}  // namespace mrta

namespace mrta {

// At the edge of the accepted range (|x| = 1e150, docs/input-limits.md) every
// planner and allocator still returns a plan that visits each waypoint once,
// at a finite cost: beyond it coordinates are refused, so no planner ever sees
// the overflowed distances that once made `exact` repeat waypoints and `search`
// index out of bounds.
TEST(Solve, EveryPlannerAndAllocatorWorksAtTheEdgeOfTheRange) {
  Pcg64 rng(5);
  Instance instance;
  instance.name = "edge";
  instance.waypoints.resize(12, 2);
  for (int i = 0; i < 12; ++i)
    for (int c = 0; c < 2; ++c) instance.waypoints(i, c) = (2 * rng.uniform() - 1) * 1e150;
  instance.starts.resize(3, 2);
  instance.starts << 1e150, 1e150, -1e150, 0, 0, -1e150;
  for (const char* allocator : {"kmeans", "random", "spectral", "mincut", "single-link", "search", "exact-mtsp"})
    for (const char* planner : {"two-opt", "exact", "ils", "nearest"}) {
      SolveDef def;
      def.allocator = allocator;
      def.planner = planner;
      def.problem.robots = 3;
      def.problem.depot = DepotKind::starts;
      const Solution s = solve(instance, def);
      std::vector<int> seen(12, 0);
      for (const auto& route : s.plan.routes)
        for (const int w : route) ++seen[static_cast<std::size_t>(w)];
      EXPECT_EQ(seen, std::vector<int>(12, 1)) << allocator << " + " << planner;
      EXPECT_TRUE(std::isfinite(s.plan.cost)) << allocator << " + " << planner;
      EXPECT_GT(s.plan.cost, 1e150) << allocator << " + " << planner;
    }
}

}  // namespace mrta

namespace mrta {

namespace {
// Every allocatable waypoint in exactly one route, every route length its
// tour's, the cost their sum: what a plan of any size must satisfy.
void expect_whole_plan(const Instance& instance, const ProblemDef& problem, const Solution& s) {
  const DistanceMatrix dist = plan_distances(instance, problem, Metric::euclidean);
  std::vector<int> seen(static_cast<std::size_t>(instance.size()), 0);
  double total = 0.0;
  ASSERT_EQ(s.plan.routes.size(), static_cast<std::size_t>(problem.robots));
  for (int k = 0; k < problem.robots; ++k) {
    const auto& route = s.plan.routes[static_cast<std::size_t>(k)];
    for (const int w : route) ++seen[static_cast<std::size_t>(w)];
    EXPECT_EQ(s.plan.route_lengths[static_cast<std::size_t>(k)],
              tour_length(dist, route, tour_ends(problem, instance.size(), k)));
    total += s.plan.route_lengths[static_cast<std::size_t>(k)];
  }
  std::vector<int> once(static_cast<std::size_t>(instance.size()), 1);
  if (problem.depot == DepotKind::shared) once[static_cast<std::size_t>(problem.depot_index)] = 0;
  EXPECT_EQ(seen, once);
  EXPECT_DOUBLE_EQ(s.plan.cost, total);
  EXPECT_FALSE(s.plan.degenerate);
  EXPECT_GT(s.seconds, 0.0);
}
}  // namespace

// Thousands of waypoints per robot: distances computed on the fly and tours
// planned sparsely (KdTree neighbour lists), in every depot mode.
TEST(Solve, LargeInstancesGiveWholePlansInEveryDepotMode) {
  Instance instance = uniform_instance(7000, 3);
  instance.starts = uniform_instance(3, 4).waypoints;
  for (int mode = 0; mode < 4; ++mode) {
    SolveDef def;
    def.problem.robots = 3;
    if (mode == 1) def.problem.depot = DepotKind::shared, def.problem.depot_index = 17;
    if (mode == 2) def.problem.depot = DepotKind::starts;
    def.problem.open = mode == 3;
    SCOPED_TRACE("mode " + std::to_string(mode));
    expect_whole_plan(instance, def.problem, solve(instance, def));
  }
}

// The dense matrix stopped at 30,000 points (7.2 GB); distances from
// coordinates now have no such cap.
TEST(Solve, AboveTheOldDenseCap) {
  const Instance instance = uniform_instance(30'001, 1);
  SolveDef def;
  def.problem.robots = 10;
  expect_whole_plan(instance, def.problem, solve(instance, def));
}

}  // namespace mrta
