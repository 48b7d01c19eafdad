#include "learners/agent_allocator.hpp"

#include <algorithm>
#include <cstdlib>

#include "agents/checkpoint.hpp"
#include "env/error.hpp"
#include "env/features.hpp"
#include "env/rng.hpp"
#include "learners/trainer.hpp"

namespace mrta {

AgentAllocator::AgentAllocator(std::unique_ptr<Agent> agent, InferenceDef def) : agent_(std::move(agent)), def_(def) {
  if (def_.augment != 1 && def_.augment != 8)
    throw Error("--augment must be 1 or 8 (the symmetries of the unit square), got " + std::to_string(def_.augment));
}

Points symmetric_view(const Points& unit, int view) {
  Points out(unit.rows(), 2);
  const auto x = unit.col(0).array(), y = unit.col(1).array();
  // Rotations by quarter turns about the square's centre, then the same after mirroring x.
  const bool mirror = view >= 4;
  const Eigen::ArrayXd mx = mirror ? (1.0 - x).eval() : Eigen::ArrayXd(x);
  switch (view % 4) {
    case 0: out.col(0) = mx; out.col(1) = y; break;
    case 1: out.col(0) = 1.0 - y; out.col(1) = mx; break;
    case 2: out.col(0) = 1.0 - mx; out.col(1) = 1.0 - y; break;
    default: out.col(0) = y; out.col(1) = 1.0 - mx; break;
  }
  return out;
}

void AgentAllocator::run_policy(const Points& points, const ProblemDef& problem, int views) {
  const int n = static_cast<int>(points.rows()), k = problem.robots;
  if (!agent_->any_robots() && agent_->dims().robots != k)
    throw Error("agent '" + agent_->name() + "' allocates to " + std::to_string(agent_->dims().robots) +
                " robots, the problem has " + std::to_string(k));
  if (agent_->trained_for()) {
    const FitCheck fit = check_fit(*agent_->trained_for(), problem, n);
    if (!fit.errors.empty() && !def_.force) {
      std::string why;
      for (const auto& e : fit.errors) why += (why.empty() ? "" : "; ") + e;
      throw Error("agent '" + agent_->name() + "' was " + why + " (--force runs it anyway)");
    }
    warnings_ = fit.warnings;
    if (def_.force) warnings_.insert(warnings_.end(), fit.errors.begin(), fit.errors.end());
  }
  const bool docks = problem.depot == DepotKind::starts;
  if (docks && docks_.rows() != k)
    throw Error("agent '" + agent_->name() + "': " + std::to_string(docks_.rows()) + " docks for " +
                std::to_string(k) + " robots");
  const WaypointLayout layout = agent_->waypoint_layout();
  if (obs_.m != views || obs_.n != n || obs_.c != feature_count(layout)) obs_ = Batch(views, n, feature_count(layout));
  if (robots_.m != views || robots_.n != k) robots_ = Batch(views, k, robot_feature_count());
  for (int v = 0; v < views; ++v) {
    const Points seen = symmetric_view(points, v);
    const Points seen_docks = docks ? symmetric_view(docks_, v) : Points(0, 2);
    waypoint_features(layout, seen, problem, seen_docks, obs_.instance(v));
    robot_features(seen, problem, seen_docks, robots_.instance(v));
  }
  policy_.set_logits(agent_->forward(obs_, robots_));
}

// Row `row` of labels as an allocation: the shared depot gets -1, and a degenerate allocation is repaired.
std::vector<int> AgentAllocator::finish(const Points& points, const ProblemDef& problem, const Labels& labels,
                                        Eigen::Index row) const {
  std::vector<int> out(labels.row(row).data(), labels.row(row).data() + labels.cols());
  if (problem.depot == DepotKind::shared) out[static_cast<std::size_t>(problem.depot_index)] = -1;
  enforce_min_per_robot(points, problem, out);
  return out;
}

std::vector<int> AgentAllocator::allocate(const Points& points, const ProblemDef& problem, std::uint64_t) {
  run_policy(points, problem, 1);
  policy_.greedy(labels_);
  return finish(points, problem, labels_, 0);
}

std::vector<int> AgentAllocator::sample(const Points& points, const ProblemDef& problem, std::uint64_t seed) {
  run_policy(points, problem, 1);
  policy_.sample(derive_seed(seed, 0), labels_);
  return finish(points, problem, labels_, 0);
}

std::vector<std::vector<int>> AgentAllocator::candidates(const Points& points, const ProblemDef& problem,
                                                         std::uint64_t seed, int count) {
  const int views = def_.augment;
  run_policy(points, problem, views);
  std::vector<std::vector<int>> result;
  Labels greedy;
  policy_.greedy(greedy);
  if (count > 1) policy_.sample(seed, labels_, count - 1);
  for (int v = 0; v < views; ++v) {
    result.push_back(finish(points, problem, greedy, v));
    for (int s = 0; s + 1 < count; ++s) result.push_back(finish(points, problem, labels_, v * (count - 1) + s));
  }
  return result;
}

bool fits_problem(const Agent& agent, const ProblemDef& problem, int waypoints) {
  if (!agent.any_robots() && agent.dims().robots != problem.robots) return false;
  return !agent.trained_for() || check_fit(*agent.trained_for(), problem, waypoints).errors.empty();
}

std::filesystem::path default_models_dir() {
  if (const char* env = std::getenv("MRTA_MODELS"); env && *env) return env;
  // Installed (`cmake --install`), <prefix>/bin/mrta finds <prefix>/share/mrta/models, wherever the prefix is.
  std::error_code error;
  const auto program = std::filesystem::read_symlink("/proc/self/exe", error);
  if (!error) {
    const auto installed = program.parent_path().parent_path() / "share" / "mrta" / "models";
    if (std::filesystem::is_directory(installed, error)) return installed;
  }
  return MRTA_DEFAULT_MODELS;
}

std::vector<std::filesystem::path> shipped_models(const std::filesystem::path& models_dir) {
  std::vector<std::filesystem::path> models;
  std::error_code error;
  if (std::filesystem::is_directory(models_dir, error))
    for (const auto& entry : std::filesystem::directory_iterator(models_dir, error))
      if (entry.path().extension() == ".agent") models.push_back(entry.path());
  std::sort(models.begin(), models.end());
  return models;
}

std::unique_ptr<Agent> resolve_agent(const std::string& spec, const std::filesystem::path& models_dir,
                                     std::filesystem::path* loaded) {
  namespace fs = std::filesystem;
  fs::path file;
  if (fs::is_directory(spec)) {
    const fs::path best = fs::path(spec) / "checkpoints" / "best.agent";
    file = fs::exists(best) ? best : latest_agent_checkpoint(spec);
  } else if (fs::exists(spec)) {
    file = spec;
  } else if (fs::exists(models_dir / (spec + ".agent"))) {
    file = models_dir / (spec + ".agent");
  } else {
    std::string known;
    for (const auto& model : shipped_models(models_dir)) known += (known.empty() ? "" : ", ") + model.stem().string();
    throw Error("--agent " + spec + ": no such checkpoint file, training folder or shipped model (shipped in " +
                models_dir.string() + ": " + (known.empty() ? "none" : known) + ")");
  }
  if (loaded) *loaded = file;
  return load_agent(file);
}

}  // namespace mrta
