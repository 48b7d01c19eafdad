// Rollout scenarios: parsing and validation (errors name the file and the
// problem), the occupancy grid, A* paths and obstacle-aware distances.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>

#include "env/rollout/grid.hpp"
#include "env/rollout/scenario.hpp"
#include "test_support.hpp"

namespace mrta::rollout {

namespace {
using test::error_of;

const char* empty_room = R"({"workspace": {"width": 10, "height": 6},
  "robots": [{"x": 1, "y": 1}], "waypoints": [{"x": 9, "y": 5}, {"x": 2, "y": 5, "heading_deg": 90}]})";

// A wall across the room with a gap near the top.
const char* walled_room = R"({"workspace": {"width": 10, "height": 6},
  "obstacles": [{"type": "rectangle", "center": [5, 2.5], "size": [0.4, 5]}],
  "robots": [{"x": 1, "y": 1}], "waypoints": [{"x": 9, "y": 1}]})";

Scenario scenario_of(const char* text) { return parse_scenario(nlohmann::json::parse(text), "test.json"); }

}  // namespace

TEST(Scenario, ParsesDefaultsAndAngles) {
  const Scenario s = scenario_of(empty_room);
  EXPECT_EQ(s.width, 10);
  EXPECT_EQ(s.starts.size(), 1u);
  ASSERT_EQ(s.waypoints.size(), 2u);
  EXPECT_FALSE(s.waypoints[0].heading);
  EXPECT_NEAR(*s.waypoints[1].heading, M_PI / 2, 1e-12);
  EXPECT_EQ(s.robot.max_linear_speed, 0.26);
  EXPECT_EQ(s.robot.max_angular_speed, 1.0);
  EXPECT_EQ(s.robot.max_linear_accel, 2.5);
  EXPECT_EQ(s.robot.max_angular_accel, 3.2);
}

TEST(Scenario, RotatedRectangleAndCircleDistances) {
  Obstacle r;
  r.width = 2;
  r.height = 1;
  r.angle = M_PI / 2;  // now 1 wide, 2 tall
  EXPECT_NEAR(r.signed_distance(0, 1.5), 0.5, 1e-12);
  EXPECT_NEAR(r.signed_distance(1.5, 0), 1.0, 1e-12);
  EXPECT_NEAR(r.signed_distance(0, 0), -0.5, 1e-12);
  Obstacle c;
  c.shape = Obstacle::Shape::circle;
  c.radius = 1;
  EXPECT_NEAR(c.signed_distance(3, 0), 2.0, 1e-12);
}

TEST(Scenario, BadFilesNameTheFileAndTheProblem) {
  auto error = [](const std::string& text) {
    return error_of([&] { parse_scenario(nlohmann::json::parse(text), "bad.json"); });
  };
  const std::string base = R"("workspace": {"width": 10, "height": 6}, "robots": [{"x": 1, "y": 1}])";
  EXPECT_NE(error("{" + base + "}").find("bad.json: missing \"waypoints\""), std::string::npos);
  EXPECT_NE(error(R"({"robots": [], "waypoints": []})").find("missing \"workspace\""), std::string::npos);
  EXPECT_NE(error(R"({"workspace": {"width": -1, "height": 6}, "robots": [{"x": 1, "y": 1}], "waypoints": [{"x": 2, "y": 2}]})")
                .find("workspace: \"width\" must be positive"),
            std::string::npos);
  EXPECT_NE(error("{" + base + R"(, "waypoints": [{"x": 2}]})").find("waypoints[0]: missing \"y\""), std::string::npos);
  EXPECT_NE(error("{" + base + R"(, "waypoints": [{"x": 2, "y": "a"}]})").find("\"y\" must be a number"),
            std::string::npos);
  EXPECT_NE(error("{" + base + R"(, "waypoints": [{"x": 20, "y": 2}]})").find("outside the 10 x 6 m workspace"),
            std::string::npos);
  EXPECT_NE(error("{" + base + R"(, "obstacles": [{"type": "circle", "center": [2, 2], "radius": 0.5}], "waypoints": [{"x": 2, "y": 2.1}]})")
                .find("waypoints[0]: (2, 2.1) is inside obstacles[0]"),
            std::string::npos);
  EXPECT_NE(error("{" + base + R"(, "obstacles": [{"type": "triangle", "center": [2, 2]}], "waypoints": [{"x": 5, "y": 5}]})")
                .find("obstacles[0]: unknown obstacle type \"triangle\""),
            std::string::npos);
  EXPECT_NE(error("{" + base + R"(, "obstacles": [{"type": "rectangle", "center": [2, 2], "size": [0, 1]}], "waypoints": [{"x": 5, "y": 5}]})")
                .find("\"size\" must be positive"),
            std::string::npos);
  EXPECT_NE(error(R"({"workspace": {"width": 10, "height": 6}, "robots": [{"x": 1, "y": 1}, {"x": 1.2, "y": 1}], "waypoints": [{"x": 5, "y": 5}]})")
                .find("robots[1]: starts closer than two footprint radii to robots[0]"),
            std::string::npos);
  EXPECT_NE(error(R"({"workspace": {"width": 10, "height": 6}, "robots": [{"x": 1, "y": 0.15}], "waypoints": [{"x": 5, "y": 5}]})")
                .find("robots[0]: the footprint at (1, 0.15) (radius 0.2 m) overlaps a wall or an obstacle: only 0.150 m clear"),
            std::string::npos);
  EXPECT_NE(error("{" + base + R"(, "waypoints": [{"x": 5, "y": 5, "heding_deg": 3}]})").find("unknown field \"heding_deg\""),
            std::string::npos);
}

