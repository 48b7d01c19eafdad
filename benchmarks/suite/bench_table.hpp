// One row of a benchmark table, its statistics over repetitions, and the two
// files a table is written as: CSV (for scripts and `mrta plot bench`) and
// Markdown (for people and docs/).
//
// A row is one method on one problem: an allocator or agent measured here
// (source "measured", over `repetitions` seeds or policy samples), or a value
// quoted from a paper (source "published", repetitions 0). Costs are in the
// instance's distance units; times in seconds of one allocate-and-plan.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "solvers/solve.hpp"

namespace mrta::bench {

struct BenchRow {
  std::string suite, instance;
  int waypoints = 0, robots = 0;
  std::string objective, depot, distance;
  std::string method;                 // "kmeans", "kmeans+refine", "moe-n100-k3", "search", "CPLEX (paper)"
  std::string source = "measured";    // or "published"
  int repetitions = 0;
  double mean_cost = 0.0, sd_cost = 0.0, best_cost = 0.0;
  double mean_seconds = 0.0, sd_seconds = 0.0;
  std::string mean_route_sizes;       // per robot, largest tour first, averaged: "97.4/1.6/1.0"
  double degenerate_rate = 0.0;
  std::optional<double> search_best;  // the best plan `search` found for this problem
  std::string reference_name;         // e.g. "CPLEX", "best known", "LKH-3"
  std::optional<double> reference_cost;

  std::optional<double> gap_to_search_pct() const;     // 100·(mean/search_best − 1)
  std::optional<double> gap_to_reference_pct() const;  // 100·(mean/reference − 1)
};

// What a table keeps of one solution: small enough to gather from MPI ranks.
struct SolutionSummary {
  double cost = 0.0, seconds = 0.0;
  bool degenerate = false;
  std::vector<int> route_sizes;  // waypoints per robot, in robot order
};
SolutionSummary summary_of(const Solution& solution);

// Statistics of repeated solutions into `row` (mean and sample SD of cost and
// time, best cost, route sizes largest first, degenerate share).
void summarise(const std::vector<SolutionSummary>& solutions, BenchRow& row);
void summarise(const std::vector<Solution>& solutions, BenchRow& row);

// The CSV header and rows, columns in the order `mrta plot bench` documents.
std::string bench_csv(const std::vector<BenchRow>& rows);
// A Markdown table of the rows (one line each), for stdout and the .md file.
std::string bench_markdown(const std::vector<BenchRow>& rows);

}  // namespace mrta::bench
