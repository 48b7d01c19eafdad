// The route map: a tour per robot, numbered waypoints, depots and starts; on a
// scenario's map, its obstacles and the driven paths instead of straight legs.
#include <gtest/gtest.h>

#include "env/generators.hpp"
#include "plots/route_map.hpp"
#include "plots/svg_testing.hpp"

namespace mrta {

namespace {
using test::count_of;
bool contains(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

Plan plan_of(std::vector<std::vector<int>> routes) {
  Plan plan;
  for (const auto& route : routes) plan.route_lengths.push_back(static_cast<double>(route.size()));
  plan.routes = std::move(routes);
  plan.cost = 10;
  return plan;
}
}  // namespace

TEST(RouteMap, DrawsATourPerRobotAndNumbersTheWaypoints) {
  const Instance instance = uniform_instance(9, 1);
  ProblemDef problem;
  problem.robots = 3;
  const std::string svg = plots::route_map_svg(instance, problem, plan_of({{0, 1, 2}, {3, 4, 5, 6}, {7, 8}}), "t");
  EXPECT_TRUE(test::well_formed_svg(svg));
  EXPECT_EQ(count_of(svg, "class=\"tour\""), 3u);
  EXPECT_EQ(count_of(svg, "class=\"waypoint-number\""), 9u);
  EXPECT_FALSE(contains(svg, "id=\"obstacles\""));
  for (const char* label : {"robot 0: 3 pts", "robot 1: 4 pts", "robot 2: 2 pts", "total 10.00"})
    EXPECT_TRUE(contains(svg, label)) << label;
  // Many waypoints: no numbers, they would hide the map.
  const Instance large = uniform_instance(100, 1);
  std::vector<int> all(100);
  for (int i = 0; i < 100; ++i) all[static_cast<std::size_t>(i)] = i;
  problem.robots = 1;
  EXPECT_FALSE(contains(plots::route_map_svg(large, problem, plan_of({all}), "t"), "waypoint-number"));
}

TEST(RouteMap, OnAScenarioDrawsTheMapAndTheDrivenPaths) {
  const rollout::Scenario scenario = rollout::parse_scenario(nlohmann::json::parse(R"({
    "workspace": {"width": 10, "height": 6},
    "obstacles": [{"type": "rectangle", "center": [5, 3], "size": [1, 4]}, {"type": "circle", "center": [8, 5], "radius": 0.4}],
    "robots": [{"x": 1, "y": 1}],
    "waypoints": [{"x": 2, "y": 3}, {"x": 8, "y": 3}]})"), "test.json");
  const Instance instance = rollout::to_instance(scenario);
  ProblemDef problem;
  problem.robots = 1;
  problem.depot = DepotKind::starts;
  plots::RouteBackdrop backdrop{&scenario, {{{1, 1}, {2, 3}, {5, 5.4}, {8, 3}, {5, 0.6}, {1, 1}}}};
  const std::string svg = plots::route_map_svg(instance, problem, plan_of({{0, 1}}), "t", backdrop);
  EXPECT_TRUE(test::well_formed_svg(svg));
  EXPECT_TRUE(contains(svg, "id=\"obstacles\""));
  EXPECT_TRUE(contains(svg, "class=\"workspace\""));
  EXPECT_EQ(count_of(svg, "class=\"driven-path\""), 1u);
  EXPECT_EQ(count_of(svg, "class=\"tour\""), 0u);
  EXPECT_TRUE(contains(svg, "start of robot 0"));
  EXPECT_TRUE(contains(svg, "grey: obstacles"));
  // The workspace keeps its aspect: 600 px across its 10 m, so 360 px for its 6 m.
  EXPECT_TRUE(contains(svg, "width=\"600.0\" height=\"360.0\""));
}

}  // namespace mrta
