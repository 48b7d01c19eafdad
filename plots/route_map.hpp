// An SVG map of a plan: waypoints coloured by robot and numbered (up to 60),
// each tour as a line (from and back to its depot or start), depots and starts
// as squares, and a legend with each robot's waypoint count and route length.
// A plan made for a rollout scenario can bring the scenario: then the map is
// its workspace with its obstacles, and each tour is drawn along the path the
// robot drives (e.g. its grid legs) instead of straight, dashed lines.
#pragma once

#include <string>
#include <vector>

#include "env/instance.hpp"
#include "env/problem.hpp"
#include "env/rollout/grid.hpp"
#include "env/rollout/scenario.hpp"
#include "env/routing.hpp"

namespace mrta::plots {

struct RouteBackdrop {
  const rollout::Scenario* scenario = nullptr;     // the plan's instance is this scenario's waypoints (and starts)
  std::vector<std::vector<rollout::Point>> paths;  // per robot, the path it drives, m; empty: straight legs
};

// Plan lengths are in instance units; `title` heads the picture.
std::string route_map_svg(const Instance& instance, const ProblemDef& problem, const Plan& plan,
                          const std::string& title, const RouteBackdrop& backdrop = {});

}  // namespace mrta::plots
