// REINFORCE training of an allocation agent (paper Algorithm 1):
//   X ~ uniform instances (or sites of a map); logits = agent(X); S ~ policy(logits)
//   env.step(S, P) -> R0, Rc, degenerate;  R = (λ-1)·z(R0) - λ·Rc
//   loss = -mean(R · log p(S|X)) [+ λ·mean Rc(P) when Rc is a loss];  Adam step
// A run lives in one folder: config.json, metrics.csv, curve.svg and
// checkpoints/ with `latest.json` naming the newest complete checkpoint and
// `best.agent`, the weights of the lowest validation cost so far.
// Step t draws its instances from derive_seed(seed, 2t) and its samples from
// derive_seed(seed, 2t+1), so a resumed run retraces a straight one exactly.
#pragma once

#include <filesystem>
#include <memory>
#include <optional>
#include <vector>

#include "agents/agent.hpp"
#include "env/rollout/grid.hpp"
#include "env/task_allocation_env.hpp"
#include "learners/adam.hpp"
#include "learners/categorical_policy.hpp"
#include "learners/metrics.hpp"
#include "learners/progress.hpp"
#include "learners/train_def.hpp"
#include "solvers/allocator.hpp"

namespace mrta {

struct Evaluation {
  double mean_cost = 0.0;        // mean R0 over the validation set, unit-square units, degenerate = penalty
  double degenerate_rate = 0.0;  // share of degenerate plans
};

class Trainer {
 public:
  // Builds the agent (weights from derive_seed(seed, 0)), the training and
  // validation environments and the optimiser. Bad configuration: mrta::Error.
  // Training on a map, `map_progress` hears how far its grid distances are.
  explicit Trainer(TrainDef def, const rollout::DistanceProgress& map_progress = {});

  // One policy update; returns its metrics row (validation left empty).
  MetricsRow train_step();
  // Greedy decoding of the fixed validation set, and kmeans on the same set.
  Evaluation validate();
  const Evaluation& kmeans() const { return kmeans_; }
  // Any allocator on the same validation set, seeded with validation_seed.
  Evaluation evaluate_allocator(Allocator& allocator);

  // Trains to def.steps inside `dir`, validating, logging and checkpointing
  // as configured; `progress` may be null. With resume, continues from the
  // newest checkpoint in `dir` (whose config.json must match this TrainDef but
  // for steps and threads); without, `dir` must not hold a run already.
  void run(const std::filesystem::path& dir, bool resume, Progress* progress);

  int step() const { return step_; }
  Agent& agent() { return *agent_; }
  const TrainDef& def() const { return def_; }
  const SitePool* sites() const { return sites_.get(); }  // the map's site pool, or null
  const std::vector<MetricsRow>& metrics() const { return metrics_; }

  // Checkpoints of this trainer's state (agent + optimiser + step) into `dir`.
  void save_checkpoint(const std::filesystem::path& dir);
  void load_checkpoint(const std::filesystem::path& dir);

 private:
  TrainDef def_;
  WorkerPool agent_workers_;  // the agent's forward and backward; declared first, so it outlives the agent
  std::unique_ptr<Agent> agent_;
  std::shared_ptr<const SitePool> sites_;  // the map's sites (training on a scenario), else null
  TaskAllocationEnv env_, validation_env_;
  std::unique_ptr<Adam> adam_;
  CategoricalPolicy policy_;
  Labels labels_;
  Batch dlogits_, dprobabilities_;
  Eigen::MatrixXd rc_gradient_;
  Evaluation kmeans_;
  int step_ = 0;
  std::vector<MetricsRow> metrics_;
  std::optional<double> best_validation_;
};

// The config.json of a run, and back. Unknown or missing keys: mrta::Error naming the file.
std::string train_def_json(const TrainDef& def);
TrainDef read_train_def(const std::filesystem::path& path);

// The newest checkpoint's agent file of a run folder (checkpoints/latest.json).
std::filesystem::path latest_agent_checkpoint(const std::filesystem::path& dir);

}  // namespace mrta
