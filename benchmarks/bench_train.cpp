// Learning throughput and inference latency.
//
// BM_TrainStep/<agent>: one REINFORCE update at N=50, K=3, batch 32 with the
// default planner (sample, plan 96 tours, Rc, backward, Adam), on all cores.
// Target: >= 100 steps/s for mlp and moe (the authors' PyTorch code: 0.45).
// BM_AgentForwardBackward/<agent>/threads:<T>: forward + backward at M=32,
// N=100, K=3, on the caller's thread alone (1) or a pool of 2.
// BM_GreedySolve/<agent>: greedy allocation + planning of one 100-waypoint
// instance with an (untrained) agent of the default size. Target for moe: < 2 ms.
#include <benchmark/benchmark.h>

#include "agents/registry.hpp"
#include "env/generators.hpp"
#include "learners/agent_allocator.hpp"
#include "learners/trainer.hpp"
#include "solvers/solve.hpp"

namespace {

const std::vector<std::string> agents = {"mlp", "moe"};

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

void BM_AgentForwardBackward(benchmark::State& state, const std::string& name) {
  auto agent = mrta::make_agent(name, {2, 3}, {}, 1);
  const int threads = static_cast<int>(state.range(0));
  mrta::WorkerPool pool(threads);
  if (threads > 1) agent->set_workers(&pool);
  mrta::Batch obs(32, 100, 2);
  mrta::Pcg64 rng(1);
  obs.data = mrta::uniform_points(3200, rng);
  mrta::Batch dlogits(32, 100, 3);
  dlogits.data.setConstant(0.01);
  for (auto _ : state) {
    benchmark::DoNotOptimize(agent->forward(obs).data(0, 0));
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

}  // namespace
