// Microbenchmarks of the distances every plan is scored with.
//
// BM_DistanceMatrix/<n>: building them, dense up to DistanceMatrix::dense_limit
// (1024) points (what env.reset caches per instance), computed on the fly
// beyond (a copy of the coordinates). (Dense at 2040 / 2048 points, before the
// limit was set: 7 ms / 96 ms, the matrix outgrowing this machine's 32 MiB L3.)
// BM_DistanceLookup/<n>: one distance between random pairs, dense for
// n ≤ 1024 (a look-up) or computed (a square root); label dense / computed.
#include <benchmark/benchmark.h>

#include <vector>

#include "env/distance.hpp"
#include "env/rng.hpp"

namespace {

mrta::Points uniform_points(int n) {
  mrta::Pcg64 rng(1);
  mrta::Points points(n, 2);
  for (int i = 0; i < n; ++i) points.row(i) << rng.uniform(), rng.uniform();
  return points;
}

void BM_DistanceMatrix(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  const mrta::Points points = uniform_points(n);
  for (auto _ : state) {
    mrta::DistanceMatrix dist(points);
    benchmark::DoNotOptimize(dist(0, n - 1));
  }
}
BENCHMARK(BM_DistanceMatrix)->Arg(50)->Arg(100)->Arg(200)->Arg(1024)->Arg(1025)->Arg(20000)->Unit(benchmark::kMicrosecond);

void BM_DistanceLookup(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  const mrta::DistanceMatrix dist(uniform_points(n));
  mrta::Pcg64 rng(2);
  std::vector<int> pairs(2 * 4096);
  for (int& i : pairs) i = static_cast<int>(rng.below(static_cast<std::uint64_t>(n)));
  for (auto _ : state) {
    double total = 0.0;
    for (std::size_t p = 0; p < pairs.size(); p += 2) total += dist(pairs[p], pairs[p + 1]);
    benchmark::DoNotOptimize(total);
  }
  state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(pairs.size() / 2));
  state.SetLabel(dist.dense() ? "dense" : "computed");
}
BENCHMARK(BM_DistanceLookup)->Arg(100)->Arg(1024)->Arg(1025)->Arg(100000);

}  // namespace
