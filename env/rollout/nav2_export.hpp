// The ROS 2 hand-off (`mrta export nav2`): per robot, its legs
// (env/rollout/legs.hpp, the same the rollout drives) as poses in the `map`
// frame, a YAML list of geometry_msgs/PoseStamped: the `poses` field of a Nav2
// FollowWaypoints goal. docs/fleet.md shows a client.
#pragma once

#include <string>
#include <vector>

#include "env/rollout/legs.hpp"

namespace mrta::rollout {

struct ExportPose {
  LegKind leg = LegKind::visit;
  int waypoint = -1;  // the leg's target waypoint; -1: the robot's start (a closed tour's return to its dock)
  double x = 0.0, y = 0.0;  // m
  double yaw = 0.0;  // rad: the target's required heading, else the direction of travel into it
};

// Robot `robot`'s poses: one per leg of `legs`, in driving order.
std::vector<ExportPose> export_poses(const Scenario& scenario, const RobotLegs& legs, int robot);

// The YAML file of one robot: header comments, `robot`, `frame_id: map`,
// `waypoints` (per pose its waypoint index, or `start`), `legs` (per pose
// visit|depot|close|start) and `poses` (PoseStamped: header.frame_id,
// pose.position x y z, pose.orientation x y z w with yaw as a quaternion about z).
std::string nav2_yaml(const Scenario& scenario, const RobotLegs& legs, int robot);

}  // namespace mrta::rollout
