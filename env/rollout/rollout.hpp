// The fleet rollout: a plan's tours driven by simulated differential-drive
// robots in a Box2D world, all at once. Each robot drives its legs
// (env/rollout/legs.hpp: depot, waypoints, loop closing or the return to its
// dock) in order; each leg gets a global path from the occupancy grid
// (env/rollout/grid.hpp); every control step a local planner picks (v, ω) in
// the dynamic window (the limits of RobotModel) by maximising heading-to-path +
// progress + clearance + speed with NLopt's COBYLA, started from the best of a
// coarse grid of candidates. On arrival the robot turns in place to the
// target's required heading. Box2D resolves contacts; a b2ContactListener
// records every robot-robot and robot-obstacle contact.
//
// Visits are observed, not assumed: a robot visits one of its own planned
// waypoints the first time, at any physics step, its centre is within
// position_tolerance of it (and, if the waypoint requires a heading, its yaw
// within heading_tolerance of that), whichever leg it is driving. The
// controller still drives every leg in order, even to a waypoint it already
// passed over: Nav2's FollowWaypoints will drive every exported pose, and the
// rollout is the check of that hand-off, so its times and distances must be
// those of the same legs.
//
// Deterministic: one thread, fixed steps, derivative-free search from fixed
// starting points, so the same scenario and plan give the same report.
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "env/rollout/grid.hpp"
#include "env/rollout/legs.hpp"
#include "env/rollout/scenario.hpp"

namespace mrta::rollout {

// Reads the routes of `mrta solve --json` output and checks them against the
// scenario: one route per robot, every index a waypoint, none twice, and (when
// the plan carries them) the same number of waypoints at the same coordinates.
// "depot" is "none", "starts" or a shared depot's waypoint index ("0"), which
// no route may list; "open" is a bool. Absent, they are solve's defaults:
// "none" and false.
RolloutPlan read_plan(const std::filesystem::path& path, const Scenario& scenario);
RolloutPlan parse_plan(const nlohmann::json& document, const std::string& source, const Scenario& scenario);

struct RolloutDef {
  double time_step = 0.05;            // s, one Box2D step
  int control_every = 2;              // Box2D steps per control decision (10 Hz)
  double time_limit = 0.0;            // s of simulated time; 0: 120 s + 3 × the longest robot's legs, straight, at top speed
  double position_tolerance = 0.1;    // m, a waypoint is reached within this distance
  double heading_tolerance = 0.05;    // rad, required headings are met within this
  double horizon = 1.5;               // s, the local planner's look-ahead
  double lookahead = 0.6;             // m, the carrot's distance along the global path
  double stall_time = 30.0;           // s without getting 0.05 m closer: the leg is abandoned
  double yield_time = 5.0;            // s without progress: stop giving way to robots of higher index
  GridDef grid{0.1, 0.02};            // the global planner's grid
  int optimiser_evaluations = 40;     // COBYLA's budget per decision
};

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

Report run_rollout(const Scenario& scenario, const RolloutPlan& plan, const RolloutDef& def = {});

// The report as JSON (`mrta rollout --json`, fields in docs/fleet.md; a leg is
// {"leg": "visit"|"depot"|"close"|"start", "waypoint": index or "start"}), the
// picture, and the trace (CSV: time_s,robot,x,y,yaw,v,omega).
nlohmann::json to_json(const Report& report);
std::string rollout_svg(const Scenario& scenario, const Report& report);
std::string trace_csv(const Report& report);

}  // namespace mrta::rollout
