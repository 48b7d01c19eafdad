// Learning throughput and inference latency.
//
// BM_TrainStep/<agent>: one REINFORCE update at N=50, K=3, batch 32 with the
// default planner (sample, plan 96 tours, Rc, backward, Adam), on all cores.
// Target: >= 100 steps/s for mlp and moe (the authors' PyTorch code: 0.45).
// BM_AgentForwardBackward/<agent>/threads:<T>: forward + backward at M=32,
// N=100, K=3, on the caller's thread alone (1) or a pool of 2.
// BM_TrainStepAnyK/<start>: one update of the K-agnostic `fleet` agent as the
// shipped min-max model trains (N=50, K=5, batch 32, shared depot, objective
// max, instance baseline with S=8 samples, so 256 plans per step), on all
// cores, from a fresh init (0), from the shipped minmax-depot (1, what
// fine-tuning it costs: its samples of an instance share most robots' subsets,
// which the environment plans once; skipped when the model is not there),
// (2) the min-sum setting with free depots and seeds=single-link, a fresh
// agent whose samples stay near its seeds, as the shipped minsum trained, or
// (3) /0's step with `fleet` at about moe's arithmetic (fleet_narrow below).
// BM_TrainStepMinmaxDepot/<agent>: BM_TrainStepAnyK/0's step with mlp or moe
// (their K fixed at 5): the same 256 plans, only the network differs.
// BM_TrainPass/<agent>/threads:<T>: the trainer's forward + backward alone
// (ChunkedPass, batch 32 in chunks of 8, N=50, K=5) on 1 or 2 threads: how
// the passes use both cores; `fleet-narrow` is `fleet` with fleet_narrow.
// BM_GreedySolve/<agent>: greedy allocation + planning of one 100-waypoint
// instance with an (untrained) agent of the default size. Target for moe: < 2 ms.
// BM_GreedySolveShipped/<model>: the same with a shipped model from models/ at
// N=100, K=10 (shared depot for minmax-depot). Target: < 2 ms. Skipped when
// the model is not there.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <filesystem>

#include "agents/registry.hpp"
#include "distributed/communicator.hpp"
#include "env/generators.hpp"
#include "learners/agent_allocator.hpp"
#include "learners/chunked_pass.hpp"
#include "learners/trainer.hpp"
#include "solvers/solve.hpp"

