// A planner closes one robot's tour over a subset of the waypoints.
//
// Nodes are indices into a DistanceMatrix (waypoints first, then any robot
// starts). A tour leaves `ends.origin` (a shared depot waypoint or the robot's
// start; -1 for the paper's free depots, where the tour is a closed cycle over
// its own stops), visits every stop once and, unless `ends.open`, returns to
// where it began. Tours of 0..3 stops are solved exactly by every planner.
#pragma once

#include <cstdint>
#include <memory>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "env/distance.hpp"

namespace mrta {

struct TourEnds {
  int origin = -1;    // node the robot leaves from; -1 = none (free depot)
  bool open = false;  // true: the tour ends at its last stop instead of returning
};

struct Tour {
  std::vector<int> stops;  // the stops in visiting order after leaving the origin (origin not listed)
  double length = 0.0;     // distance units of the matrix, including legs from/back to the origin
};

// Length of visiting `stops` in the given order under `ends`. 0 for no stops;
// with no origin, a closed tour over one stop is 0 and over two is twice their distance.
double tour_length(const DistanceMatrix& dist, std::span<const int> stops, TourEnds ends);

// Options shared by the planner factories; each planner reads what it needs.
struct PlannerOptions {
  int ils_iterations = 1000;   // ils: double-bridge kicks per call (0 = until the time budget)
  double ils_seconds = 0.0;    // ils: wall-clock budget per call; 0 = no time limit
};

class Planner {
 public:
  virtual ~Planner() = default;
  virtual std::string_view name() const = 0;

  // Plans a tour over `stops` (distinct nodes of `dist`, none equal to ends.origin)
  // into `out`, reusing its storage. `seed` drives every random choice.
  // Not thread-safe: planners keep scratch buffers; use one per thread.
  virtual void plan(const DistanceMatrix& dist, std::span<const int> stops, TourEnds ends,
                    std::uint64_t seed, Tour& out) = 0;

  // True when plan() ignores its seed: the same stops and ends always give the
  // same tour, so a caller may reuse one (env/routing.hpp's TourMemo).
  virtual bool ignores_seed() const { return false; }

  Tour plan(const DistanceMatrix& dist, std::span<const int> stops, TourEnds ends = {},
            std::uint64_t seed = 0) {
    Tour tour;
    plan(dist, stops, ends, seed, tour);
    return tour;
  }
};

// Registered planners: "exact", "nearest", "two-opt" (the default), "ils".
// Unknown name: mrta::Error listing the known ones.
std::unique_ptr<Planner> make_planner(std::string_view name, const PlannerOptions& options = {});
std::vector<std::string> planner_names();
std::string_view planner_summary(std::string_view name);  // one line; empty for an unknown name
inline constexpr std::string_view default_planner = "two-opt";

}  // namespace mrta
