#include "env/rollout/nav2_export.hpp"

#include <fmt/format.h>

#include <cmath>

namespace mrta::rollout {

namespace {
// A YAML float that stays a float ("10.0", not "10"): rclpy's message fields refuse ints.
std::string yaml_float(double v) {
  std::string s = fmt::format("{}", v);
  if (s.find_first_of(".eEn") == std::string::npos) s += ".0";
  return s;
}
}  // namespace

std::vector<ExportPose> export_poses(const Scenario& scenario, const RobotLegs& legs, int robot) {
  const Pose& start = scenario.starts.at(static_cast<std::size_t>(robot));
  std::vector<ExportPose> poses;
  double x = start.x, y = start.y;
  for (const Leg& leg : legs.legs) {
    const double px = leg.target.x, py = leg.target.y;
    // Without a required heading, face the way the robot came in (keeps Nav2 from spinning on arrival).
    const double yaw = leg.heading ? *leg.heading
                       : (px == x && py == y) ? (poses.empty() ? start.yaw : poses.back().yaw)
                                              : std::atan2(py - y, px - x);
    poses.push_back({leg.kind, leg.waypoint, px, py, std::remainder(yaw, 2.0 * M_PI)});
    x = px;
    y = py;
  }
  return poses;
}

std::string nav2_yaml(const Scenario& scenario, const RobotLegs& legs, int robot) {
  const std::vector<ExportPose> poses = export_poses(scenario, legs, robot);
  std::string out = fmt::format(
      "# mrta export nav2: robot {} of scenario \"{}\", {} poses in visiting order.\n"
      "# \"poses\" is a list of geometry_msgs/PoseStamped: the goal of nav2_msgs/action/FollowWaypoints.\n"
      "# legs: visit = a planned waypoint, depot = out to the shared depot,\n"
      "# close = back to where the tour began (the depot or its entry waypoint), start = back to the dock.\n"
      "robot: {}\n"
      "frame_id: map\n",
      robot, scenario.name, poses.size(), robot);
  out += "waypoints: [";
  for (std::size_t i = 0; i < poses.size(); ++i)
    out += (i ? ", " : "") + (poses[i].waypoint >= 0 ? std::to_string(poses[i].waypoint) : std::string("start"));
  out += "]\nlegs: [";
  for (std::size_t i = 0; i < poses.size(); ++i) out += (i ? ", " : "") + std::string(to_string(poses[i].leg));
  out += "]\n";
  out += poses.empty() ? "poses: []\n" : "poses:\n";
  for (const auto& p : poses)
    out += fmt::format(
        "  - header:\n"
        "      frame_id: map\n"
        "    pose:\n"
        "      position: {{x: {}, y: {}, z: 0.0}}\n"
        "      orientation: {{x: 0.0, y: 0.0, z: {:.9f}, w: {:.9f}}}\n",
        yaml_float(p.x), yaml_float(p.y), std::sin(p.yaw / 2), std::cos(p.yaw / 2));
  return out;
}

}  // namespace mrta::rollout
