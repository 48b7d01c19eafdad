// Microbenchmarks of the environment's hot path: one env.step at M=32, N=100,
// K=3 with the default planner (random labels, as an untrained policy gives),
// on 1 thread and on all cores; and the reward parts (κ-NN graph, MinCut Rc).
#include <benchmark/benchmark.h>

#include "env/generators.hpp"
#include "env/mincut.hpp"
#include "env/rng.hpp"
#include "env/task_allocation_env.hpp"

namespace {

mrta::Labels random_labels(int m, int n, int k, std::uint64_t seed) {
  mrta::Pcg64 rng(seed);
  mrta::Labels labels(m, n);
  for (int i = 0; i < m; ++i)
    for (int j = 0; j < n; ++j) labels(i, j) = static_cast<int>(rng.below(static_cast<std::uint64_t>(k)));
  return labels;
}

mrta::Labels kmeans_like_labels(const mrta::Observation& obs, int k) {
  // Angular sectors around the centre: compact clusters, as a trained policy gives.
  mrta::Labels labels(obs.waypoints.m, obs.waypoints.n);
  for (int i = 0; i < obs.waypoints.m; ++i)
    for (int j = 0; j < obs.waypoints.n; ++j) {
      const auto p = obs.waypoints.instance(i).row(j);
      const double angle = std::atan2(p(1) - 0.5, p(0) - 0.5) + M_PI;
      labels(i, j) = std::min(k - 1, static_cast<int>(angle / (2 * M_PI) * k));
    }
  return labels;
}

void BM_EnvStep(benchmark::State& state) {
  mrta::EnvDef def;
  def.batch = 32;
  def.waypoints = 100;
  def.problem.robots = 3;
  def.threads = static_cast<int>(state.range(0));
  mrta::TaskAllocationEnv env(def);
  const mrta::Observation& obs = env.reset(1);
  const mrta::Labels labels = state.range(1) ? kmeans_like_labels(obs, 3) : random_labels(32, 100, 3, 2);
  for (auto _ : state) benchmark::DoNotOptimize(env.step(labels).r0(0));
  state.SetLabel(state.range(1) ? "clustered labels" : "random labels");
}
BENCHMARK(BM_EnvStep)->ArgNames({"threads", "clustered"})->Args({1, 0})->Args({2, 0})->Args({1, 1})->Args({2, 1})
    ->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_KnnGraph(benchmark::State& state) {
  const mrta::Points p = mrta::uniform_instance(static_cast<int>(state.range(0)), 1).waypoints;
  for (auto _ : state) benchmark::DoNotOptimize(mrta::knn_graph(p, 4).degree(0));
}
BENCHMARK(BM_KnnGraph)->Arg(50)->Arg(100)->Unit(benchmark::kMicrosecond);

void BM_MinCutWithGradient(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  const mrta::KnnGraph graph = mrta::knn_graph(mrta::uniform_instance(n, 1).waypoints, 4);
  Eigen::MatrixXd s = Eigen::MatrixXd::Constant(n, 3, 1.0 / 3.0);
  s.col(0).head(n / 2).array() += 0.2;
  s.col(1).head(n / 2).array() -= 0.2;
  Eigen::MatrixXd gradient;
  for (auto _ : state) benchmark::DoNotOptimize(mrta::mincut_loss(graph, s, &gradient).total());
}
BENCHMARK(BM_MinCutWithGradient)->Arg(50)->Arg(100)->Unit(benchmark::kMicrosecond);

}  // namespace
