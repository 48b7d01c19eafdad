#include "env/task_allocation_env.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "env/error.hpp"
#include "env/generators.hpp"
#include "env/rng.hpp"

namespace mrta {

TaskAllocationEnv::TaskAllocationEnv(EnvDef def)
    : def_(std::move(def)), problem_(def_.problem), waypoints_(def_.waypoints) {
  check_def();
  start_workers();
}

TaskAllocationEnv::TaskAllocationEnv(EnvDef def, std::vector<Instance> instances) : def_(std::move(def)) {
  if (instances.empty()) throw Error("environment: the fixed instance set is empty");
  for (const auto& instance : instances) {
    validate(instance, instance.name);
    if (instance.size() != instances.front().size())
      throw Error("environment: instance '" + instance.name + "' has " + std::to_string(instance.size()) +
                  " waypoints, '" + instances.front().name + "' has " +
                  std::to_string(instances.front().size()) + "; a batch needs one size N");
  }
  if (def_.sites) throw Error("environment: a site pool draws generated instances; it cannot hold fixed ones");
  generated_ = false;
  def_.batch = static_cast<int>(instances.size());
  def_.waypoints = instances.front().size();
  problem_ = def_.problem;
  waypoints_ = def_.waypoints;
  fixed_ = std::move(instances);
  check_def();
  start_workers();
}

void TaskAllocationEnv::check_def() const {
  if (def_.batch < 1) throw Error("environment: batch must be at least 1 (got " + std::to_string(def_.batch) + ")");
  if (def_.kappa < 1) throw Error("environment: kappa must be at least 1 (got " + std::to_string(def_.kappa) + ")");
  if (def_.sites) {
    validate(*def_.sites);
    if (def_.random_starts) throw Error("environment: a map's docks are its own; random starts need generated instances");
  }
  if (def_.random_starts && def_.problem.depot != DepotKind::starts)
    throw Error("environment: random starts are docks, so the depot kind must be `starts`");
  check_problem(def_.problem, def_.waypoints);
  make_planner(def_.planner, def_.planner_options);  // unknown names fail here, not at the first step
}

void TaskAllocationEnv::check_problem(const ProblemDef& problem, int waypoints) const {
  if (def_.sites && waypoints > def_.sites->size())
    throw Error(std::to_string(waypoints) + " waypoints per instance, but map " + def_.sites->name + " has only " +
                std::to_string(def_.sites->size()) + " sites");
  const Points& docks = def_.sites ? def_.sites->starts : def_.starts;
  // Fixed instances bring their own docks (checked per instance when loaded); random ones are drawn K at a time.
  const int starts = problem.depot == DepotKind::starts && generated_ && !def_.random_starts
                         ? static_cast<int>(docks.rows())
                         : problem.robots;
  validate(problem, waypoints, starts, "training problem");
  if (!generated_ && problem.depot == DepotKind::starts)
    for (const auto& instance : fixed_)
      if (instance.starts.rows() != problem.robots)
        throw Error(instance.name + ": " + std::to_string(instance.starts.rows()) + " start positions for " +
                    std::to_string(problem.robots) + " robots");
}

void TaskAllocationEnv::start_workers() {
  // More workers than instances would only wait.
  const int cores = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  pool_ = std::make_unique<WorkerPool>(std::min(def_.threads > 0 ? def_.threads : cores, def_.batch));
  routers_.clear();
  for (int w = 0; w < pool_->workers(); ++w) routers_.emplace_back(make_planner(def_.planner, def_.planner_options));
  memos_.assign(static_cast<std::size_t>(pool_->workers()), TourMemo{});
}

void TaskAllocationEnv::load(std::vector<Instance> instances, const std::vector<std::vector<int>>& chosen) {
  const int m_count = def_.batch, n = waypoints_, k = problem_.robots;
  observation_.waypoints = Batch(m_count, n, 2);
  observation_.features = Batch(m_count, n, feature_count(def_.features));
  observation_.robots = Batch(m_count, k, robot_feature_count());
  observation_.docks.resize(m_count);
  observation_.info.names.resize(m_count);
  observation_.info.scales.resize(m_count);
  distances_.resize(m_count);
  graphs_.resize(m_count);
  graph_built_.assign(m_count, 0);  // built when first needed: a rank of a spread job plans only its share

  allocatable_rows_.clear();
  for (int i = 0; i < n; ++i)
    if (!(problem_.depot == DepotKind::shared && i == problem_.depot_index)) allocatable_rows_.push_back(i);

  const bool with_starts = problem_.depot == DepotKind::starts;
  pool_->run(m_count, [&](int m, int) {
    const Instance& instance = instances[m];
    const Normalisation norm = def_.sites ? def_.sites->frame : Normalisation::fit(instance.waypoints);
    const Points unit = norm.apply(instance.waypoints);
    const Points docks = with_starts ? norm.apply(instance.starts) : Points(0, 2);
    observation_.waypoints.instance(m) = unit;
    waypoint_features(def_.features, unit, problem_, docks, observation_.features.instance(m));
    robot_features(unit, problem_, docks, observation_.robots.instance(m));
    observation_.docks[m] = docks;
    observation_.info.names[m] = instance.name;
    observation_.info.scales[m] = norm.scale;

    Points nodes = unit;
    if (with_starts) {
      nodes.conservativeResize(n + k, 2);
      nodes.bottomRows(k) = docks;
    }
    distances_[m] = def_.sites ? site_distances(*def_.sites, chosen[m], with_starts) : DistanceMatrix(nodes);
  });
}

void TaskAllocationEnv::build_graph(int m) const {
  if (graph_built_[m]) return;
  const auto unit = observation_.waypoints.instance(m);
  Points allocatable(static_cast<Eigen::Index>(allocatable_rows_.size()), 2);
  for (std::size_t r = 0; r < allocatable_rows_.size(); ++r) allocatable.row(r) = unit.row(allocatable_rows_[r]);
  graphs_[m] = knn_graph(allocatable, def_.kappa, def_.weighting);
  graph_built_[m] = 1;
}

const KnnGraph& TaskAllocationEnv::graph(int m) const {
  build_graph(m);
  return graphs_[m];
}

const Observation& TaskAllocationEnv::reset(std::uint64_t seed, const ResetOptions& options) {
  ProblemDef problem = def_.problem;
  if (options.robots != 0) problem.robots = options.robots;
  const int n = options.waypoints != 0 ? options.waypoints : def_.waypoints;
  if (!generated_ && n != def_.waypoints)
    throw Error("environment: the fixed instances have " + std::to_string(def_.waypoints) + " waypoints; a reset cannot ask for " +
                std::to_string(n));
  check_problem(problem, n);
  const bool reshaped = problem.robots != problem_.robots || n != waypoints_;
  problem_ = problem;
  waypoints_ = n;

  if (generated_) {
    Pcg64 rng(seed);
    std::vector<Instance> instances(def_.batch);
    std::vector<std::vector<int>> chosen(def_.sites ? def_.batch : 0);
    for (int m = 0; m < def_.batch; ++m) {
      Instance& instance = instances[m];
      if (def_.sites) {
        chosen[m] = draw_sites(*def_.sites, n, rng);
        instance.name = def_.sites->name + "-s" + std::to_string(seed) + "-" + std::to_string(m);
        instance.waypoints.resize(n, 2);
        for (int i = 0; i < n; ++i) instance.waypoints.row(i) = def_.sites->sites.row(chosen[m][i]);
        instance.starts = def_.sites->starts;
        continue;
      }
      Distribution drawn = def_.distribution;
      instance.waypoints = draw_points(def_.distribution, n, rng, &drawn);
      instance.name = std::string(to_string(drawn)) + "-s" + std::to_string(seed) + "-" + std::to_string(m);
      // Docks share the generated waypoints' frame and are normalised with them.
      instance.starts = def_.random_starts ? uniform_points(problem_.robots, rng) : def_.starts;
    }
    load(std::move(instances), chosen);
  } else if (!has_reset_ || reshaped) {
    load(fixed_);
  }
  observation_.info.seed = seed;
  has_reset_ = true;
  steps_ = 0;
  return observation_;
}

const StepResult& TaskAllocationEnv::step(const Labels& allocation, const Batch* probabilities, InstanceRange instances) {
  if (!has_reset_) throw Error("environment: step() called before reset()");
  const int m_count = def_.batch, n = waypoints_, k = problem_.robots;
  const int rows = static_cast<int>(allocation.rows());
  if (rows < m_count || rows % m_count != 0 || allocation.cols() != n)
    throw Error("environment: allocation has shape (" + std::to_string(allocation.rows()) + ", " +
                std::to_string(allocation.cols()) + "), expected (M·S, N) = (a multiple of " + std::to_string(m_count) +
                ", " + std::to_string(n) + ")");
  const int samples = rows / m_count;
  if (instances.count < 0) instances = {0, m_count};
  if (instances.first < 0 || instances.first + instances.count > m_count)
    throw Error("environment: instances [" + std::to_string(instances.first) + ", " +
                std::to_string(instances.first + instances.count) + ") are not within the batch's " +
                std::to_string(m_count));
  const int first_row = instances.first * samples, planned_rows = instances.count * samples;
  if (probabilities) {
    if (probabilities->m != m_count || probabilities->n != n || probabilities->c != k)
      throw Error("environment: probabilities have shape (" + std::to_string(probabilities->m) + ", " +
                  std::to_string(probabilities->n) + ", " + std::to_string(probabilities->c) +
                  "), expected (M, N, K) = (" + std::to_string(m_count) + ", " + std::to_string(n) + ", " +
                  std::to_string(k) + ")");
    if (!probabilities->data.allFinite()) throw Error("environment: probabilities contain NaN or infinity");
  }
  for (int r = first_row; r < first_row + planned_rows; ++r)
    validate_labels(std::span<const int>(allocation.row(r).data(), n), problem_, n,
                    samples == 1 ? "allocation of instance " + std::to_string(r)
                                 : "allocation of instance " + std::to_string(r / samples) + ", sample " +
                                       std::to_string(r % samples));

  result_.plans.resize(rows);
  result_.mincut.resize(rows);
  result_.terminated.assign(rows, true);
  assignment_scratch_.resize(rows);

  pool_->run(instances.count, [&](int i, int) { build_graph(instances.first + i); });
  const std::uint64_t step_seed = derive_seed(observation_.info.seed, steps_++);
  auto plan_row = [&](int r, int worker, TourMemo* memo) {
    const int m = r / samples;
    const std::span<const int> labels(allocation.row(r).data(), n);
    routers_[worker].route(distances_[m], labels, problem_, derive_seed(step_seed, r), result_.plans[r], memo);

    Eigen::MatrixXd& s = assignment_scratch_[r];
    s.setZero(static_cast<Eigen::Index>(allocatable_rows_.size()), k);
    for (std::size_t a = 0; a < allocatable_rows_.size(); ++a) {
      const int w = allocatable_rows_[a];
      if (probabilities)
        s.row(a) = probabilities->instance(m).row(w);
      else
        s(a, labels[w]) = 1.0;
    }
    result_.mincut[r] = mincut_loss(graphs_[m], s);
  };
  // With samples, one task per instance, its samples in order, sharing a memo
  // of the tours planned; with fewer instances than workers (or one sample
  // each) one task per row, so every worker has rows. Either way each row's
  // plan is what planning it alone gives.
  if (samples > 1 && instances.count >= pool_->workers()) {
    pool_->run(instances.count, [&](int i, int worker) {
      const int m = instances.first + i;
      memos_[worker].clear();
      for (int r = m * samples; r < (m + 1) * samples; ++r) plan_row(r, worker, &memos_[worker]);
    });
  } else {
    pool_->run(planned_rows, [&](int row, int worker) { plan_row(first_row + row, worker, nullptr); });
  }
  return result_;
}

}  // namespace mrta
