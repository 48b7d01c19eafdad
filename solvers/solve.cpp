#include "solvers/solve.hpp"

#include <algorithm>
#include <chrono>

#include "env/error.hpp"
#include "env/rng.hpp"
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
  auto allocator = make_allocator(def.allocator);
  return solve(instance, def, *allocator);
}

Solution solve(const Instance& instance, const SolveDef& def, Allocator& allocator) {
  const auto start = std::chrono::steady_clock::now();
  // The distances are built before the checks; solve() below checks before using them.
  Solution solution = solve(instance, def, allocator, plan_distances(instance, def.problem, def.metric));
  solution.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return solution;
}

namespace {
// Candidates are held at once (S labellings of N): a mistyped --samples is an error, not bad_alloc.
constexpr int max_samples = 100'000;
}  // namespace

Solution solve(const Instance& instance, const SolveDef& def, Allocator& allocator, const DistanceMatrix& dist) {
  const auto start = std::chrono::steady_clock::now();
  if (def.samples > max_samples)
    throw Error("--samples " + std::to_string(def.samples) + ": at most " + std::to_string(max_samples));
  validate(instance, instance.name);
  validate(def.problem, instance.size(), static_cast<int>(instance.starts.rows()), instance.name);
  const int nodes =
      instance.size() + (def.problem.depot == DepotKind::starts ? static_cast<int>(instance.starts.rows()) : 0);
  if (dist.size() != nodes)
    throw Error(instance.name + ": " + std::to_string(dist.size()) + " distances given for " + std::to_string(nodes) +
                " nodes");
  Router router(make_planner(def.planner, def.planner_options));
  const Normalisation frame = def.frame.value_or(Normalisation::fit(instance.waypoints));
  const Points unit = frame.apply(instance.waypoints);
  allocator.set_docks(def.problem.depot == DepotKind::starts ? frame.apply(instance.starts) : Points(0, 2));

  Solution solution;
  if (auto planned = allocator.plan(unit, dist, def.problem, def.seed)) {
    // The allocator planned as it allocated (search, exact-mtsp): its plan stands.
    solution.plan = std::move(*planned);
    solution.labels = labels_of(solution.plan, instance.size());
    solution.planner = allocator.name();
  } else if (def.samples > 1 || allocator.views() > 1) {
    Plan plan;
    bool first = true;
    for (auto& labels : allocator.candidates(unit, def.problem, def.seed, std::max(def.samples, 1))) {
      router.route(dist, labels, def.problem, def.seed, plan);
      // A valid plan beats any degenerate one; among equals, the lower cost wins.
      const bool better = first || (solution.plan.degenerate && !plan.degenerate) ||
                          (plan.degenerate == solution.plan.degenerate && plan.cost < solution.plan.cost);
      if (better) {
        solution.plan = plan;
        solution.labels = std::move(labels);
        first = false;
      }
    }
  } else {
    solution.labels = allocator.allocate(unit, def.problem, def.seed);
    router.route(dist, solution.labels, def.problem, def.seed, solution.plan);
  }
  if (solution.planner.empty()) solution.planner = def.planner;
  if (def.refine) {
    solution.plan = search_mtsp(unit, dist, def.problem, solution.plan, *def.refine, derive_seed(def.seed, 1));
    solution.labels = labels_of(solution.plan, instance.size());
  }
  solution.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return solution;
}

}  // namespace mrta
