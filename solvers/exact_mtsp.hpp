// "exact-mtsp": an optimal plan (allocation and every robot's tour at once)
// for small instances, by dynamic programming over subsets of waypoints.
//
// What: for the n allocatable waypoints (all N, less a shared depot) it finds
// labels and visiting orders that minimise the objective (sum or max of the
// route lengths, as tour_length defines them) subject to every robot having
// at least min_per_robot waypoints, for every depot kind, closed or open.
//   1. Route costs: c(S) for every subset S of the waypoints, by one Held-Karp
//      programme over all subsets per kind of robot ends (free and shared
//      depots: one for all robots; own starts: one per robot).
//   2. Set partition over robots: f_k(S) = min over T ⊆ S of
//      combine(f_{k-1}(S \ T), c_k(T)), combine = + (sum) or max (max).
//   3. For `max`, a second partition pass keeps the optimal makespan and
//      minimises the total length among plans that reach it, so routes other
//      than the longest are not needlessly long.
//
// Limits: n <= 16 allocatable waypoints (mrta::Error above: the tables grow
// as 2^n · n and the partition as 3^n). Deterministic: ties go to the first
// candidate in a fixed enumeration order; the seed is not used.
//
// Complexity: routes O(R · 2^n · n²) time, R = 1 or K kinds of ends; partition
// O(K · 3^n) time (twice for `max`), less when K·min_per_robot is close to n.
// Memory: 2^n · n doubles of scratch (8 MiB at n = 16) plus, per kind, 2^n ·
// (n + 17) bytes of costs, allowed costs and predecessors and, per robot, 2^n
// two-byte choices. Measured (Release, one core of the dev machine), n = 16,
// K = 5, starts: 0.19 s for sum, 0.29 s for max, peak RSS +20 MiB; K = 16:
// 1.1 s, +47 MiB.
#pragma once

#include <cstdint>
#include <optional>
#include <string_view>

#include "solvers/allocator.hpp"

namespace mrta {

class ExactMtspAllocator final : public PlanningAllocator {
 public:
  static constexpr int max_waypoints = 16;  // allocatable waypoints, a shared depot excluded

  std::string_view name() const override { return "exact-mtsp"; }

  // points: N×2 (only N = points.rows() is read). dist: over the N waypoints,
  // then the K starts for DepotKind::starts, in the instance's units. Returns
  // an optimal, non-degenerate plan: routes in visiting order (depot/start not
  // listed), route_lengths = tour_length of each route, cost = objective_cost.
  // mrta::Error if the problem is invalid for N (validate()), dist is too
  // small, more than max_waypoints are allocatable, or K·min_per_robot
  // exceeds them.
  std::optional<Plan> plan(const Points& points, const DistanceMatrix& dist, const ProblemDef& problem,
                           std::uint64_t seed) override;
};

}  // namespace mrta