TEST(Scenario, MalformedAndNanFilesAreErrorsNamingTheFile) {
  const auto dir = test::scratch_dir("scenario-bad");
  const auto path = dir / "nan.json";
  std::ofstream(path) << R"({"workspace": {"width": NaN, "height": 6}})";
  EXPECT_NE(error_of([&] { load_scenario(path); }).find(path.string() + ": invalid JSON"), std::string::npos);
  const auto huge = dir / "huge.json";
  std::ofstream(huge) << R"({"workspace": {"width": 1e999, "height": 6}, "robots": [{"x": 1, "y": 1}], "waypoints": [{"x": 2, "y": 2}]})";
  EXPECT_NE(error_of([&] { load_scenario(huge); }).find(huge.string()), std::string::npos);
}

// A yaw of 1e41 degrees once reached Box2D as an infinite float angle (an assertion abort):
// angles are now bounded like every number, and reduced to [-π, π].
TEST(Scenario, AnglesAreReducedAndNumbersBoundedForBox2D) {
  const Scenario s = scenario_of(R"({"workspace": {"width": 10, "height": 6},
    "obstacles": [{"type": "rectangle", "center": [5, 3], "size": [1, 1], "angle_deg": 720}],
    "robots": [{"x": 1, "y": 1, "yaw_deg": 99990}, {"x": 1, "y": 4, "yaw_deg": -270}],
    "waypoints": [{"x": 9, "y": 5, "heading_deg": 450}]})");
  EXPECT_NEAR(s.starts[0].yaw, -M_PI / 2, 1e-9);  // 99990° = 277 turns + 270°
  EXPECT_NEAR(s.starts[1].yaw, M_PI / 2, 1e-12);
  EXPECT_NEAR(*s.waypoints[0].heading, M_PI / 2, 1e-12);
  EXPECT_NEAR(s.obstacles[0].angle, 0.0, 1e-12);

  auto error = [](const std::string& text) {
    return error_of([&] { parse_scenario(nlohmann::json::parse(text), "big.json"); });
  };
  EXPECT_EQ(error(R"({"workspace": {"width": 1e7, "height": 6}, "robots": [{"x": 1, "y": 1}], "waypoints": [{"x": 2, "y": 2}]})"),
            "big.json: workspace: \"width\" is 1e+07, outside ±1e+06");
  EXPECT_EQ(error(R"({"workspace": {"width": 10, "height": 6}, "robots": [{"x": 1, "y": 1, "yaw_deg": 1e41}], "waypoints": [{"x": 2, "y": 2}]})"),
            "big.json: robots[0]: \"yaw_deg\" is 1e+41, outside ±1e+06");
  EXPECT_EQ(error(R"({"workspace": {"width": 10, "height": 6}, "robot": {"max_linear_speed": 1e39}, "robots": [{"x": 1, "y": 1}], "waypoints": [{"x": 2, "y": 2}]})"),
            "big.json: robot: \"max_linear_speed\" is 1e+39, outside ±1e+06");
  EXPECT_EQ(error(R"({"workspace": {"width": 10, "height": 6}, "obstacles": [{"type": "circle", "center": [2, 1e200], "radius": 1}], "robots": [{"x": 1, "y": 1}], "waypoints": [{"x": 2, "y": 2}]})"),
            "big.json: obstacles[0]: \"center\" is 1e+200, outside ±1e+06");
  EXPECT_EQ(error(R"({"name": ")" + std::string(500, 's') + R"(", "workspace": {"width": 10, "height": 6}, "robots": [{"x": 1, "y": 1}], "waypoints": [{"x": 2, "y": 2}]})"),
            "big.json: \"name\" is 500 bytes long, more than 200");
  // A value in a message is quoted briefly, never dumped whole.
  EXPECT_EQ(error(R"({"workspace": {"width": [[[[1]]]], "height": 6}, "robots": [{"x": 1, "y": 1}], "waypoints": [{"x": 2, "y": 2}]})"),
            "big.json: workspace: \"width\" must be a number, got an array of 1");
}

