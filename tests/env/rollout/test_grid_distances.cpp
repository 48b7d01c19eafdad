// Obstacle-aware distances: the driven path lengths (grid_distances) and the
// Dijkstra fields for many nodes (field_distances), exact in line of sight,
// within their stated bounds elsewhere, and the same on any number of threads.
#include <gtest/gtest.h>

#include <cmath>

#include "env/rollout/grid.hpp"
#include "test_support.hpp"

namespace mrta::rollout {

namespace {
std::vector<Point> nodes_of(const Scenario& s) {
  std::vector<Point> nodes;
  for (const auto& w : s.waypoints) nodes.push_back({w.x, w.y});
  for (const auto& p : s.starts) nodes.push_back({p.x, p.y});
  return nodes;
}
}  // namespace

TEST(GridDistances, AroundAWallIsTheDetourWithinTheBound) {
  // A 0.4 m wall from the floor to y = 5 between (1, 1) and (9, 1); the gap is above it.
  const Scenario s = parse_scenario(nlohmann::json::parse(R"({"workspace": {"width": 10, "height": 6},
    "obstacles": [{"type": "rectangle", "center": [5, 2.5], "size": [0.4, 5]}],
    "robots": [{"x": 1, "y": 1}], "waypoints": [{"x": 9, "y": 1}]})"), "wall.json");
  const OccupancyGrid grid(s, {0.1, 0.02});
  const DistanceMatrix driven = grid_distances(s, grid, true, "wall.json");
  const DistanceMatrix d = field_distances(grid, nodes_of(s), [](int i) { return std::to_string(i); }, "wall.json");
  // No shorter than a point passing over the wall's top corners (4.8, 5) and
  // (5.2, 5); no longer (beyond the bound) than the path through (4.58, 5.22)
  // and (5.42, 5.22), which keeps the footprint's 0.22 m from both corners.
  const double over_corners = 2 * std::hypot(3.8, 4.0) + 0.4;
  const double clear_of_corners = 2 * std::hypot(3.58, 4.22) + 0.84;
  EXPECT_GT(d(0, 1), over_corners - 0.05);
  EXPECT_LT(d(0, 1), 1.0131 * clear_of_corners + 0.15);
  EXPECT_GT(driven(0, 1), over_corners - 0.05);
  EXPECT_LT(driven(0, 1), clear_of_corners + 0.15);
}

TEST(GridDistances, FieldsAgreeWithTheDrivenPathLengthsOnTheWarehouse) {
  const Scenario s = load_scenario(test::source_file("docs/scenarios/warehouse.json"));
  const OccupancyGrid grid(s, {0.1, 0.02});
  const DistanceMatrix driven = grid_distances(s, grid, true, "warehouse");
  const DistanceMatrix field = field_distances(grid, nodes_of(s), [](int i) { return std::to_string(i); }, "warehouse");
  ASSERT_EQ(field.size(), driven.size());
  double worst = 0.0, sum = 0.0;
  int pairs = 0, exact = 0;
  for (int i = 0; i < field.size(); ++i)
    for (int j = i + 1; j < field.size(); ++j) {
      const double gap = (field(i, j) - driven(i, j)) / driven(i, j);
      worst = std::max(worst, std::abs(gap));
      sum += std::abs(gap);
      exact += field(i, j) == driven(i, j);
      ++pairs;
    }
  // The bound grid.hpp states, and a mean far below it; pairs in sight are equal.
  EXPECT_LE(worst, 0.037) << "mean " << sum / pairs;
  EXPECT_LE(sum / pairs, 0.014);
  EXPECT_GT(exact, 0);
}

TEST(GridDistances, SameOnAnyNumberOfThreads) {
  const Scenario s = load_scenario(test::source_file("docs/scenarios/warehouse.json"));
  const OccupancyGrid grid(s, {0.1, 0.02});
  const std::vector<Point> nodes = nodes_of(s);
  auto label = [](int i) { return std::to_string(i); };
  const DistanceMatrix one = field_distances(grid, nodes, label, "w");
  WorkerPool two(2), three(3);
  for (WorkerPool* pool : {&two, &three}) {
    const DistanceMatrix many = field_distances(grid, nodes, label, "w", pool);
    for (int i = 0; i < one.size(); ++i)
      for (int j = 0; j < one.size(); ++j) ASSERT_EQ(one(i, j), many(i, j));
  }
}

}  // namespace mrta::rollout
