#include "env/task_allocation_env.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "env/error.hpp"
#include "env/generators.hpp"
#include "env/rng.hpp"

namespace mrta {

TaskAllocationEnv::TaskAllocationEnv(EnvDef def) : def_(std::move(def)) {
  check_def();
  start_workers();
}

TaskAllocationEnv::TaskAllocationEnv(EnvDef def, std::vector<Instance> instances) : def_(std::move(def)) {
  if (instances.empty()) throw Error("TaskAllocationEnv: the fixed instance set is empty");
  for (const auto& instance : instances) {
    validate(instance, instance.name);
    if (instance.size() != instances.front().size())
      throw Error("TaskAllocationEnv: instance '" + instance.name + "' has " + std::to_string(instance.size()) +
                  " waypoints, '" + instances.front().name + "' has " +
                  std::to_string(instances.front().size()) + "; a batch needs one size N");
  }
  if (def_.sites) throw Error("TaskAllocationEnv: a site pool draws generated instances; it cannot hold fixed ones");
  generated_ = false;
  def_.batch = static_cast<int>(instances.size());
  def_.waypoints = instances.front().size();
  check_def();
  start_workers();
  fixed_ = std::move(instances);
}

void TaskAllocationEnv::check_def() const {
  if (def_.batch < 1) throw Error("TaskAllocationEnv: batch must be at least 1 (got " + std::to_string(def_.batch) + ")");
  if (def_.kappa < 1) throw Error("TaskAllocationEnv: kappa must be at least 1 (got " + std::to_string(def_.kappa) + ")");
  if (def_.sites) {
    validate(*def_.sites);
    if (def_.waypoints > def_.sites->size())
      throw Error("TaskAllocationEnv: " + std::to_string(def_.waypoints) + " waypoints per instance, but map " +
                  def_.sites->name + " has only " + std::to_string(def_.sites->size()) + " sites");
  }
  const Points& docks = def_.sites ? def_.sites->starts : def_.starts;
  const int starts = def_.problem.depot == DepotKind::starts && generated_ ? static_cast<int>(docks.rows())
                                                                           : def_.problem.robots;
  validate(def_.problem, def_.waypoints, starts, "TaskAllocationEnv");
  make_planner(def_.planner, def_.planner_options);  // unknown names fail here, not at the first step
}

void TaskAllocationEnv::start_workers() {
  // More workers than instances would only wait.
  const int cores = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  pool_ = std::make_unique<WorkerPool>(std::min(def_.threads > 0 ? def_.threads : cores, def_.batch));
  routers_.clear();
  for (int w = 0; w < pool_->workers(); ++w) routers_.emplace_back(make_planner(def_.planner, def_.planner_options));
}

void TaskAllocationEnv::load(std::vector<Instance> instances, const std::vector<std::vector<int>>& chosen) {
  const int m_count = def_.batch, n = def_.waypoints;
  observation_.waypoints = Batch(m_count, n, 2);
  observation_.info.names.resize(m_count);
  observation_.info.scales.resize(m_count);
  distances_.resize(m_count);
  graphs_.resize(m_count);

  allocatable_rows_.clear();
  for (int i = 0; i < n; ++i)
    if (!(def_.problem.depot == DepotKind::shared && i == def_.problem.depot_index)) allocatable_rows_.push_back(i);

  pool_->run(m_count, [&](int m, int) {
    const Instance& instance = instances[m];
    const Normalisation norm = def_.sites ? def_.sites->frame : Normalisation::fit(instance.waypoints);
    const Points unit = norm.apply(instance.waypoints);
    observation_.waypoints.instance(m) = unit;
    observation_.info.names[m] = instance.name;
    observation_.info.scales[m] = norm.scale;

    Points nodes = unit;
    if (def_.problem.depot == DepotKind::starts) {
      if (instance.starts.rows() != def_.problem.robots)
        throw Error(instance.name + ": " + std::to_string(instance.starts.rows()) + " start positions for " +
                    std::to_string(def_.problem.robots) + " robots");
      nodes.conservativeResize(n + def_.problem.robots, 2);
      nodes.bottomRows(def_.problem.robots) = norm.apply(instance.starts);
    }
    distances_[m] = def_.sites ? site_distances(*def_.sites, chosen[m], def_.problem.depot == DepotKind::starts)
                               : DistanceMatrix(nodes);
    Points allocatable(static_cast<Eigen::Index>(allocatable_rows_.size()), 2);
    for (std::size_t r = 0; r < allocatable_rows_.size(); ++r) allocatable.row(r) = unit.row(allocatable_rows_[r]);
    graphs_[m] = knn_graph(allocatable, def_.kappa, def_.weighting);
  });
}

const Observation& TaskAllocationEnv::reset(std::uint64_t seed) {
  if (generated_ && def_.sites) {
    Pcg64 rng(seed);
    std::vector<Instance> instances(def_.batch);
    std::vector<std::vector<int>> chosen(def_.batch);
    for (int m = 0; m < def_.batch; ++m) {
      chosen[m] = draw_sites(*def_.sites, def_.waypoints, rng);
      instances[m].name = def_.sites->name + "-s" + std::to_string(seed) + "-" + std::to_string(m);
      instances[m].waypoints.resize(def_.waypoints, 2);
      for (int i = 0; i < def_.waypoints; ++i) instances[m].waypoints.row(i) = def_.sites->sites.row(chosen[m][i]);
      instances[m].starts = def_.sites->starts;
    }
    load(std::move(instances), chosen);
  } else if (generated_) {
    Pcg64 rng(seed);
    std::vector<Instance> instances(def_.batch);
    for (int m = 0; m < def_.batch; ++m) {
      instances[m].name = "uniform-s" + std::to_string(seed) + "-" + std::to_string(m);
      instances[m].waypoints = uniform_points(def_.waypoints, rng);
      // Docks share the generated waypoints' frame and are normalised with them.
      instances[m].starts = def_.starts;
    }
    load(std::move(instances));
  } else if (!has_reset_) {
    load(fixed_);
  }
  observation_.info.seed = seed;
  has_reset_ = true;
  steps_ = 0;
  return observation_;
}

const StepResult& TaskAllocationEnv::step(const Labels& allocation, const Batch* probabilities) {
  if (!has_reset_) throw Error("TaskAllocationEnv: step() called before reset()");
  const int m_count = def_.batch, n = def_.waypoints, k = def_.problem.robots;
  if (allocation.rows() != m_count || allocation.cols() != n)
    throw Error("TaskAllocationEnv: allocation has shape (" + std::to_string(allocation.rows()) + ", " +
                std::to_string(allocation.cols()) + "), expected (M, N) = (" + std::to_string(m_count) + ", " +
                std::to_string(n) + ")");
  if (probabilities) {
    if (probabilities->m != m_count || probabilities->n != n || probabilities->c != k)
      throw Error("TaskAllocationEnv: probabilities have shape (" + std::to_string(probabilities->m) + ", " +
                  std::to_string(probabilities->n) + ", " + std::to_string(probabilities->c) +
                  "), expected (M, N, K) = (" + std::to_string(m_count) + ", " + std::to_string(n) + ", " +
                  std::to_string(k) + ")");
    if (!probabilities->data.allFinite()) throw Error("TaskAllocationEnv: probabilities contain NaN or infinity");
  }
  for (int m = 0; m < m_count; ++m)
    validate_labels(std::span<const int>(allocation.row(m).data(), n), def_.problem, n,
                    "TaskAllocationEnv instance " + std::to_string(m));

  result_.plans.resize(m_count);
  result_.mincut.resize(m_count);
  result_.terminated.assign(m_count, true);
  assignment_scratch_.resize(m_count);

  const std::uint64_t step_seed = derive_seed(observation_.info.seed, steps_++);
  pool_->run(m_count, [&](int m, int worker) {
    const std::span<const int> labels(allocation.row(m).data(), n);
    routers_[worker].route(distances_[m], labels, def_.problem, derive_seed(step_seed, m), result_.plans[m]);

    Eigen::MatrixXd& s = assignment_scratch_[m];
    s.setZero(static_cast<Eigen::Index>(allocatable_rows_.size()), k);
    for (std::size_t r = 0; r < allocatable_rows_.size(); ++r) {
      const int i = allocatable_rows_[r];
      if (probabilities)
        s.row(r) = probabilities->instance(m).row(i);
      else
        s(r, labels[i]) = 1.0;
    }
    result_.mincut[m] = mincut_loss(graphs_[m], s);
  });
  return result_;
}

}  // namespace mrta
