// A trained agent as an allocator, so `mrta solve --agent` and the baselines
// share one code path: greedy decoding by default, or samples of the policy
// for best-of-S.
#pragma once

#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "agents/agent.hpp"
#include "learners/categorical_policy.hpp"
#include "solvers/allocator.hpp"

namespace mrta {

class AgentAllocator final : public Allocator {
 public:
  explicit AgentAllocator(std::unique_ptr<Agent> agent) : agent_(std::move(agent)) {}

  std::string_view name() const override { return agent_->name(); }
  // Greedy labels; a shared depot gets -1. The agent's K must equal the problem's.
  std::vector<int> allocate(const Points& points, const ProblemDef& problem, std::uint64_t seed) override;
  // `count` samples of the policy, all from one forward pass.
  std::vector<std::vector<int>> candidates(const Points& points, const ProblemDef& problem, std::uint64_t seed,
                                           int count) override;

  Agent& agent() { return *agent_; }

 private:
  void run_policy(const Points& points, const ProblemDef& problem);  // one forward pass into policy_
  std::unique_ptr<Agent> agent_;
  Batch obs_;
  CategoricalPolicy policy_;
  Labels labels_;
};

// The agent behind `--agent SPEC`: a checkpoint file, a training folder (its
// newest checkpoint), or the name of a shipped model in `models_dir`
// (models/<name>.agent). Not found: mrta::Error listing the shipped names.
std::unique_ptr<Agent> resolve_agent(const std::string& spec, const std::filesystem::path& models_dir);

// MRTA_MODELS if set, else the models/ folder of the source tree this was built from.
std::filesystem::path default_models_dir();

}  // namespace mrta