TEST(Grid, InflatesObstaclesAndWallsByTheFootprint) {
  const Scenario s = scenario_of(walled_room);
  const OccupancyGrid grid(s, {0.1, 0.02});
  EXPECT_EQ(grid.cols(), 100);
  EXPECT_EQ(grid.rows(), 60);
  EXPECT_TRUE(grid.blocked(grid.col_of(5.0), grid.row_of(2.0)));   // in the wall
  EXPECT_TRUE(grid.blocked(grid.col_of(5.35), grid.row_of(2.0)));  // within 0.2 m + margin of it
  EXPECT_FALSE(grid.blocked(grid.col_of(5.5), grid.row_of(2.0)));
  EXPECT_TRUE(grid.blocked(grid.col_of(0.05), grid.row_of(3.0)));  // against the west wall
  EXPECT_FALSE(grid.blocked(grid.col_of(5.0), grid.row_of(5.5)));  // the gap
}

TEST(Grid, AStarPathAvoidsObstacles) {
  const Scenario s = scenario_of(walled_room);
  const OccupancyGrid grid(s, {0.1, 0.02});
  const auto path = grid.path({1, 1}, {9, 1});
  ASSERT_TRUE(path);
  // Every segment keeps the footprint off the wall (checked densely against the geometry).
  for (std::size_t i = 1; i < path->size(); ++i)
    for (int t = 0; t <= 100; ++t) {
      const Point a = (*path)[i - 1], b = (*path)[i];
      const double x = a.x + (b.x - a.x) * t / 100.0, y = a.y + (b.y - a.y) * t / 100.0;
      EXPECT_GT(s.clearance(x, y), s.robot.radius - 0.08) << x << "," << y;
    }
  // Through the gap: round the wall's top end (y = 5, plus the footprint) and back down.
  EXPECT_GT(path_length(*path), 2 * std::hypot(4.0, 4.2));
  EXPECT_LT(path_length(*path), 2 * std::hypot(4.0, 4.2) + 0.6);
}

TEST(Grid, NoPathIsReported) {
  const Scenario s = scenario_of(R"({"workspace": {"width": 10, "height": 6},
    "obstacles": [{"type": "rectangle", "center": [5, 3], "size": [0.4, 6]}],
    "robots": [{"x": 1, "y": 1}], "waypoints": [{"x": 9, "y": 1}]})");
  const OccupancyGrid grid(s, {0.1, 0.02});
  EXPECT_FALSE(grid.path({1, 1}, {9, 1}));
  EXPECT_NE(error_of([&] { grid_distances(s, grid, true, "walled.json"); })
                .find("walled.json: no path on the 0.1 m grid between waypoint 0 and robot 0's start"),
            std::string::npos);
}

// On a 0.4 m grid the cell of a dock 0.21 m from the west wall has its centre
// within the footprint (0.2 m) plus margin (0.02 m) of the wall: it is blocked.
constexpr const char* dock_by_the_wall = R"({"workspace": {"width": 6, "height": 3},
  "robots": [{"x": 0.21, "y": 1.5, "yaw_deg": 0}], "waypoints": [{"x": 3, "y": 1.5}, {"x": 5, "y": 2}]})";

