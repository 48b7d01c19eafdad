// TaskAllocationEnv: the Gym-style, batched, one-shot environment of the paper.
//
//   reset(seed) -> observation (M, N, F=2): M instances of N waypoints in the unit square
//                  (uniform, or drawn from a map's site pool with its own distances)
//   step(allocation (M, N) labels in [0, K), probabilities (M, N, K))
//        -> per instance: tours, their lengths, R0, Rc, degenerate, terminated = true
//
// Lengths and R0 are in unit-square units (multiply by info.scales[m] for the
// instance's own units). Instances are planned in parallel; every random
// choice is seeded per instance, so results are identical on 1 or many threads.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "env/batch.hpp"
#include "env/distance.hpp"
#include "env/instance.hpp"
#include "env/knn_graph.hpp"
#include "env/mincut.hpp"
#include "env/parallel.hpp"
#include "env/problem.hpp"
#include "env/routing.hpp"
#include "env/site_pool.hpp"
#include "solvers/planner.hpp"

namespace mrta {

// Configuration, with the paper's defaults (section V-A).
struct EnvDef {
  int batch = 32;                                   // M, instances per reset (generated mode)
  int waypoints = 50;                               // N, waypoints per instance (generated mode)
  ProblemDef problem;                               // K = 3, objective sum, min_per_robot 1, free depots
  Points starts;                                    // K×2 unit-square docks for DepotKind::starts (generated mode)
  std::string planner = std::string(default_planner);
  PlannerOptions planner_options;
  int kappa = 4;                                    // κ of the κ-NN graph
  EdgeWeighting weighting = EdgeWeighting::binary;
  int threads = 0;                                  // planning threads; 0 = all cores
  // Generated mode on a map: each instance is N distinct sites of this pool
  // (env/site_pool.hpp), seen in the pool's fixed frame and planned on the
  // pool's distances (e.g. obstacle-aware); docks for `starts` are the pool's.
  std::shared_ptr<const SitePool> sites;
};

struct ObservationInfo {
  std::vector<std::string> names;   // per instance
  std::vector<double> scales;       // per instance: instance units per unit-square unit
  std::uint64_t seed = 0;           // the seed reset() was given
};

struct Observation {
  Batch waypoints;  // (M, N, 2), unit square
  ObservationInfo info;
};

struct StepResult {
  std::vector<Plan> plans;           // per instance: routes, route_lengths, cost (= R0), degenerate
  std::vector<MinCutTerms> mincut;   // per instance: Rc = Rcc + Rco on the given probabilities
  std::vector<bool> terminated;      // per instance; always true (one-shot episodes)

  double r0(int m) const { return plans[m].cost; }
  double rc(int m) const { return mincut[m].total(); }
  bool degenerate(int m) const { return plans[m].degenerate; }
};

class TaskAllocationEnv {
 public:
  // Generated mode: every reset(seed) draws M uniform instances exactly as
  // numpy.random.default_rng(seed).random((M, N, 2)) (then normalised); with
  // def.sites, M draws of N sites from one Pcg64(seed) stream (draw_sites).
  explicit TaskAllocationEnv(EnvDef def);
  // Fixed mode: the same instances at every reset (a validation set, TSPLIB
  // files); M = instances.size(), all of one size N. Each is normalised to the
  // unit square; its starts (if any) are used when problem.depot is `starts`.
  TaskAllocationEnv(EnvDef def, std::vector<Instance> instances);

  const Observation& reset(std::uint64_t seed);

  // allocation: M×N; probabilities: (M, N, K) rows summing to 1, or nullptr to
  // score Rc on the one-hot allocation. Throws mrta::Error on wrong shapes,
  // labels outside [0, K), non-finite probabilities, or a step before reset.
  const StepResult& step(const Labels& allocation, const Batch* probabilities = nullptr);

  const EnvDef& def() const { return def_; }
  int batch() const { return def_.batch; }
  int waypoints() const { return def_.waypoints; }
  int robots() const { return def_.problem.robots; }
  const Observation& observation() const { return observation_; }
  const DistanceMatrix& distances(int m) const { return distances_[m]; }
  // κ-NN graph over instance m's allocatable waypoints (a shared depot excluded),
  // in the order of allocatable_rows().
  const KnnGraph& graph(int m) const { return graphs_[m]; }
  const std::vector<int>& allocatable_rows() const { return allocatable_rows_; }

 private:
  void check_def() const;
  void start_workers();  // the pool and one Router per worker
  // Normalises, builds distances and graphs; `chosen` are the pool sites of each instance (map mode) or empty.
  void load(std::vector<Instance> instances, const std::vector<std::vector<int>>& chosen = {});

  EnvDef def_;
  bool generated_ = true;
  bool has_reset_ = false;
  std::uint64_t steps_ = 0;
  std::vector<Instance> fixed_;
  Observation observation_;
  std::vector<DistanceMatrix> distances_;
  std::vector<KnnGraph> graphs_;
  std::vector<int> allocatable_rows_;
  std::unique_ptr<WorkerPool> pool_;  // behind a pointer: the env stays movable
  std::vector<Router> routers_;       // one per worker thread
  StepResult result_;
  std::vector<Eigen::MatrixXd> assignment_scratch_;  // per instance, Rc's S
};

}  // namespace mrta
