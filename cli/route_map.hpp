// An SVG map of a plan: waypoints coloured by robot, each tour as a dashed
// line (from and back to its depot or start), depots and starts as squares,
// and a legend with each robot's waypoint count and route length.
#pragma once

#include <string>

#include "env/instance.hpp"
#include "env/problem.hpp"
#include "env/routing.hpp"

namespace mrta::cli {

// Plan lengths are in instance units; `title` heads the picture.
std::string route_map_svg(const Instance& instance, const ProblemDef& problem, const Plan& plan,
                          const std::string& title);

}  // namespace mrta::cli
