// The route map of a plan (plots/route_map.hpp) as `mrta solve --plot` and
// `mrta plot routes` draw it: for a plan made for a rollout scenario, over the
// scenario's workspace and obstacles, and, when its distances were grid path
// lengths (`--distance grid`), along the paths the robots drive on the grid.
#pragma once

#include <optional>
#include <string>

#include "env/instance.hpp"
#include "env/problem.hpp"
#include "env/rollout/scenario.hpp"
#include "env/routing.hpp"

namespace mrta::cli {

struct ScenarioMap {
  const rollout::Scenario* scenario = nullptr;  // none: an instance without a map
  std::optional<double> grid_resolution;        // m; set: draw each leg along its grid path (A*, as driven)
};

std::string route_picture(const Instance& instance, const ProblemDef& problem, const Plan& plan,
                          const std::string& title, const ScenarioMap& map = {});

}  // namespace mrta::cli
