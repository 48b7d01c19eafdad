#include "env/rollout/report.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

namespace mrta::rollout {

using nlohmann::json;

void settle_visits(RobotReport& robot) {
  auto position = [&](int wp) { return std::find(robot.planned.begin(), robot.planned.end(), wp) - robot.planned.begin(); };
  // Out of order: visited before a waypoint planned ahead of it that was visited later.
  robot.out_of_order.clear();
  for (std::size_t i = 0; i < robot.visited.size(); ++i)
    if (std::any_of(robot.visited.begin() + static_cast<std::ptrdiff_t>(i) + 1, robot.visited.end(),
                    [&](int later) { return position(later) < position(robot.visited[i]); }))
      robot.out_of_order.push_back(robot.visited[i]);
  robot.missed.clear();
  for (int wp : robot.planned)
    if (std::find(robot.visited.begin(), robot.visited.end(), wp) == robot.visited.end()) robot.missed.push_back(wp);
}

nlohmann::json to_json(const Report& report) {
  auto round = [](double x) { return std::round(x * 1e6) / 1e6; };
  json collisions = json::array(), robots = json::array(), stops = json::array();
  int robot_robot = 0, robot_obstacle = 0;
  for (const auto& c : report.collisions) {
    (c.with == "robot" ? robot_robot : robot_obstacle) += 1;
    collisions.push_back({{"time_s", round(c.time_s)}, {"robot", c.robot}, {"with", c.with}, {"other", c.other},
                          {"x", round(c.x)}, {"y", round(c.y)}});
  }
  auto waypoint_of = [](int waypoint) { return waypoint < 0 ? json("start") : json(waypoint); };
  for (std::size_t k = 0; k < report.robots.size(); ++k) {
    const RobotReport& r = report.robots[k];
    json legs = json::array();
    for (const Leg& leg : r.legs) legs.push_back({{"leg", std::string(to_string(leg.kind))}, {"waypoint", waypoint_of(leg.waypoint)}});
    robots.push_back({{"robot", k},
                      {"planned", r.planned},
                      {"legs", legs},
                      {"visited", r.visited},
                      {"missed", r.missed},
                      {"out_of_order", r.out_of_order},
                      {"completed", r.completed},
                      {"completion_s", r.completion_s ? json(round(*r.completion_s)) : json(nullptr)},
                      {"distance_m", round(r.distance_m)},
                      {"final_pose", {{"x", round(r.final_pose.x)}, {"y", round(r.final_pose.y)}, {"yaw", round(r.final_pose.yaw)}}}});
  }
  for (const auto& s : report.stops)
    stops.push_back({{"robot", s.robot},
                     {"leg", std::string(to_string(s.leg))},
                     {"waypoint", waypoint_of(s.waypoint)},
                     {"time_s", round(s.time_s)},
                     {"x", round(s.x)},
                     {"y", round(s.y)},
                     {"reason", s.reason}});
  const bool kept_apart = report.robots.size() < 2 || (robot_robot == 0 && report.min_separation_m > 0);
  return {{"scenario", report.scenario},
          {"collisions", collisions},
          {"robot_robot_contacts", robot_robot},
          {"robot_obstacle_contacts", robot_obstacle},
          {"min_separation_m", round(report.min_separation_m)},
          {"separation", kept_apart ? "kept" : "contact"},
          {"makespan_s", round(report.makespan_s)},
          {"simulated_s", round(report.simulated_s)},
          {"time_limit_s", round(report.time_limit_s)},
          {"time_limit_reached", report.time_limit_reached},
          {"all_visited", report.all_visited},
          {"robots", robots},
          {"stops", stops}};
}

std::string trace_csv(const Report& report) {
  std::string out = "time_s,robot,x,y,yaw,v,omega\n";
  for (const auto& t : report.trace)
    out += fmt::format("{:.2f},{},{:.4f},{:.4f},{:.4f},{:.4f},{:.4f}\n", t.time_s, t.robot, t.x, t.y, t.yaw, t.v, t.omega);
  return out;
}

}  // namespace mrta::rollout