TEST(Grid, ADockInABlockedCellIsLeftAndReachedByItsNearestFreeCell) {
  const Scenario s = scenario_of(dock_by_the_wall);
  const OccupancyGrid grid(s, {0.4, 0.02});
  const Point dock{0.21, 1.5}, waypoint{3, 1.5};
  ASSERT_FALSE(grid.free_at(dock));
  const auto out = grid.path(dock, waypoint), back = grid.path(waypoint, dock);
  ASSERT_TRUE(out);
  ASSERT_TRUE(back);
  EXPECT_DOUBLE_EQ(back->back().x, dock.x);  // the path ends at the dock itself
  EXPECT_DOUBLE_EQ(back->back().y, dock.y);
  EXPECT_NEAR(path_length(*back), path_length(*out), 1e-9);
  EXPECT_GE(path_length(*back), 3 - 0.21);
  // Every distance from and to the dock is finite, the same both ways, and never below the straight line.
  for (const DistanceMatrix& d : {grid_distances(s, grid, true, "dock.json"),
                                  field_distances(grid, {{3, 1.5}, {5, 2}, dock}, [](int i) { return std::to_string(i); },
                                                  "dock.json")}) {
    ASSERT_EQ(d.size(), 3);
    EXPECT_GE(d(0, 2), 3 - 0.21);
    EXPECT_LT(d(0, 2), 3 - 0.21 + 0.5);
    EXPECT_EQ(d(0, 2), d(2, 0));
  }
}

TEST(GridDistances, EqualEuclideanOnAnEmptyMapAndNeverBelowIt) {
  const Scenario empty = scenario_of(empty_room);
  const OccupancyGrid grid(empty, {0.1, 0.02});
  const DistanceMatrix d = grid_distances(empty, grid, true, "empty");
  ASSERT_EQ(d.size(), 3);
  const double pts[3][2] = {{9, 5}, {2, 5}, {1, 1}};
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      EXPECT_NEAR(d(i, j), std::hypot(pts[i][0] - pts[j][0], pts[i][1] - pts[j][1]), 0.1) << i << "-" << j;

  const Scenario warehouse = load_scenario(test::source_file("docs/scenarios/warehouse.json"));
  const OccupancyGrid wgrid(warehouse, {0.1, 0.02});
  const DistanceMatrix w = grid_distances(warehouse, wgrid, true, "warehouse");
  ASSERT_EQ(w.size(), 17 + 3);
  const Instance instance = to_instance(warehouse);
  bool some_longer = false;
  for (int i = 0; i < w.size(); ++i)
    for (int j = 0; j < w.size(); ++j) {
      auto p = [&](int k) { return k < 17 ? Eigen::RowVector2d(instance.waypoints.row(k)) : Eigen::RowVector2d(instance.starts.row(k - 17)); };
      const double e = (p(i) - p(j)).norm();
      EXPECT_GE(w(i, j), e - 1e-9);
      EXPECT_EQ(w(i, j), w(j, i));
      some_longer |= w(i, j) > e + 1.0;
    }
  EXPECT_TRUE(some_longer);  // the two faces of a rack are far apart on foot
  EXPECT_GT(w(0, 1), 2.6 + 2.0);
}

TEST(GridDistances, DistanceMatrixFromEntriesChecksItsInput) {
  const DistanceMatrix d = DistanceMatrix::from_entries(2, {0, 3.5, 3.5, 0}, "m");
  EXPECT_EQ(d.size(), 2);
  EXPECT_EQ(d(0, 1), 3.5);
  EXPECT_NE(error_of([] { DistanceMatrix::from_entries(2, {0, 1, 2}, "m"); }).find("m: expected 2x2 distances"),
            std::string::npos);
  EXPECT_NE(error_of([] { DistanceMatrix::from_entries(2, {0, 1, 2, 0}, "m"); }).find("symmetric"), std::string::npos);
  EXPECT_NE(error_of([] { DistanceMatrix::from_entries(2, {0, NAN, NAN, 0}, "m"); }).find("finite"), std::string::npos);
  EXPECT_NE(error_of([] { DistanceMatrix::from_entries(1, {1}, "m"); }).find("diagonal"), std::string::npos);
}

TEST(Scenario, ShippedWarehouseIsOurOwnLayout) {
  const auto document = nlohmann::json::parse(std::ifstream(test::source_file("docs/scenarios/warehouse.json")));
  EXPECT_NE(document["note"].get<std::string>().find("Our own layout"), std::string::npos);
  const Scenario s = load_scenario(test::source_file("docs/scenarios/warehouse.json"));
  EXPECT_EQ(s.waypoints.size(), 17u);
  EXPECT_EQ(s.starts.size(), 3u);
  int racks = 0;
  for (const auto& o : s.obstacles) racks += o.shape == Obstacle::Shape::rectangle && o.width == 3.0;
  EXPECT_EQ(racks, 8);
  for (const auto& w : s.waypoints) EXPECT_TRUE(w.heading);
  EXPECT_NEAR(*s.waypoints[16].heading, M_PI / 2, 1e-12);  // the entrance faces north
}

}  // namespace mrta::rollout
