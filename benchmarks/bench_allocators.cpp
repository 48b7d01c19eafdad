// Microbenchmarks of one allocate-and-plan per allocator on a seeded uniform
// instance (K=3, min-sum, free depots, default planner), and of --refine's
// route-to-route search from the kmeans plan for a fixed number of rounds.
// BM_Allocator/<name>/<N>; BM_Refine/<rounds>/<N>; BM_RefineBudget/<ms>: how
// close a time budget's refine ends to it (N = 100, K = 10, shared depot, max).
#include <benchmark/benchmark.h>

#include "env/generators.hpp"
#include "solvers/allocator.hpp"
#include "solvers/solve.hpp"

namespace {

void BM_Allocator(benchmark::State& state, const std::string& name) {
  const mrta::Instance instance = mrta::uniform_instance(static_cast<int>(state.range(0)), 3);
  auto allocator = mrta::make_allocator(name);
  mrta::SolveDef def;
  for (auto _ : state) benchmark::DoNotOptimize(mrta::solve(instance, def, *allocator).plan.cost);
}

void BM_Refine(benchmark::State& state) {
  const mrta::Instance instance = mrta::uniform_instance(static_cast<int>(state.range(1)), 3);
  mrta::SolveDef def;
  def.refine = mrta::SearchBudget{static_cast<int>(state.range(0)), 0.0};
  for (auto _ : state) benchmark::DoNotOptimize(mrta::solve(instance, def).plan.cost);
}
BENCHMARK(BM_Refine)->ArgNames({"rounds", "N"})->Args({20, 100})->Args({20, 200})->Unit(benchmark::kMillisecond);

// The whole solve (distances, kmeans, planning, refine): about 1 ms above the
// budget is the allocation, anything more an overrun of the refine.
void BM_RefineBudget(benchmark::State& state) {
  const mrta::Instance instance = mrta::uniform_instance(100, 3);
  mrta::SolveDef def;
  def.problem.robots = 10;
  def.problem.objective = mrta::Objective::max;
  def.problem.depot = mrta::DepotKind::shared;
  def.problem.depot_index = 0;
  def.refine = mrta::SearchBudget{0, static_cast<double>(state.range(0)) / 1000.0};
  for (auto _ : state) benchmark::DoNotOptimize(mrta::solve(instance, def).plan.cost);
}
BENCHMARK(BM_RefineBudget)->ArgName("ms")->Arg(5)->Arg(20)->Arg(50)->Unit(benchmark::kMillisecond);

const bool registered = [] {
  for (const std::string& name : mrta::allocator_names()) {
    auto* b = benchmark::RegisterBenchmark(("BM_Allocator/" + name).c_str(), BM_Allocator, name)
                  ->Unit(benchmark::kMillisecond);
    if (name == "exact-mtsp") {
      b->Arg(12)->Arg(16);  // its limit
    } else {
      b->Arg(50)->Arg(100)->Arg(200);
    }
  }
  return true;
}();

}  // namespace
