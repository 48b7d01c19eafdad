// A map's candidate waypoint sites and the distances between them. Training
// and validation instances on one map (`mrta train --scenario`) draw their
// waypoints from the pool, so each instance's distance matrix (obstacle-aware
// path lengths, computed once for the pool) is a sub-matrix of the pool's.
//
// Shapes and units: sites P×2 and starts K×2 in map units (m); `distances`
// over the P sites, then the K starts, in map units. `frame` maps the map into
// the unit square and is the same for every instance, so an agent sees where
// on the map a waypoint lies (the walls stay in one place).
#pragma once

#include <string>
#include <vector>

#include "env/distance.hpp"
#include "env/instance.hpp"
#include "env/rng.hpp"

namespace mrta {

struct SitePool {
  std::string name;          // the map's
  Points sites;              // P×2, map units
  Points starts;             // K×2 docks, or 0×2
  Normalisation frame;       // map units -> unit square, one for the whole map
  DistanceMatrix distances;  // (P+K)×(P+K), map units

  int size() const { return static_cast<int>(sites.rows()); }
};

// Throws mrta::Error naming the pool unless distances cover its sites and starts.
void validate(const SitePool& pool);

// n distinct site indices, uniform over the pool: a partial Fisher-Yates
// shuffle on `rng`'s stream (one Pcg64::below per pick). n outside [1, P]: mrta::Error.
std::vector<int> draw_sites(const SitePool& pool, int n, Pcg64& rng);

// The distances between the chosen sites, then the pool's starts when
// with_starts, in the unit-square units of the pool's frame.
DistanceMatrix site_distances(const SitePool& pool, const std::vector<int>& chosen, bool with_starts);

}  // namespace mrta
