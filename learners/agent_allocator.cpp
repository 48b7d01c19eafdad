#include "learners/agent_allocator.hpp"

#include <cstdlib>

#include "agents/checkpoint.hpp"
#include "env/error.hpp"
#include "env/rng.hpp"
#include "learners/trainer.hpp"

namespace mrta {

namespace {
void set_depot_label(const ProblemDef& problem, std::vector<int>& labels) {
  if (problem.depot == DepotKind::shared) labels[problem.depot_index] = -1;
}
}  // namespace

void AgentAllocator::run_policy(const Points& points, const ProblemDef& problem) {
  if (agent_->dims().robots != problem.robots)
    throw Error("agent '" + agent_->name() + "' allocates to " + std::to_string(agent_->dims().robots) +
                " robots, the problem has " + std::to_string(problem.robots));
  const int n = static_cast<int>(points.rows());
  if (obs_.n != n) obs_ = Batch(1, n, 2);
  obs_.data = points;
  policy_.set_logits(agent_->forward(obs_));
}

std::vector<int> AgentAllocator::allocate(const Points& points, const ProblemDef& problem, std::uint64_t) {
  run_policy(points, problem);
  policy_.greedy(labels_);
  std::vector<int> row(labels_.data(), labels_.data() + labels_.size());
  set_depot_label(problem, row);
  return row;
}

std::vector<std::vector<int>> AgentAllocator::candidates(const Points& points, const ProblemDef& problem,
                                                         std::uint64_t seed, int count) {
  run_policy(points, problem);
  std::vector<std::vector<int>> result;
  for (int s = 0; s < count; ++s) {
    policy_.sample(derive_seed(seed, static_cast<std::uint64_t>(s)), labels_);
    std::vector<int> row(labels_.data(), labels_.data() + labels_.size());
    set_depot_label(problem, row);
    result.push_back(std::move(row));
  }
  return result;
}

std::filesystem::path default_models_dir() {
  if (const char* env = std::getenv("MRTA_MODELS"); env && *env) return env;
  return MRTA_DEFAULT_MODELS;
}

std::unique_ptr<Agent> resolve_agent(const std::string& spec, const std::filesystem::path& models_dir) {
  namespace fs = std::filesystem;
  if (fs::is_directory(spec)) return load_agent(latest_agent_checkpoint(spec));
  if (fs::exists(spec)) return load_agent(spec);
  const fs::path shipped = models_dir / (spec + ".agent");
  if (fs::exists(shipped)) return load_agent(shipped);
  std::string known;
  if (fs::is_directory(models_dir))
    for (const auto& entry : fs::directory_iterator(models_dir))
      if (entry.path().extension() == ".agent") known += (known.empty() ? "" : ", ") + entry.path().stem().string();
  throw Error("--agent " + spec + ": no such checkpoint file, training folder or shipped model (shipped in " +
              models_dir.string() + ": " + (known.empty() ? "none" : known) + ")");
}

}  // namespace mrta
