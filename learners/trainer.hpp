// REINFORCE training of an allocation agent (paper Algorithm 1):
//   X ~ instances (uniform, clustered or mixed, or sites of a map), K and N per step;
//   logits = agent(features(X), robot tokens); S samples per instance ~ policy(logits)
//   env.step(S, P) -> R0, Rc, degenerate;  R = (λ-1)·z(R0) - λ·Rc  (z: the baseline, learners/reward.hpp)
//   loss = -mean(R · log p(S|X)) [+ λ·mean Rc(P) when Rc is a loss] - β·entropy;  Adam step
// A run lives in one folder: config.json, metrics.csv, validation.csv (every
// validation cell), curve.svg and checkpoints/ with `latest.json` naming the
// newest complete checkpoint and `best.agent`, the weights of the lowest
// validation cost so far. Every saved agent records what it was trained for.
// Step t draws its instances from derive_seed(seed, 2t) (and its K and N, when
// they range, from derive_seed(that, 1)) and its samples from derive_seed(seed, 2t+1),
// so a resumed run retraces a straight one exactly.
// Spread over a job's ranks (distributed/communicator.hpp, docs/scale-out.md),
// every rank draws the whole batch, forwards, samples and plans the instances
// of its gradient chunks (learners/chunked_pass.hpp), and the ranks exchange
// each row's R0, Rc and log p, so the baseline sees the whole batch; the
// chunks' gradients are summed in chunk order. Validation is split the same
// way. Weights and metrics (but wall time) are the same bits on any number of
// ranks; rank 0 alone writes the run folder.
#pragma once

#include <filesystem>
#include <functional>
#include <memory>
#include <string>
#include <optional>
#include <vector>

#include "agents/agent.hpp"
#include "distributed/communicator.hpp"
#include "env/rollout/grid.hpp"
#include "env/task_allocation_env.hpp"
#include "learners/adam.hpp"
#include "learners/categorical_policy.hpp"
#include "learners/chunked_pass.hpp"
#include "learners/metrics.hpp"
#include "learners/progress.hpp"
#include "learners/train_def.hpp"
#include "learners/warm_start.hpp"
#include "solvers/allocator.hpp"

namespace mrta {

// Bounds on a run's sizes, checked before anything is allocated: a step holds
// M·S allocations of N waypoints (and each instance's N×N distances).
inline constexpr int max_train_waypoints = 5000;  // N (the paper trains at 50 and 100)
inline constexpr int max_train_batch = 4096;      // M, and the validation set's instances per cell
inline constexpr int max_train_samples = 256;     // S per instance
inline constexpr int max_train_parameters = 10'000'000;  // the agent's (with gradients and Adam's moments: 320 MB)

struct Evaluation {
  double mean_cost = 0.0;        // mean R0 over the validation set, unit-square units, degenerate = penalty
  double degenerate_rate = 0.0;  // share of degenerate plans
};

// One part of the validation set: validation_size fixed instances of one
// distribution (or the map), K and N. The set is every distribution trained on
// (mixed: uniform and clustered) × up to 5 K of the range × up to 3 N of the
// range, each range's ends included; its cost is the mean over the cells.
struct ValidationCell {
  std::string distribution;
  int robots = 0, waypoints = 0;
};

// What this process's training steps cost and exchanged (wall time: it differs per run).
struct StepTraffic {
  int steps = 0;
  double seconds = 0.0;                // in train_step, exchanges included
  distributed::ExchangeStats exchange;  // the steps' exchanges only
};

struct CellEvaluation {
  ValidationCell cell;
  Evaluation agent, kmeans;
};

class Trainer {
 public:
  // Builds the agent (weights from derive_seed(seed, 0)), the training and
  // validation environments and the optimiser. Bad configuration: mrta::Error.
  // Training on a map, `map_progress` hears how far its grid distances are.
  // Collective over `job`: its ranks must be given the same TrainDef (checked,
  // but for threads) and take part in every call below but the accessors.
  // Without a job, the trainer is a job of one rank of its own.
  explicit Trainer(TrainDef def, const rollout::DistanceProgress& map_progress = {},
                   distributed::Communicator* job = nullptr);

  // One policy update; returns its metrics row (validation left empty).
  MetricsRow train_step();
  // Greedy decoding of the fixed validation set (the mean over its cells), and kmeans on the same set.
  Evaluation validate();
  const Evaluation& kmeans() const { return kmeans_; }
  // What --init-from set (none without it).
  const std::optional<WarmStartCounts>& warm_start_counts() const { return warm_start_; }
  // Any allocator on the same validation set, seeded with validation_seed.
  Evaluation evaluate_allocator(Allocator& allocator);
  const std::vector<ValidationCell>& validation_cells() const { return cells_; }
  // Per cell, of the last validate(): the agent's and kmeans' evaluations.
  const std::vector<CellEvaluation>& last_validation() const { return last_validation_; }
  // What the agent is being trained for (the record its checkpoints carry).
  const TrainedFor& trained_for() const { return trained_for_; }

