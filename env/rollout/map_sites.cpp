#include "env/rollout/map_sites.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <queue>

#include "env/error.hpp"

namespace mrta::rollout {

namespace {
// Cells connected to any of `seeds` through free cells (4 neighbours suffice:
// every diagonal or knight move of the path search needs its side cells free).
std::vector<char> reachable_cells(const OccupancyGrid& grid, const std::vector<int>& seeds) {
  std::vector<char> seen(static_cast<std::size_t>(grid.cols()) * grid.rows(), 0);
  std::queue<int> queue;
  for (int cell : seeds)
    if (!grid.blocked(cell % grid.cols(), cell / grid.cols()) && !seen[static_cast<std::size_t>(cell)]) {
      seen[static_cast<std::size_t>(cell)] = 1;
      queue.push(cell);
    }
  constexpr int dc[4] = {1, -1, 0, 0}, dr[4] = {0, 0, 1, -1};
  while (!queue.empty()) {
    const int at = queue.front();
    queue.pop();
    for (int d = 0; d < 4; ++d) {
      const int c = at % grid.cols() + dc[d], r = at / grid.cols() + dr[d];
      if (grid.blocked(c, r)) continue;
      const int next = r * grid.cols() + c;
      if (!seen[static_cast<std::size_t>(next)]) {
        seen[static_cast<std::size_t>(next)] = 1;
        queue.push(next);
      }
    }
  }
  return seen;
}
}  // namespace

Normalisation workspace_frame(const Scenario& scenario) {
  Normalisation frame;
  frame.scale = std::max(scenario.width, scenario.height);
  return frame;
}

SitePool map_site_pool(const Scenario& scenario, const MapSitesDef& def, const std::string& source,
                       WorkerPool* workers) {
  if (!(def.spacing > 0.0) || !std::isfinite(def.spacing))
    throw Error(fmt::format("{}: site spacing must be a positive number of metres (got {})", source, def.spacing));
  const OccupancyGrid grid(scenario, def.grid);
  std::vector<Point> sites;
  std::vector<int> seeds;
  for (const auto& w : scenario.waypoints) {
    sites.push_back({w.x, w.y});
    seeds.push_back(grid.cell_of({w.x, w.y}));
  }
  const std::vector<char> reachable = reachable_cells(grid, seeds);
  const double columns = std::floor(scenario.width / def.spacing), rows = std::floor(scenario.height / def.spacing);
  if (columns * rows > def.max_sites)
    throw Error(fmt::format("{}: a {} m lattice over the {} x {} m workspace has up to {} sites, more than {}; "
                            "use a larger spacing", source, def.spacing, scenario.width, scenario.height,
                            columns * rows, def.max_sites));
  for (int r = 0; r < rows; ++r)
    for (int c = 0; c < columns; ++c) {
      const Point p{(c + 0.5) * def.spacing, (r + 0.5) * def.spacing};
      if (grid.free_at(p) && reachable[static_cast<std::size_t>(grid.cell_of(p))]) sites.push_back(p);
    }

  SitePool pool;
  pool.name = scenario.name;
  pool.frame = workspace_frame(scenario);
  pool.sites.resize(static_cast<Eigen::Index>(sites.size()), 2);
  for (std::size_t i = 0; i < sites.size(); ++i) pool.sites.row(static_cast<Eigen::Index>(i)) << sites[i].x, sites[i].y;
  pool.starts = Points(0, 2);
  std::vector<Point> nodes = sites;
  if (def.with_starts) {
    pool.starts.resize(static_cast<Eigen::Index>(scenario.starts.size()), 2);
    for (std::size_t k = 0; k < scenario.starts.size(); ++k) {
      pool.starts.row(static_cast<Eigen::Index>(k)) << scenario.starts[k].x, scenario.starts[k].y;
      nodes.push_back({scenario.starts[k].x, scenario.starts[k].y});
    }
  }
  const int waypoints = static_cast<int>(scenario.waypoints.size()), count = static_cast<int>(sites.size());
  auto label = [&](int i) {
    if (i < waypoints) return fmt::format("waypoint {}", i);
    if (i < count) return fmt::format("site {} ({:.2f}, {:.2f})", i, sites[static_cast<std::size_t>(i)].x,
                                      sites[static_cast<std::size_t>(i)].y);
    return fmt::format("robot {}'s start", i - count);
  };
  if (def.grid_distances) {
    pool.distances = field_distances(grid, nodes, label, source, workers, def.progress);
  } else {
    Points all(static_cast<Eigen::Index>(nodes.size()), 2);
    for (std::size_t i = 0; i < nodes.size(); ++i) all.row(static_cast<Eigen::Index>(i)) << nodes[i].x, nodes[i].y;
    pool.distances = DistanceMatrix(all);
  }
  validate(pool);
  return pool;
}

}  // namespace mrta::rollout
