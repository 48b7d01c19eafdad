// A rollout scenario: a rectangular workspace in metres with static obstacles,
// robot start poses, waypoints (with an optional heading required on arrival)
// and the robot model. Read from JSON (docs/fleet.md gives the schema):
//
//   {"name": "...", "workspace": {"width": 20, "height": 14},
//    "robot": {"radius": 0.2, "max_linear_speed": 0.26, ...},        // all optional
//    "obstacles": [{"type": "rectangle", "center": [x, y], "size": [w, h], "angle_deg": 0},
//                  {"type": "circle", "center": [x, y], "radius": r}],
//    "robots": [{"x": 1, "y": 1, "yaw_deg": 90}],
//    "waypoints": [{"x": 3, "y": 4, "heading_deg": 0}, {"x": 5, "y": 4}]}
//
// Coordinates: x east, y north, origin at the workspace's lower-left corner;
// angles counter-clockwise from east (degrees in the file, radians in [-π, π]
// in memory). Every number is finite and within ±max_scenario_number.
#pragma once

#include <filesystem>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "env/instance.hpp"

namespace mrta::rollout {

// The largest magnitude of any number in a scenario file (metres, m/s, degrees):
// the rollout computes in Box2D's float, whose precision this keeps usable.
inline constexpr double max_scenario_number = 1e6;

// Differential-drive limits; the defaults are the Husarion ROSbot 2 Pro's (the paper's robots).
struct RobotModel {
  double radius = 0.2;              // m, circular footprint
  double max_linear_speed = 0.26;   // m/s (forward only)
  double max_angular_speed = 1.0;   // rad/s
  double max_linear_accel = 2.5;    // m/s²
  double max_angular_accel = 3.2;   // rad/s²
};

struct Obstacle {
  enum class Shape { rectangle, circle };
  Shape shape = Shape::rectangle;
  double x = 0.0, y = 0.0;           // centre, m
  double width = 0.0, height = 0.0;  // rectangle: side lengths before rotation, m
  double angle = 0.0;                // rectangle: rotation about its centre, rad
  double radius = 0.0;               // circle, m

  // Signed distance from (px, py) to the obstacle's boundary: negative inside, m.
  double signed_distance(double px, double py) const;
};

struct Pose {
  double x = 0.0, y = 0.0;  // m
  double yaw = 0.0;         // rad
};

struct Waypoint {
  double x = 0.0, y = 0.0;         // m
  std::optional<double> heading;   // rad, required on arrival
};

struct Scenario {
  std::string name;
  double width = 0.0, height = 0.0;  // workspace, m
  std::vector<Obstacle> obstacles;
  std::vector<Pose> starts;          // one per robot
  std::vector<Waypoint> waypoints;
  RobotModel robot;

  // Distance from (px, py) to the nearest obstacle or workspace wall (negative inside one), m.
  double clearance(double px, double py) const;
};

// Parses and validates; every problem is an mrta::Error "<source>: <problem>":
// missing or mistyped fields, unknown keys or obstacle types, non-finite numbers,
// non-positive sizes or limits, robots or waypoints outside the workspace or
// inside an obstacle, a robot's footprint overlapping a wall or an obstacle,
// and robots starting closer than two footprint radii.
Scenario parse_scenario(const nlohmann::json& document, const std::string& source);
Scenario load_scenario(const std::filesystem::path& path);

// The waypoints as an instance (named after the scenario), with the robots' starts as docks.
Instance to_instance(const Scenario& scenario);

}  // namespace mrta::rollout