namespace {

const std::vector<std::string> agents = {"mlp", "moe"};

// `fleet` at half its default width (the shipped models' d = 64), with two
// heads of 16: about moe's arithmetic per pass (docs/benchmarks.md counts it),
// to tell the cost of the any-K structure from the cost of the width.
const mrta::AgentOptions fleet_narrow = {{"dim", "32"}, {"heads", "2"}, {"ff", "64"}};

void BM_TrainStep(benchmark::State& state) {
  mrta::TrainDef def;
  def.agent = agents[static_cast<std::size_t>(state.range(0))];
  def.waypoints = 50;
  def.batch = 32;
  def.validation_size = 2;  // not timed; keep construction short
  mrta::Trainer trainer(def);
  trainer.train_step();  // warm-up: buffers reach their size
  for (auto _ : state) benchmark::DoNotOptimize(trainer.train_step().loss);
  state.SetItemsProcessed(state.iterations());  // items/s = steps/s
  state.SetLabel(def.agent);
}
BENCHMARK(BM_TrainStep)->DenseRange(0, 1)->Unit(benchmark::kMillisecond)->UseRealTime();

// The min-max step from a shared depot that the shipped minmax-depot trains
// with: N=50, K=5, batch 32, instance baseline with S=8 samples (256 plans).
mrta::TrainDef minmax_depot_step(const std::string& agent) {
  mrta::TrainDef def;
  def.agent = agent;
  def.waypoints = 50;
  def.batch = 32;
  def.problem.robots = 5;
  def.problem.objective = mrta::Objective::max;
  def.problem.min_per_robot = 0;
  def.depot = mrta::TrainDepot::first;
  def.reward.lambda = 0;
  def.reward.baseline = mrta::Baseline::instance;
  def.samples_per_instance = 8;
  def.validation_size = 2;  // not timed; keep construction short
  return def;
}

void BM_TrainStepAnyK(benchmark::State& state) {
  mrta::TrainDef def = minmax_depot_step("fleet");
  if (state.range(0) == 1) {
    const auto shipped = mrta::default_models_dir() / "minmax-depot.agent";
    if (!std::filesystem::exists(shipped)) return state.SkipWithError("models/minmax-depot.agent not found");
    def.init_from = shipped.string();
  }
  if (state.range(0) == 2) {
    def.problem.objective = mrta::Objective::sum;
    def.depot = mrta::TrainDepot::none;
    def.agent_options["seeds"] = "single-link";
  }
  if (state.range(0) == 3) def.agent_options = fleet_narrow;
  mrta::Trainer trainer(def);
  trainer.train_step();
  for (auto _ : state) benchmark::DoNotOptimize(trainer.train_step().loss);
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_TrainStepAnyK)->DenseRange(0, 3)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_TrainStepMinmaxDepot(benchmark::State& state) {
  mrta::Trainer trainer(minmax_depot_step(agents[static_cast<std::size_t>(state.range(0))]));
  trainer.train_step();
  for (auto _ : state) benchmark::DoNotOptimize(trainer.train_step().loss);
  state.SetItemsProcessed(state.iterations());
  state.SetLabel(agents[static_cast<std::size_t>(state.range(0))]);
}
BENCHMARK(BM_TrainStepMinmaxDepot)->DenseRange(0, 1)->Unit(benchmark::kMillisecond)->UseRealTime();

// The trainer's pass alone: forward and backward of a batch of 32 instances
// (N=50, K=5) in its gradient chunks of 8, on 1 or 2 threads.
void BM_TrainPass(benchmark::State& state, const std::string& name, const mrta::AgentOptions& options) {
  auto agent = mrta::make_agent(name, {2, 5}, options, 1);
  const int threads = static_cast<int>(state.range(0));
  mrta::WorkerPool pool(threads);
  mrta::ChunkedPass pass(*agent, 8, mrta::distributed::solo(), threads > 1 ? &pool : nullptr);
  const mrta::AgentDims& dims = agent->dims();
  mrta::Pcg64 rng(1);
  auto random_batch = [&](int m, int n, int c) {
    mrta::Batch b(m, n, c);
    for (Eigen::Index i = 0; i < b.data.size(); ++i) b.data.data()[i] = rng.uniform();
    return b;
  };
  const mrta::Batch features = random_batch(32, 50, dims.features), robots = random_batch(32, 5, dims.robot_features);
  mrta::Batch dlogits = random_batch(32, 50, 5);
  dlogits.data.array() -= 0.5;
  for (auto _ : state) {
    benchmark::DoNotOptimize(pass.forward(features, robots).data(0, 0));
    pass.backward(dlogits);
  }
  state.SetLabel(name);
}
const bool train_pass_registered = [] {
  struct Row {
    std::string label, agent;
    mrta::AgentOptions options;
  };
  const Row rows[] = {{"mlp", "mlp", {}}, {"moe", "moe", {}}, {"fleet", "fleet", {}}, {"fleet-narrow", "fleet", fleet_narrow}};
  for (const Row& row : rows)
    benchmark::RegisterBenchmark(("BM_TrainPass/" + row.label).c_str(), BM_TrainPass, row.agent, row.options)
        ->ArgName("threads")->Arg(1)->Arg(2)->UseRealTime()->Unit(benchmark::kMillisecond);
  return true;
}();

void BM_AgentForwardBackward(benchmark::State& state, const std::string& name) {
  auto agent = mrta::make_agent(name, {2, 3}, {}, 1);
  const int threads = static_cast<int>(state.range(0));
  mrta::WorkerPool pool(threads);
  if (threads > 1) agent->set_workers(&pool);
  // Inputs of the shapes the agent declares: its F, and K = 3 robot tokens for an agent that reads them.
  const mrta::AgentDims& dims = agent->dims();
  mrta::Batch obs(32, 100, dims.features);
  mrta::Pcg64 rng(1);
  for (int c = 0; c < dims.features; c += 2) {
    const int width = std::min(2, dims.features - c);
    obs.data.middleCols(c, width) = mrta::uniform_points(3200, rng).leftCols(width);
  }
  mrta::Batch robots(32, 3, std::max(dims.robot_features, 1));
  robots.data.setZero();
  mrta::Batch dlogits(32, 100, 3);
  dlogits.data.setConstant(0.01);
  for (auto _ : state) {
    const mrta::Batch& logits = dims.robot_features > 0 || agent->any_robots() ? agent->forward(obs, robots)
                                                                              : agent->forward(obs);
    benchmark::DoNotOptimize(logits.data(0, 0));
    agent->zero_grad();
    agent->backward(dlogits);
  }
  state.SetLabel(name);
}
// Every registered agent, so a new one is measured as soon as it is listed.
const bool forward_backward_registered = [] {
  for (const std::string& name : mrta::agent_names())
    benchmark::RegisterBenchmark(("BM_AgentForwardBackward/" + name).c_str(), BM_AgentForwardBackward, name)
        ->ArgName("threads")->Arg(1)->Arg(2)->UseRealTime()->Unit(benchmark::kMillisecond);
  return true;
}();

void BM_GreedySolve(benchmark::State& state) {
  const std::string name = agents[static_cast<std::size_t>(state.range(0))];
  mrta::AgentAllocator allocator(mrta::make_agent(name, {2, 3}, {}, 1));
  const mrta::Instance instance = mrta::uniform_instance(100, 7);
  mrta::SolveDef def;
  for (auto _ : state) benchmark::DoNotOptimize(mrta::solve(instance, def, allocator).plan.cost);
  state.SetLabel(name);
}
BENCHMARK(BM_GreedySolve)->DenseRange(0, 1)->Unit(benchmark::kMicrosecond);

void BM_GreedySolveShipped(benchmark::State& state, const std::string& model) {
  const auto path = mrta::default_models_dir() / (model + ".agent");
  if (!std::filesystem::exists(path)) {
    state.SkipWithError((path.string() + " is not there").c_str());
    return;
  }
  mrta::AgentAllocator allocator(mrta::resolve_agent(path.string(), mrta::default_models_dir()));
  const mrta::Instance instance = mrta::uniform_instance(100, 7);
  mrta::SolveDef def;
  def.problem.robots = 10;
  if (model == "minmax-depot") {
    def.problem.objective = mrta::Objective::max;
    def.problem.depot = mrta::DepotKind::shared;
    def.problem.depot_index = 0;
  }
  for (auto _ : state) benchmark::DoNotOptimize(mrta::solve(instance, def, allocator).plan.cost);
}
BENCHMARK_CAPTURE(BM_GreedySolveShipped, minmax_depot, std::string("minmax-depot"))->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_GreedySolveShipped, minsum, std::string("minsum"))->Unit(benchmark::kMicrosecond);

}  // namespace
