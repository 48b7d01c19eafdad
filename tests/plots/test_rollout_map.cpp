// rollout.svg: a legend row per robot in its colour, every waypoint numbered
// and coloured by its robot, missed waypoints ringed.
#include <gtest/gtest.h>

#include "plots/rollout_map.hpp"
#include "plots/svg.hpp"
#include "plots/svg_testing.hpp"

namespace mrta {

namespace {
bool contains(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }
}  // namespace

TEST(RolloutMap, LegendMapsColoursToRobotsAndWaypointsAreNumbered) {
  const rollout::Scenario scenario = rollout::parse_scenario(nlohmann::json::parse(R"({
    "workspace": {"width": 8, "height": 4},
    "obstacles": [{"type": "circle", "center": [4, 2], "radius": 0.5}],
    "robots": [{"x": 1, "y": 1}, {"x": 7, "y": 1}],
    "waypoints": [{"x": 2, "y": 3, "heading_deg": 90}, {"x": 6, "y": 3}, {"x": 4, "y": 3.5}]})"), "test.json");
  rollout::Report report;
  report.scenario = "test";
  report.robots.resize(2);
  report.robots[0].planned = {0, 2};
  report.robots[0].visited = {0};
  report.robots[0].missed = {2};
  report.robots[0].trajectory = {{1, 1}, {2, 3}};
  report.robots[0].distance_m = 2.24;
  report.robots[1].planned = {1};
  report.robots[1].visited = {1};
  report.robots[1].completion_s = 30.5;
  report.robots[1].trajectory = {{7, 1}, {6, 3}};
  const std::string svg = plots::rollout_svg(scenario, report);
  EXPECT_TRUE(test::well_formed_svg(svg));
  EXPECT_EQ(test::count_of(svg, "class=\"legend\""), 2u);
  // Each legend row holds its robot's colour and what it did.
  const auto row0 = svg.find("robot 0: 1/2 waypoints, 2.2 m"), row1 = svg.find("robot 1: 1/1 waypoints");
  ASSERT_NE(row0, std::string::npos);
  ASSERT_NE(row1, std::string::npos);
  EXPECT_NE(svg.rfind(plots::robot_colour(0), row0), std::string::npos);
  EXPECT_GT(svg.rfind(plots::robot_colour(1), row1), row0);
  EXPECT_TRUE(contains(svg, "done at 30.5 s"));
  EXPECT_TRUE(contains(svg, "not done"));
  EXPECT_EQ(test::count_of(svg, "class=\"waypoint-number\""), 3u);
  EXPECT_TRUE(contains(svg, "waypoint 2 (robot 0)"));
  EXPECT_EQ(test::count_of(svg, "class=\"missed\""), 1u);
  EXPECT_TRUE(contains(svg, "id=\"obstacles\""));
}

}  // namespace mrta
