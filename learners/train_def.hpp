// Everything a training run is made of, with documented defaults (the paper's
// section V-A where it gives one). `mrta train` fills it from its flags.
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>

#include "agents/options.hpp"
#include "env/knn_graph.hpp"
#include "env/problem.hpp"
#include "learners/adam.hpp"
#include "learners/reward.hpp"
#include "solvers/planner.hpp"

namespace mrta {

struct TrainDef {
  std::string agent = "moe";             // registered agent name
  AgentOptions agent_options;            // its options; missing keys take the agent's defaults
  int waypoints = 50;                    // N of the generated training instances
  int steps = 1000;                      // policy updates (one batch each)
  int batch = 32;                        // M, instances per update
  ProblemDef problem;                    // K, objective, min_per_robot (free depots; see from_starts)
  std::string planner = std::string(default_planner);
  int kappa = 4;                         // κ of the κ-NN graph behind Rc
  AdamDef adam;                          // lr 0.01, β 0.9/0.999, gradient-norm clip 1
  RewardDef reward;                      // λ 0.5, penalty 10 (unit square), Rc as reward
  std::uint64_t seed = 0;                // weights, training instances and samples all derive from it
  int validate_every = 50;               // steps between greedy evaluations of the validation set
  int validation_size = 128;             // instances in the fixed validation set
  std::uint64_t validation_seed = 20240101;  // the validation set: default_rng(seed).random((V, N, 2))
  int checkpoint_every = 100;            // steps between checkpoints (and one at the end)
  int threads = 0;                       // planning threads; 0 = all cores (results do not depend on it)
  // Training on one map (env/rollout/map_sites.hpp): instances are drawn from
  // the sites of this scenario file, seen in the workspace frame. Empty: uniform
  // instances in the unit square, the paper's setting.
  std::string scenario;
  std::string distance = "euclidean";    // with a scenario: euclidean, or grid (around its obstacles)
  double site_spacing = 0.5;             // m between the map's lattice sites
  double grid_resolution = 0.1;          // m, the occupancy grid's cell side (--distance grid)
  bool from_starts = false;              // with a scenario: tours leave from and return to the robots' docks
};

}  // namespace mrta