  // Trains to def.steps inside `dir`, validating, logging and checkpointing
  // as configured; `progress` may be null. With resume, continues from the
  // newest checkpoint in `dir` (whose config.json must match this TrainDef but
  // for steps and threads), or from step 0 when the run there was stopped
  // before its first checkpoint; without, `dir` must not hold a checkpointed
  // run already. The folder is locked for the call (learners/run_lock.hpp),
  // and temporaries left by killed runs are removed first.
  void run(const std::filesystem::path& dir, bool resume, Progress* progress);

  int step() const { return step_; }
  Agent& agent() { return *agent_; }
  const Agent& agent() const { return *agent_; }
  const TrainDef& def() const { return def_; }
  const SitePool* sites() const { return sites_.get(); }  // the map's site pool, or null
  const std::vector<MetricsRow>& metrics() const { return metrics_; }
  // What run() warned about, in order (learners/frozen_run.hpp), also told to its Progress.
  const std::vector<std::string>& warnings() const { return warnings_; }
  const StepTraffic& step_traffic() const { return traffic_; }

  // Checkpoints of this trainer's state (agent + optimiser + step) into `dir`.
  void save_checkpoint(const std::filesystem::path& dir);
  void load_checkpoint(const std::filesystem::path& dir);

 private:
  ResetOptions step_shape(std::uint64_t t) const;  // K and N of step t
  // allocate(env, obs, labels, mine) fills the rows of this rank's instances `mine` of labels (M×N).
  using Allocate = std::function<void(TaskAllocationEnv&, const Observation&, Labels&, distributed::Share)>;
  Evaluation evaluate_cells(const Allocate& allocate, std::vector<Evaluation>* per_cell);
  bool writes() const { return job_.rank() == 0; }  // rank 0 alone writes the run folder
  void write_validation_csv(const std::filesystem::path& dir) const;

  // --init-from's model, read once before def_ (whose agent options follow it);
  // released once its weights are copied.
  std::unique_ptr<Agent> warm_source_;
  TrainDef def_;
  distributed::SoloCommunicator own_job_;  // the job when none is given
  distributed::Communicator& job_;
  WorkerPool agent_workers_;  // the agent's forward and backward; declared first, so it outlives the agent
  std::unique_ptr<Agent> agent_;
  std::optional<WarmStartCounts> warm_start_;
  TrainedFor trained_for_;
  std::shared_ptr<const SitePool> sites_;  // the map's sites (training on a scenario), else null
  TaskAllocationEnv env_;
  std::vector<ValidationCell> cells_;
  std::vector<std::unique_ptr<TaskAllocationEnv>> validation_envs_;  // one per distribution of cells_
  std::vector<int> cell_env_;                                       // cells_[c] is drawn by validation_envs_[cell_env_[c]]
  std::unique_ptr<Adam> adam_;
  ChunkedPass pass_;  // the agent's forward and backward, in gradient chunks over the job's ranks
  CategoricalPolicy policy_;
  Labels labels_;
  Batch dlogits_, dprobabilities_;
  Eigen::MatrixXd rc_gradient_;
  Evaluation kmeans_;
  std::vector<Evaluation> kmeans_cells_;
  std::vector<CellEvaluation> last_validation_;
  std::vector<std::string> validation_log_;  // validation.csv's rows: every validation of every cell
  int step_ = 0;
  StepTraffic traffic_;
  std::vector<MetricsRow> metrics_;
  std::vector<std::string> warnings_;
  std::optional<double> best_validation_;
};

// The config.json of a run, and back. Unknown or missing keys: mrta::Error naming the file.
std::string train_def_json(const TrainDef& def);
// The title of a run's curve.svg: agent, N and K (or their ranges), objective, depot.
std::string curve_title(const TrainDef& def);

// The run's config.toml: its settings as `mrta train` flags (keys are the flag
// names), for `mrta train --config FILE` to repeat the run. beta1/beta2 have no flag.
std::string train_def_toml(const TrainDef& def);
TrainDef read_train_def(const std::filesystem::path& path);

// The newest checkpoint's agent file of a run folder (checkpoints/latest.json).
std::filesystem::path latest_agent_checkpoint(const std::filesystem::path& dir);

}  // namespace mrta
