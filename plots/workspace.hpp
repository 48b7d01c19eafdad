// A rollout scenario's workspace drawn in a picture: where its metres land in
// pixels (x east, y north, so SVG's downward y is flipped), and its walls and
// obstacles (the route map of a scenario plan, the rollout picture).
#pragma once

#include <string>

#include "env/rollout/scenario.hpp"

namespace mrta::plots {

struct WorkspaceFrame {
  double left = 0, top = 0;  // px of the workspace's north-west corner
  double scale = 40;         // px per metre
  double height_m = 0;       // the workspace's height, m

  double x(double metres) const { return left + metres * scale; }
  double y(double metres) const { return top + (height_m - metres) * scale; }
};

// The workspace's outline and every obstacle, grey, as one <g id="obstacles">.
std::string obstacles_svg(const rollout::Scenario& scenario, const WorkspaceFrame& frame);

}  // namespace mrta::plots
