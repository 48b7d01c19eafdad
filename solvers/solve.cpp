#include "solvers/solve.hpp"

#include <chrono>

#include "solvers/allocator.hpp"

namespace mrta {

DistanceMatrix plan_distances(const Instance& instance, const ProblemDef& problem, Metric metric) {
  Points nodes = instance.waypoints;
  if (problem.depot == DepotKind::starts) {
    nodes.conservativeResize(instance.waypoints.rows() + instance.starts.rows(), 2);
    nodes.bottomRows(instance.starts.rows()) = instance.starts;
  }
  return DistanceMatrix(nodes, metric, instance.edge_weight);
}

Solution solve(const Instance& instance, const SolveDef& def) {
  validate(instance, instance.name);
  validate(def.problem, instance.size(), static_cast<int>(instance.starts.rows()), instance.name);
  auto allocator = make_allocator(def.allocator);
  Router router(make_planner(def.planner, def.planner_options));
  const DistanceMatrix dist = plan_distances(instance, def.problem, def.metric);
  const Points unit = Normalisation::fit(instance.waypoints).apply(instance.waypoints);

  Solution solution;
  const auto start = std::chrono::steady_clock::now();
  solution.labels = allocator->allocate(unit, def.problem, def.seed);
  router.route(dist, solution.labels, def.problem, def.seed, solution.plan);
  solution.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return solution;
}

}  // namespace mrta
