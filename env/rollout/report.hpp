// What a fleet rollout observed (env/rollout/rollout.hpp): contacts, legs
// abandoned, each robot's visits, times and distances, the paths it planned
// and drove, and the control trace; with its JSON and CSV forms.
#pragma once

#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "env/rollout/grid.hpp"
#include "env/rollout/legs.hpp"
#include "env/rollout/scenario.hpp"

namespace mrta::rollout {

struct Contact {
  double time_s = 0.0;
  int robot = 0;
  std::string with;  // "robot", "obstacle" or "wall"
  int other = -1;    // the other robot or the obstacle index (-1 for a wall)
  double x = 0.0, y = 0.0;  // the robot's centre when the contact began, m
};

// A leg the robot abandoned, and where it was when it gave up.
struct Stop {
  int robot = 0;
  LegKind leg = LegKind::visit;
  int waypoint = -1;  // the leg's target waypoint; -1: the return to its start
  double time_s = 0.0;
  double x = 0.0, y = 0.0;
  std::string reason;  // "no path on the grid", "stuck", "time limit"
};

struct TraceRow {
  double time_s;
  int robot;
  double x, y, yaw, v, omega;
};

struct RobotReport {
  std::vector<int> planned;       // the order asked of the robot (a free tour rotated to its entry, or reversed)
  std::vector<Leg> legs;          // what it was asked to drive, in order (robot_legs)
  std::vector<int> visited;       // planned waypoints, in the order first visited (observed every physics step)
  std::vector<int> missed;        // planned, never visited, in planned order
  std::vector<int> out_of_order;  // visited before some waypoint planned ahead of it that was visited later
  bool completed = false;         // every leg done (abandoned ones count as done)
  std::optional<double> completion_s;  // when the last leg ended; none if the time limit struck
  double distance_m = 0.0;        // driven
  Pose final_pose;
  std::vector<std::vector<Point>> paths;  // global paths planned, one per leg driven, for the picture
  std::vector<Point> trajectory;          // driven, sampled every control step
};

struct Report {
  std::string scenario;
  std::vector<Contact> collisions;
  double min_separation_m = 0.0;  // smallest gap between two footprints on the floor (edge to edge), m; 0 with one robot
  double makespan_s = 0.0;        // the latest completion (or the simulated time, if some robot did not finish)
  double simulated_s = 0.0;
  double time_limit_s = 0.0;
  bool time_limit_reached = false;
  bool all_visited = false;        // every robot visited every planned waypoint
  std::vector<RobotReport> robots;
  std::vector<Stop> stops;
  std::vector<TraceRow> trace;
};

// Fills `robot.missed` and `robot.out_of_order` from its `planned` and
// `visited` lists, once the rollout is over.
void settle_visits(RobotReport& robot);

// The report as JSON (`mrta rollout --json`, fields in docs/fleet.md; a leg is
// {"leg": "visit"|"depot"|"close"|"start", "waypoint": index or "start"}) and
// the trace as CSV (time_s,robot,x,y,yaw,v,omega).
nlohmann::json to_json(const Report& report);
std::string trace_csv(const Report& report);

}  // namespace mrta::rollout
