// A trained agent as an allocator, so `mrta solve --agent` and the baselines
// share one code path: greedy decoding by default, or candidates for best-of-S
// (each view's greedy allocation, then samples of its policy), optionally over
// the 8 symmetries of the unit square (--augment 8, as POMO does).
//
// The agent sees the features it was trained on: its waypoint layout and, if
// it reads them, robot tokens (a dock per robot for DepotKind::starts, from
// set_docks). A model run on a problem it was not trained for is an error
// (another depot kind, a K outside its range) unless forced; a softer misfit
// (another objective, N or min_per_robot) is a warning, kept in warnings().
// Every allocation it returns meets min_per_robot: a degenerate one is
// repaired with enforce_min_per_robot.
#pragma once

#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "agents/agent.hpp"
#include "learners/categorical_policy.hpp"
#include "solvers/allocator.hpp"

namespace mrta {

struct InferenceDef {
  int augment = 1;     // views: 1 (as given) or 8 (every symmetry of the unit square, the identity first)
  bool force = false;  // run on a problem the record says the model was not trained for
};

class AgentAllocator final : public Allocator {
 public:
  explicit AgentAllocator(std::unique_ptr<Agent> agent, InferenceDef def = {});

  std::string_view name() const override { return agent_->name(); }
  void set_docks(const Points& docks) override { docks_ = docks; }
  // The greedy labels of the first view; a shared depot gets -1.
  std::vector<int> allocate(const Points& points, const ProblemDef& problem, std::uint64_t seed) override;
  // `count` candidates per view, all from one forward pass: its greedy
  // allocation, then count - 1 samples (view v's sample s from derive_seed(seed, v·count + s)).
  std::vector<std::vector<int>> candidates(const Points& points, const ProblemDef& problem, std::uint64_t seed,
                                           int count) override;
  int views() const override { return def_.augment; }
  // One draw from the policy of the first view (a bench repetition).
  std::vector<int> sample(const Points& points, const ProblemDef& problem, std::uint64_t seed);

  Agent& agent() { return *agent_; }
  const std::vector<std::string>& warnings() const { return warnings_; }

 private:
  void run_policy(const Points& points, const ProblemDef& problem, int views);  // one forward pass into policy_
  std::vector<int> finish(const Points& points, const ProblemDef& problem, const Labels& labels, Eigen::Index row) const;
  std::unique_ptr<Agent> agent_;
  InferenceDef def_;
  Points docks_ = Points(0, 2);
  std::vector<std::string> warnings_;
  Batch obs_, robots_;
  CategoricalPolicy policy_;
  Labels labels_;
};

// The agent behind `--agent SPEC`: a checkpoint file, a training folder (its
// checkpoints/best.agent, the weights of its best validation; its newest
// checkpoint if it has no best yet), or the name of a shipped model in
// `models_dir` (models/<name>.agent). `loaded` (if given) receives the file
// read. Not found: mrta::Error listing the shipped names.
std::unique_ptr<Agent> resolve_agent(const std::string& spec, const std::filesystem::path& models_dir,
                                     std::filesystem::path* loaded = nullptr);

// Whether `agent` may be asked for `problem` on `waypoints` waypoints without
// --force: its K (a fixed-K agent), and its training record's depot kind and K range.
bool fits_problem(const Agent& agent, const ProblemDef& problem, int waypoints);

// MRTA_MODELS if set; else, for an installed program, share/mrta/models beside
// its bin/ folder; else the models/ folder of the source tree this was built from.
std::filesystem::path default_models_dir();

// The shipped models in `models_dir` (*.agent), sorted by name.
std::vector<std::filesystem::path> shipped_models(const std::filesystem::path& models_dir);

// Point (x, y) of the unit square under symmetry `view` in [0, 8): view 0 is
// the identity, 1-3 the rotations by 90°, 180°, 270°, 4-7 those after a mirror.
Points symmetric_view(const Points& unit, int view);

}  // namespace mrta
