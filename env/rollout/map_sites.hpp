// The site pool of a scenario's map, for training and validating an agent on
// that map (`mrta train --scenario FILE [--distance grid]`): the scenario's
// own waypoints first, then the points of a square lattice that a robot can
// stand on and reach. Distances are grid path lengths (field_distances in
// grid.hpp) or straight lines; the frame puts the workspace's lower-left corner at the origin and
// divides by its longer side, so the unit square holds the whole map.
#pragma once

#include <string>

#include "env/parallel.hpp"
#include "env/rollout/grid.hpp"
#include "env/rollout/scenario.hpp"
#include "env/site_pool.hpp"

namespace mrta::rollout {

struct MapSitesDef {
  double spacing = 0.5;           // m between lattice sites; the lattice starts half a spacing from the walls
  GridDef grid{0.1, 0.02};        // the occupancy grid behind the distances and the free test
  bool grid_distances = true;     // false: Euclidean distances between the sites
  bool with_starts = false;       // append the robots' starts (docks) to the distances
  int max_sites = 4000;           // more is an mrta::Error: the matrix is (P+K)² doubles
  DistanceProgress progress;      // told (done, total) nodes as grid distances are computed (seconds on a large map)
};

// The workspace frame: offset (0, 0), scale max(width, height).
Normalisation workspace_frame(const Scenario& scenario);

// Lattice points count when their grid cell is free and connected (4-neighbour
// flood over free cells) to a cell of one of the scenario's waypoints. Errors
// (mrta::Error naming `source`): spacing <= 0, too many sites, no path between two sites.
SitePool map_site_pool(const Scenario& scenario, const MapSitesDef& def, const std::string& source,
                       WorkerPool* workers = nullptr);

}  // namespace mrta::rollout
