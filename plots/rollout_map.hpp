// rollout.svg (`mrta rollout --plot`): the scenario's workspace and obstacles,
// each robot's planned grid paths (dashed) and driven trajectory (solid) in
// its colour, its dock as a square, the waypoints numbered (coloured by the
// robot planned to visit them, ringed red when missed, with a tick for a
// required heading), contacts as red rings, and a legend mapping each colour
// to its robot with what it did.
#pragma once

#include <string>

#include "env/rollout/report.hpp"
#include "env/rollout/scenario.hpp"

namespace mrta::plots {

std::string rollout_svg(const rollout::Scenario& scenario, const rollout::Report& report);

}  // namespace mrta::plots
