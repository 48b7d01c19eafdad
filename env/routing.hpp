// From an allocation to a plan: group the waypoints by robot, close each
// robot's tour with a planner, and score the plan (R0 and degeneracy).
//
// Node numbering follows DistanceMatrix: waypoints 0..N-1, then robot k's
// start (if the depot kind is `starts`) at N+k.
#pragma once

#include <cstdint>
#include <memory>
#include <span>
#include <string_view>
#include <vector>

#include "env/distance.hpp"
#include "env/problem.hpp"
#include "solvers/planner.hpp"

namespace mrta {

struct Plan {
  std::vector<std::vector<int>> routes;  // per robot: waypoint indices in visiting order (depot/start not listed)
  std::vector<double> route_lengths;     // per robot, distance units, legs from and back to the depot/start included
  double cost = 0.0;                     // R0: sum or max of route_lengths, per the objective
  bool degenerate = false;               // some robot has fewer than min_per_robot waypoints
};

// R0 of a set of route lengths: their sum (eq. 1) or their maximum (makespan).
double objective_cost(Objective objective, std::span<const double> route_lengths);

// Where robot `robot` leaves from, as a node of the distance matrix (-1: free depot).
TourEnds tour_ends(const ProblemDef& problem, int waypoints, int robot);

// Throws mrta::Error naming `source` unless `labels` has one entry per waypoint,
// each in [0, K) (a shared depot's entry is ignored).
void validate_labels(std::span<const int> labels, const ProblemDef& problem, int waypoints,
                     std::string_view source);

// Tours already planned for one instance, by robot ends and stops. The S
// samples of an instance in a training step share most robots' subsets, and a
// planner that ignores its seed gives the same tour for the same subset, so
// with a memo each subset is planned once and the plans are the same bits.
class TourMemo {
 public:
  void clear() { used_ = 0; }  // keeps the entries' storage for the next instance
  const Tour* find(TourEnds ends, std::span<const int> stops) const;
  void add(TourEnds ends, std::span<const int> stops, const Tour& tour);

 private:
  struct Entry {
    std::uint64_t hash = 0;
    TourEnds ends;
    std::vector<int> stops;
    Tour tour;
  };
  std::vector<Entry> entries_;  // the first used_ are this instance's: at most S·K, so a scan by hash
  std::size_t used_ = 0;
};

// Owns one planner and its scratch space; one Router per thread.
class Router {
 public:
  explicit Router(std::unique_ptr<Planner> planner) : planner_(std::move(planner)) {}

  // labels: length N (validated), dist: over N waypoints (+K starts). Robot k's
  // tour is planned with seed derive_seed(seed, k). Writes `out`, reusing its storage.
  // With a memo (for this instance's distances) and a planner that ignores its
  // seed, a subset planned before is copied from the memo instead.
  void route(const DistanceMatrix& dist, std::span<const int> labels, const ProblemDef& problem,
             std::uint64_t seed, Plan& out, TourMemo* memo = nullptr);

  Planner& planner() { return *planner_; }

 private:
  std::unique_ptr<Planner> planner_;
  Tour tour_;
};

}  // namespace mrta
