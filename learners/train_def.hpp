// Everything a training run is made of, with documented defaults (the paper's
// section V-A where it gives one). `mrta train` fills it from its flags.
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>

#include "agents/options.hpp"
#include "env/generators.hpp"
#include "env/knn_graph.hpp"
#include "env/problem.hpp"
#include "learners/adam.hpp"
#include "learners/reward.hpp"
#include "solvers/planner.hpp"

namespace mrta {

// Where robots leave from in generated training instances.
enum class TrainDepot {
  none,   // free depots (the paper's)
  first,  // waypoint 0 of every instance is the shared depot (DAN, Equity-Transformer, RL4CO)
};
enum class TrainStarts {
  none,
  random,  // K docks drawn uniformly per instance; tours leave from and return to them
};

TrainDepot parse_train_depot(std::string_view name);    // "none" | "first"; else mrta::Error
TrainStarts parse_train_starts(std::string_view name);  // "none" | "random"; else mrta::Error

struct TrainDef {
  std::string agent = "moe";             // registered agent name
  AgentOptions agent_options;            // its options; missing keys take the agent's defaults
  std::string init_from;                 // start from these weights (learners/warm_start.hpp); empty: seeded init
  int waypoints = 50;                    // N of the generated training instances
  int waypoints_max = 0;                 // > waypoints: N drawn per step uniformly from [waypoints, waypoints_max]
  int steps = 1000;                      // policy updates (one batch each)
  int batch = 32;                        // M, instances per update
  ProblemDef problem;                    // K, objective, min_per_robot, open (depot kinds below)
  int robots_max = 0;                    // > problem.robots: K drawn per step uniformly from [robots, robots_max]
  TrainDepot depot = TrainDepot::none;
  TrainStarts starts = TrainStarts::none;
  Distribution distribution = Distribution::uniform;  // of training and validation instances
  std::string planner = std::string(default_planner);
  int kappa = 4;                         // κ of the κ-NN graph behind Rc
  AdamDef adam;                          // lr 0.01, β 0.9/0.999, gradient-norm clip 1
  std::string lr_schedule = "constant";  // constant, or cosine: lr·(1 + cos(π·(t−1)/steps))/2 at step t
  RewardDef reward;                      // λ 0.5, penalty 10 (unit square), Rc as reward, batch baseline
  int samples_per_instance = 1;          // S allocations sampled from each instance's policy per step
  double entropy = 0.0;                  // β of the entropy bonus: loss −= β·mean per-waypoint entropy
  std::uint64_t seed = 0;                // weights, training instances and samples all derive from it
  int validate_every = 50;               // steps between greedy evaluations of the validation set
  int validation_size = 128;             // instances per validation cell (a distribution × K × N)
  std::uint64_t validation_seed = 20240101;  // a uniform cell: default_rng(seed).random((V, N, 2))
  int checkpoint_every = 100;            // steps between checkpoints (and one at the end)
  int threads = 0;                       // planning threads; 0 = all cores (results do not depend on it)
  // Instances per gradient chunk: each chunk is one forward and backward of the
  // agent, and the chunks' gradients are summed in a fixed order, so a run
  // spread over R ranks (up to one per chunk) trains the same bits as one
  // process (learners/chunked_pass.hpp). 0: the whole batch as one chunk (runs
  // configured before chunks).
  int gradient_chunk = 8;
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
