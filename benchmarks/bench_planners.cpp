// TSP planners: tour quality and time per plan() call.
//
// BM_PlannerTsplib/<planner>/<instance>: the whole instance as one closed tour
// under TSPLIB's rounded distances; counter gap_pct = 100 · (length / optimum - 1)
// against the published optimum. Targets: two-opt within 4 % in under 1 ms at
// 100 waypoints, ils (default 1000 kicks) within 1 % in under 50 ms.
// Data: $MRTA_DATA/tsplib, else MRTA_DEFAULT_DATA/tsplib; a missing file skips with an error.
//
// BM_PlannerUniform/<planner>/<n>: n = 20, 50, 100 waypoints uniform on the
// unit square (Pcg64 seed 1), real Euclidean distances; counter length in
// unit-square units. exact runs at n = 8, 10, 12 instead: Held–Karp stops at 12.
//
// BM_PlannerLarge/<planner>/<n>: one closed tour over n = 2048 (the largest
// dense problem: n×n local costs, O(n²) starts and scans), 2049, 10,000 and
// 50,000 uniform points (sparse: KdTree neighbour lists, greedy start alone
// for two-opt); counter length in unit-square units.
//
// BM_PlannerDepotOpen/<planner>/<n>: n = 8, 12 stops uniform on the unit
// square, an open tour from a depot (a fleet's shared-depot route), where
// two-opt adds its small-problem kicks; counter gap_pct against Held–Karp.
#include <benchmark/benchmark.h>

#include <cstdlib>
#include <filesystem>
#include <numeric>
#include <string>
#include <vector>

#include "env/distance.hpp"
#include "env/error.hpp"
#include "env/loaders.hpp"
#include "env/rng.hpp"
#include "solvers/planner.hpp"

namespace {

std::filesystem::path tsplib_dir() {
  if (const char* env = std::getenv("MRTA_DATA"); env && *env) return std::filesystem::path(env) / "tsplib";
  return std::filesystem::path(MRTA_DEFAULT_DATA) / "tsplib";
}

struct Known {
  const char* name;
  double optimum;  // TSPLIB's published optimal tour length
};
constexpr Known known[] = {{"eil51", 426}, {"berlin52", 7542}, {"kroA100", 21282}};

std::vector<int> all_stops(int n) {
  std::vector<int> stops(static_cast<std::size_t>(n));
  std::iota(stops.begin(), stops.end(), 0);
  return stops;
}

// Returns the last tour's length.
double run(benchmark::State& state, mrta::Planner& planner, const mrta::DistanceMatrix& dist) {
  const std::vector<int> stops = all_stops(dist.size());
  mrta::Tour tour;
  planner.plan(dist, stops, {}, 1, tour);  // warm-up: scratch buffers reach their size
  for (auto _ : state) {
    planner.plan(dist, stops, {}, 1, tour);
    // The const overload: benchmark 1.7's read-write DoNotOptimize ("+r,m") can corrupt a double.
    const double length = tour.length;
    benchmark::DoNotOptimize(length);
  }
  state.counters["length"] = benchmark::Counter(tour.length);
  return tour.length;
}

void BM_PlannerTsplib(benchmark::State& state, const std::string& planner_name, const Known& instance) {
  const auto path = tsplib_dir() / (std::string(instance.name) + ".tsp");
  if (!std::filesystem::exists(path)) {
    state.SkipWithError(("TSPLIB file " + path.string() + " not found (set MRTA_DATA to the folder holding tsplib/)").c_str());
    return;
  }
  mrta::Instance loaded;
  try {
    loaded = mrta::load_tsplib(path);
  } catch (const mrta::Error& e) {
    state.SkipWithError(e.what());
    return;
  }
  const mrta::DistanceMatrix dist(loaded.waypoints, mrta::Metric::tsplib, loaded.edge_weight);
  const auto planner = mrta::make_planner(planner_name);
  const double length = run(state, *planner, dist);
  state.counters["gap_pct"] = benchmark::Counter(100.0 * (length / instance.optimum - 1.0));
}

void BM_PlannerUniform(benchmark::State& state, const std::string& planner_name) {
  const int n = static_cast<int>(state.range(0));
  mrta::Pcg64 rng(1);
  mrta::Points points(n, 2);
  for (int i = 0; i < n; ++i) points.row(i) << rng.uniform(), rng.uniform();
  const mrta::DistanceMatrix dist(points);
  const auto planner = mrta::make_planner(planner_name);
  run(state, *planner, dist);
}

void BM_PlannerLarge(benchmark::State& state, const std::string& planner_name) {
  BM_PlannerUniform(state, planner_name);
}

void BM_PlannerDepotOpen(benchmark::State& state, const std::string& planner_name) {
  const int n = static_cast<int>(state.range(0));
  mrta::Pcg64 rng(2);
  mrta::Points points(n + 1, 2);  // the last point is the depot
  for (int i = 0; i <= n; ++i) points.row(i) << rng.uniform(), rng.uniform();
  const mrta::DistanceMatrix dist(points);
  const std::vector<int> stops = all_stops(n);
  const mrta::TourEnds ends{n, true};
  const auto planner = mrta::make_planner(planner_name);
  mrta::Tour tour;
  planner->plan(dist, stops, ends, 1, tour);
  for (auto _ : state) {
    planner->plan(dist, stops, ends, 1, tour);
    const double length = tour.length;
    benchmark::DoNotOptimize(length);
  }
  const double optimum = mrta::make_planner("exact")->plan(dist, stops, ends).length;
  state.counters["gap_pct"] = benchmark::Counter(100.0 * (tour.length / optimum - 1.0));
}

// One registration per planner and instance, so names read BM_PlannerTsplib/two-opt/kroA100.
const bool registered = [] {
  for (const std::string& planner : mrta::planner_names()) {
    if (planner == "exact") {
      benchmark::RegisterBenchmark("BM_PlannerUniform/exact", BM_PlannerUniform, planner)
          ->Arg(8)->Arg(10)->Arg(12)->Unit(benchmark::kMicrosecond);  // Held–Karp stops at 12
      continue;
    }
    for (const Known& instance : known)
      benchmark::RegisterBenchmark(("BM_PlannerTsplib/" + planner + "/" + instance.name).c_str(),
                                   BM_PlannerTsplib, planner, instance)
          ->Unit(benchmark::kMicrosecond);
    benchmark::RegisterBenchmark(("BM_PlannerUniform/" + planner).c_str(), BM_PlannerUniform, planner)
        ->Arg(20)->Arg(50)->Arg(100)->Unit(benchmark::kMicrosecond);
    benchmark::RegisterBenchmark(("BM_PlannerDepotOpen/" + planner).c_str(), BM_PlannerDepotOpen, planner)
        ->Arg(8)->Arg(12)->Unit(benchmark::kMicrosecond);
    if (planner != "ils")
      benchmark::RegisterBenchmark(("BM_PlannerLarge/" + planner).c_str(), BM_PlannerLarge, planner)
          ->Arg(2048)->Arg(2049)->Arg(10000)->Arg(50000)->Unit(benchmark::kMillisecond);
  }
  return true;
}();

}  // namespace
