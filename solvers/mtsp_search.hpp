// Route-to-route local search for the whole multi-robot TSP: the reference
// solver of the benchmarks (`--allocator search`) and `--refine`, which
// improves any allocator's or agent's plan.
//
// Moves, all evaluated exactly on the distance matrix, first improvement:
//   relocate  a waypoint next to one of its nearest neighbours in another tour;
//   swap      two waypoints of different tours, each into the other's place;
//   exchange  two waypoints of different tours, each to its cheapest place in
//             the other (how the singletons of a min-sum plan change hands);
//   2-opt*    exchange the tails of two tours (tours with an origin, or open ones);
//   within a tour, the two-opt planner (2-opt + Or-opt) re-plans every tour a move touched.
// Then iterated local search: each round kicks the current plan (a short
// segment moved to another tour, random waypoints traded between tours, or a
// whole tour emptied into the others down to min_per_robot, which is how the
// min-sum optimum's singleton tours appear), descends again and keeps the
// result if it is better; after a run of rounds without a new best it restarts
// from a fresh seeded k-means allocation. The best plan's tours are finally
// re-planned by the ils planner, longest first.
//
// Every objective (sum: total length; max: longest tour first, total second),
// every depot kind, open tours, and min_per_robot: no move leaves a tour with
// fewer waypoints than that (a degenerate starting plan is repaired first).
// Costs are in the distance matrix's units. Deterministic for a seed under a
// round budget. A time budget bounds the whole search, the polish included:
// the rounds stop at 90 % of it (a descent reads the clock every 16 waypoints)
// and the polish, cut short by the clock, ends at the budget; the only
// overrun is the first descent from the start plan, which always completes,
// so a budget shorter than it gives that descent's plan unpolished.
#pragma once

#include <cstdint>
#include <string_view>

#include "env/distance.hpp"
#include "env/instance.hpp"
#include "env/problem.hpp"
#include "env/routing.hpp"

namespace mrta {

struct SearchBudget {
  int rounds = 0;         // kick-and-descend rounds after the first descent; 0 = only the time limit
  double seconds = 0.0;   // wall-clock limit; 0 = only the round limit
};

// "500" (rounds), "50ms", "2s", "1.5s". Anything else, zero or negative: mrta::Error naming `text`.
SearchBudget parse_search_budget(std::string_view text);

// Improves `start` (routes over the allocatable waypoints of `dist`: waypoints
// 0..N-1, then the K starts for DepotKind::starts) and returns the best plan
// found: never worse than `start` once `start` honours min_per_robot.
// `points`: the N waypoints in the unit square, for the restarts' k-means.
Plan search_mtsp(const Points& points, const DistanceMatrix& dist, const ProblemDef& problem, const Plan& start,
                 SearchBudget budget, std::uint64_t seed);

}  // namespace mrta
