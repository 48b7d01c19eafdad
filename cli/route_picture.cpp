#include "cli/route_picture.hpp"

#include "env/rollout/grid.hpp"
#include "env/rollout/rollout_def.hpp"
#include "plots/route_map.hpp"

namespace mrta::cli {

namespace {
// The nodes robot k passes through, in order: its origin (start or depot) if
// any, its route, then back to where the tour closes.
std::vector<int> tour_nodes(const ProblemDef& problem, int waypoints, const std::vector<int>& route, int robot) {
  const int origin = tour_ends(problem, waypoints, robot).origin;
  std::vector<int> nodes;
  if (route.empty()) return nodes;
  if (origin >= 0) nodes.push_back(origin);
  nodes.insert(nodes.end(), route.begin(), route.end());
  const bool closed = !problem.open && (origin >= 0 || route.size() > 1);
  if (closed) nodes.push_back(origin >= 0 ? origin : route.front());
  return nodes;
}
}  // namespace

std::string route_picture(const Instance& instance, const ProblemDef& problem, const Plan& plan,
                          const std::string& title, const ScenarioMap& map) {
  plots::RouteBackdrop backdrop;
  backdrop.scenario = map.scenario;
  if (map.scenario && map.grid_resolution) {
    rollout::GridDef grid_def = rollout::RolloutDef{}.grid;
    grid_def.resolution = *map.grid_resolution;
    const rollout::OccupancyGrid grid(*map.scenario, grid_def);
    const int n = instance.size();
    auto point_of = [&](int node) {
      return node < n ? rollout::Point{instance.waypoints(node, 0), instance.waypoints(node, 1)}
                      : rollout::Point{instance.starts(node - n, 0), instance.starts(node - n, 1)};
    };
    for (std::size_t k = 0; k < plan.routes.size(); ++k) {
      const std::vector<int> nodes = tour_nodes(problem, n, plan.routes[k], static_cast<int>(k));
      std::vector<rollout::Point> path;
      for (std::size_t i = 0; i + 1 < nodes.size(); ++i) {
        const rollout::Point a = point_of(nodes[i]), b = point_of(nodes[i + 1]);
        // No grid path (a node in a blocked cell): the straight leg, as the plan's cost has no better.
        const auto leg = grid.path(a, b).value_or(std::vector<rollout::Point>{a, b});
        path.insert(path.end(), leg.begin() + (path.empty() ? 0 : 1), leg.end());
      }
      backdrop.paths.push_back(std::move(path));
    }
  }
  return plots::route_map_svg(instance, problem, plan, title, backdrop);
}

}  // namespace mrta::cli
