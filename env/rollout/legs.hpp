// From a plan to what each robot drives: its legs, in order, from its start
// pose. The one place where the plan's depot mode becomes motion, used by the
// rollout (env/rollout/rollout.hpp) and the Nav2 export (nav2_export.hpp) so
// they always agree. Per depot mode (the plan's "depot" field):
//
//   "starts"   dock → route → (closed) back to the dock
//   shared d   dock → waypoint d → route → (closed) back to waypoint d
//   "none"     closed: the cycle entered at its waypoint with the shortest grid
//              path from the dock, driven in the planned direction, then back
//              to that entry (the plan's cost counts that edge);
//              open: the path from whichever end is nearer the dock (by grid
//              path), reversed if that is its last waypoint
//
// A robot with an empty route stays at its dock: no legs at all, not even to a
// shared depot (the plan gives it no work and its cost counts nothing for it).
#pragma once

#include <optional>
#include <string_view>
#include <vector>

#include "env/problem.hpp"
#include "env/rollout/grid.hpp"
#include "env/rollout/scenario.hpp"

namespace mrta::rollout {

// What the robots are asked to drive: a plan of `mrta solve --json`.
struct RolloutPlan {
  std::vector<std::vector<int>> routes;  // one per scenario robot, waypoint indices; never a shared depot
  DepotKind depot = DepotKind::none;
  int depot_index = -1;                  // DepotKind::shared: the depot's waypoint index
  bool open = false;                     // tours end at their last waypoint
};

enum class LegKind {
  visit,  // to one of the robot's planned waypoints
  depot,  // out to the shared depot (a waypoint, but not one the robot is planned to visit)
  close,  // closing the loop: back to the shared depot, or to a free tour's entry waypoint
  start,  // back to the robot's own start pose (its dock)
};
std::string_view to_string(LegKind kind);  // "visit", "depot", "close", "start"

struct Leg {
  LegKind kind = LegKind::visit;
  int waypoint = -1;              // the target's waypoint index; -1 for LegKind::start
  Point target;                   // m
  std::optional<double> heading;  // rad, required on arrival: the waypoint's heading, or the dock's yaw
};

struct RobotLegs {
  std::vector<int> planned;  // the robot's waypoints in the order asked of it (a free tour rotated or reversed)
  std::vector<Leg> legs;     // in driving order, from the start pose
};

// Robot `robot`'s legs. Free depots measure "nearest" by the length of the
// grid path from the dock (no path: never nearest; ties: the earlier waypoint
// of the plan). O(route size) A* searches for a free depot, none otherwise.
RobotLegs robot_legs(const Scenario& scenario, const RolloutPlan& plan, const OccupancyGrid& grid, int robot);

}  // namespace mrta::rollout
