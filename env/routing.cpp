#include "env/routing.hpp"

#include <algorithm>
#include <numeric>
#include <string>

#include "env/error.hpp"
#include "env/rng.hpp"

namespace mrta {

double objective_cost(Objective objective, std::span<const double> route_lengths) {
  if (objective == Objective::sum) return std::accumulate(route_lengths.begin(), route_lengths.end(), 0.0);
  return route_lengths.empty() ? 0.0 : *std::max_element(route_lengths.begin(), route_lengths.end());
}

TourEnds tour_ends(const ProblemDef& problem, int waypoints, int robot) {
  TourEnds ends;
  ends.open = problem.open;
  if (problem.depot == DepotKind::shared) ends.origin = problem.depot_index;
  if (problem.depot == DepotKind::starts) ends.origin = waypoints + robot;
  return ends;
}

void validate_labels(std::span<const int> labels, const ProblemDef& problem, int waypoints,
                     std::string_view source) {
  const std::string where(source);
  if (static_cast<int>(labels.size()) != waypoints)
    throw Error(where + ": allocation has " + std::to_string(labels.size()) + " labels for " +
                std::to_string(waypoints) + " waypoints");
  for (int i = 0; i < waypoints; ++i) {
    if (problem.depot == DepotKind::shared && i == problem.depot_index) continue;
    if (labels[i] < 0 || labels[i] >= problem.robots)
      throw Error(where + ": waypoint " + std::to_string(i) + " has label " + std::to_string(labels[i]) +
                  ", outside [0, " + std::to_string(problem.robots) + ")");
  }
}

void Router::route(const DistanceMatrix& dist, std::span<const int> labels, const ProblemDef& problem,
                   std::uint64_t seed, Plan& out) {
  const int waypoints = static_cast<int>(labels.size());
  const int robots = problem.robots;
  out.routes.resize(robots);
  out.route_lengths.assign(robots, 0.0);
  for (auto& route : out.routes) route.clear();
  for (int i = 0; i < waypoints; ++i) {
    if (problem.depot == DepotKind::shared && i == problem.depot_index) continue;
    out.routes[labels[i]].push_back(i);
  }

  out.degenerate = false;
  for (int k = 0; k < robots; ++k) {
    auto& route = out.routes[k];
    if (static_cast<int>(route.size()) < problem.min_per_robot) out.degenerate = true;
    planner_->plan(dist, route, tour_ends(problem, waypoints, k), derive_seed(seed, k), tour_);
    route.assign(tour_.stops.begin(), tour_.stops.end());
    out.route_lengths[k] = tour_.length;
  }
  out.cost = objective_cost(problem.objective, out.route_lengths);
}

}  // namespace mrta
