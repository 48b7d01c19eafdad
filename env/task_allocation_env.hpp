// TaskAllocationEnv: the Gym-style, batched, one-shot environment of the paper.
//
//   reset(seed[, {K, N}]) -> observation: M instances of N waypoints in the unit square
//                  (uniform, clustered or mixed, or drawn from a map's site pool with its
//                  own distances), with their features (M, N, F) and robot tokens (M, K, G)
//                  in the layouts of env/features.hpp
//   step(allocation (M·S, N) labels in [0, K), probabilities (M, N, K))
//        -> per row (S samples of each instance, row m·S + s): tours, their lengths,
//           R0, Rc, degenerate, terminated = true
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
#include "env/features.hpp"
#include "env/generators.hpp"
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
  bool random_starts = false;                       // generated, DepotKind::starts: K docks uniform per instance instead
  Distribution distribution = Distribution::uniform;  // generated mode's waypoints
  WaypointLayout features = WaypointLayout::xy;     // the observation's waypoint features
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
  Batch features;   // (M, N, F), EnvDef::features (env/features.hpp)
  Batch robots;     // (M, K, G), robot tokens (env/features.hpp); K = robots.n
  std::vector<Points> docks;      // per instance: its K×2 docks in the unit square (0×2 without)
  ObservationInfo info;
};

// What one reset may change; 0 keeps the EnvDef's value (generated mode only for waypoints).
struct ResetOptions {
  int robots = 0;     // K of this reset's problem
  int waypoints = 0;  // N of this reset's instances
};

// The instances a step plans: [first, first + count), count < 0 for all of them.
// A job spread over ranks plans each rank's share (learners/trainer.hpp).
struct InstanceRange {
  int first = 0, count = -1;
};

struct StepResult {
  std::vector<Plan> plans;           // per row: routes, route_lengths, cost (= R0), degenerate
  std::vector<MinCutTerms> mincut;   // per row: Rc = Rcc + Rco on its instance's probabilities (or its one-hot labels)
  std::vector<bool> terminated;      // per row; always true (one-shot episodes)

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

  // A problem that cannot be posed with the options (N < K, K docks missing, a
  // new N in fixed mode): mrta::Error, and the previous reset stays in force.
  const Observation& reset(std::uint64_t seed, const ResetOptions& options = {});

  // allocation: (M·S)×N for S >= 1 samples per instance, row m·S + s for
  // instance m; probabilities: (M, N, K) rows summing to 1, or nullptr to score
  // Rc on each row's one-hot allocation. Row r's tours are seeded with
  // derive_seed(step seed, r). Throws mrta::Error on wrong shapes, labels
  // outside [0, K), non-finite probabilities, or a step before reset.
  // With `instances`, only their rows are checked and planned (with the same
  // seeds as in a whole step); the result's other rows are left unspecified.
  const StepResult& step(const Labels& allocation, const Batch* probabilities = nullptr, InstanceRange instances = {});

  const EnvDef& def() const { return def_; }
  int batch() const { return def_.batch; }
  int waypoints() const { return waypoints_; }  // N of the last reset
  int robots() const { return problem_.robots; }  // K of the last reset
  const ProblemDef& problem() const { return problem_; }  // the last reset's
  const Observation& observation() const { return observation_; }
  const DistanceMatrix& distances(int m) const { return distances_[m]; }
  // κ-NN graph over instance m's allocatable waypoints (a shared depot excluded),
  // in the order of allocatable_rows().
  // Built on first use (not thread-safe: call it from one thread at a time).
  const KnnGraph& graph(int m) const;
  const std::vector<int>& allocatable_rows() const { return allocatable_rows_; }

 private:
  void check_def() const;
  void check_problem(const ProblemDef& problem, int waypoints) const;
  void start_workers();  // the pool and one Router per worker
  // Normalises, builds distances and graphs; `chosen` are the pool sites of each instance (map mode) or empty.
  void load(std::vector<Instance> instances, const std::vector<std::vector<int>>& chosen = {});

  EnvDef def_;
  ProblemDef problem_;  // def_.problem with the last reset's K
  int waypoints_ = 0;   // the last reset's N
  bool generated_ = true;
  bool has_reset_ = false;
  std::uint64_t steps_ = 0;
  std::vector<Instance> fixed_;
  Observation observation_;
  std::vector<DistanceMatrix> distances_;
  void build_graph(int m) const;     // graphs_[m], unless built since the last reset
  mutable std::vector<KnnGraph> graphs_;
  mutable std::vector<char> graph_built_;
  std::vector<int> allocatable_rows_;
  std::unique_ptr<WorkerPool> pool_;  // behind a pointer: the env stays movable
  std::vector<Router> routers_;       // one per worker thread
  std::vector<TourMemo> memos_;       // one per worker thread: the tours of the instance it plans
  StepResult result_;
  std::vector<Eigen::MatrixXd> assignment_scratch_;  // per instance, Rc's S
};

}  // namespace mrta
