// The ROS 2 hand-off (`mrta export nav2`): per robot, the plan's ordered
// poses in the `map` frame as a YAML list of geometry_msgs/PoseStamped, the
// `poses` field of a Nav2 FollowWaypoints goal. docs/fleet.md shows a client.
#pragma once

#include <string>
#include <vector>

#include "env/rollout/rollout.hpp"

namespace mrta::rollout {

struct ExportPose {
  int waypoint = -1;  // -1: the robot's start (a closed tour's return)
  double x = 0.0, y = 0.0;
  double yaw = 0.0;  // rad: the waypoint's required heading, else the direction of travel into it
};

// Robot `robot`'s poses, in visiting order.
std::vector<ExportPose> export_poses(const Scenario& scenario, const RolloutPlan& plan, int robot);

// The YAML file of one robot: header comments, `robot`, `frame_id: map`,
// `waypoints` (indices) and `poses` (PoseStamped: header.frame_id, pose.position
// x y z, pose.orientation x y z w with yaw as a quaternion about z).
std::string nav2_yaml(const Scenario& scenario, const RolloutPlan& plan, int robot);

}  // namespace mrta::rollout
