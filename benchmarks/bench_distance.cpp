// Microbenchmark: building the dense distance matrix that env.reset caches per instance.
#include <benchmark/benchmark.h>

#include "env/distance.hpp"
#include "env/rng.hpp"

namespace {

void BM_DistanceMatrix(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  mrta::Pcg64 rng(1);
  mrta::Points points(n, 2);
  for (int i = 0; i < n; ++i) points.row(i) << rng.uniform(), rng.uniform();
  for (auto _ : state) {
    mrta::DistanceMatrix dist(points);
    benchmark::DoNotOptimize(dist(0, n - 1));
  }
}
BENCHMARK(BM_DistanceMatrix)->Arg(50)->Arg(100)->Arg(200);

}  // namespace
