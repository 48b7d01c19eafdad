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

namespace {
std::uint64_t hash_of(TourEnds ends, std::span<const int> stops) {
  std::uint64_t h = 1469598103934665603ull ^ static_cast<std::uint64_t>(ends.origin + 2) ^ (ends.open ? 1u << 20 : 0u);
  for (int s : stops) h = (h ^ static_cast<std::uint64_t>(s)) * 1099511628211ull;  // FNV-1a over the stops
  return h;
}
}  // namespace

const Tour* TourMemo::find(TourEnds ends, std::span<const int> stops) const {
  const std::uint64_t h = hash_of(ends, stops);
  for (std::size_t e = 0; e < used_; ++e) {
    const Entry& entry = entries_[e];
    if (entry.hash == h && entry.ends.origin == ends.origin && entry.ends.open == ends.open &&
        std::equal(entry.stops.begin(), entry.stops.end(), stops.begin(), stops.end()))
      return &entry.tour;
  }
  return nullptr;
}

void TourMemo::add(TourEnds ends, std::span<const int> stops, const Tour& tour) {
  if (used_ == entries_.size()) entries_.emplace_back();
  Entry& entry = entries_[used_++];
  entry.hash = hash_of(ends, stops);
  entry.ends = ends;
  entry.stops.assign(stops.begin(), stops.end());
  entry.tour.stops.assign(tour.stops.begin(), tour.stops.end());
  entry.tour.length = tour.length;
}

void Router::route(const DistanceMatrix& dist, std::span<const int> labels, const ProblemDef& problem,
                   std::uint64_t seed, Plan& out, TourMemo* memo) {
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
  if (!planner_->ignores_seed()) memo = nullptr;  // another seed could give another tour
  for (int k = 0; k < robots; ++k) {
    auto& route = out.routes[k];
    if (static_cast<int>(route.size()) < problem.min_per_robot) out.degenerate = true;
    const TourEnds ends = tour_ends(problem, waypoints, k);
    const Tour* tour = memo ? memo->find(ends, route) : nullptr;
    if (!tour) {
      planner_->plan(dist, route, ends, derive_seed(seed, k), tour_);
      if (memo) memo->add(ends, route, tour_);
      tour = &tour_;
    }
    route.assign(tour->stops.begin(), tour->stops.end());
    out.route_lengths[k] = tour->length;
  }
  out.cost = objective_cost(problem.objective, out.route_lengths);
}

}  // namespace mrta
