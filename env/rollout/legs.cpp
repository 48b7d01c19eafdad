#include "env/rollout/legs.hpp"

#include <algorithm>
#include <limits>

namespace mrta::rollout {

std::string_view to_string(LegKind kind) {
  switch (kind) {
    case LegKind::visit: return "visit";
    case LegKind::depot: return "depot";
    case LegKind::close: return "close";
    case LegKind::start: return "start";
  }
  return "visit";
}

RobotLegs robot_legs(const Scenario& scenario, const RolloutPlan& plan, const OccupancyGrid& grid, int robot) {
  const Pose& dock = scenario.starts.at(static_cast<std::size_t>(robot));
  RobotLegs out;
  out.planned = plan.routes.at(static_cast<std::size_t>(robot));
  std::vector<int>& order = out.planned;
  if (order.empty()) return out;

  auto point_of = [&](int w) {
    const Waypoint& p = scenario.waypoints.at(static_cast<std::size_t>(w));
    return Point{p.x, p.y};
  };
  auto from_dock = [&](int w) {
    const auto path = grid.path({dock.x, dock.y}, point_of(w));
    return path ? path_length(*path) : std::numeric_limits<double>::infinity();
  };
  if (plan.depot == DepotKind::none) {
    if (plan.open) {
      if (from_dock(order.back()) < from_dock(order.front())) std::reverse(order.begin(), order.end());
    } else {
      std::size_t entry = 0;
      double best = from_dock(order[0]);
      for (std::size_t i = 1; i < order.size(); ++i)
        if (const double d = from_dock(order[i]); d < best) {
          best = d;
          entry = i;
        }
      std::rotate(order.begin(), order.begin() + static_cast<std::ptrdiff_t>(entry), order.end());
    }
  }

  auto to_waypoint = [&](LegKind kind, int w) {
    out.legs.push_back({kind, w, point_of(w), scenario.waypoints.at(static_cast<std::size_t>(w)).heading});
  };
  if (plan.depot == DepotKind::shared) to_waypoint(LegKind::depot, plan.depot_index);
  for (int w : order) to_waypoint(LegKind::visit, w);
  if (!plan.open) {
    if (plan.depot == DepotKind::starts) out.legs.push_back({LegKind::start, -1, {dock.x, dock.y}, dock.yaw});
    if (plan.depot == DepotKind::shared) to_waypoint(LegKind::close, plan.depot_index);
    // A free cycle over one waypoint has no edge to close.
    if (plan.depot == DepotKind::none && order.size() > 1) to_waypoint(LegKind::close, order.front());
  }
  return out;
}

}  // namespace mrta::rollout
