// One allocate-and-plan of an instance: the allocator shares the waypoints out
// on unit-square coordinates (SolveDef::frame), then each robot's tour is planned and scored in
// the instance's own units. This is `mrta solve`, and what benchmarks time.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "env/distance.hpp"
#include "env/instance.hpp"
#include "env/problem.hpp"
#include "env/routing.hpp"
#include "solvers/mtsp_search.hpp"
#include "solvers/planner.hpp"

namespace mrta {

struct SolveDef {
  std::string allocator = "kmeans";
  std::string planner = std::string(default_planner);
  PlannerOptions planner_options;
  ProblemDef problem;
  Metric metric = Metric::euclidean;  // tsplib: the instance's EDGE_WEIGHT_TYPE rounding
  std::uint64_t seed = 0;             // seeds the allocator and the planner
  int samples = 0;                    // > 1: best of this many candidate allocations (lowest cost, non-degenerate first),
                                      // per view of an allocator with several (Allocator::views)
  std::optional<SearchBudget> refine;  // then improve the plan by route-to-route search (solvers/mtsp_search.hpp)
  // How the allocator sees the waypoints: fitted to them by default; a map's
  // workspace frame for a scenario, the frame an agent trained on that map saw.
  std::optional<Normalisation> frame;
};

struct Solution {
  std::vector<int> labels;  // per waypoint: its robot (-1 for a shared depot)
  Plan plan;                // routes, route_lengths and cost in instance units
  std::string planner;      // what ordered the tours: def.planner, or an allocator that plans itself (search)
  // Wall time of the whole solve: checks, the plan's distances (when solve()
  // builds them), allocation, planning and refinement; not loading or
  // generating the instance. Given distances are not timed here (mrta solve
  // adds the time it took to build grid distances).
  double seconds = 0.0;
};

// The distances a plan is scored with: waypoints, then the instance's starts
// when the depot kind is `starts`.
DistanceMatrix plan_distances(const Instance& instance, const ProblemDef& problem, Metric metric);

class Allocator;

// Validates the instance and problem (mrta::Error naming instance.name), then
// solves with the allocator registered as def.allocator, or with `allocator`.
Solution solve(const Instance& instance, const SolveDef& def);
Solution solve(const Instance& instance, const SolveDef& def, Allocator& allocator);
// The same with the plan's distances given (e.g. obstacle-aware grid
// distances): over the waypoints, then the starts for DepotKind::starts; a
// matrix of another size is an mrta::Error naming the instance.
Solution solve(const Instance& instance, const SolveDef& def, Allocator& allocator, const DistanceMatrix& dist);

}  // namespace mrta
