// Results quoted from the literature, next to which `mrta bench` puts ours.
// Costs in each instance's distance units (real Euclidean unless noted).
//   Paper (Ma et al., IEEE T-ASE 2024), min-sum with free depots:
//     Table I "CPLEX" (none for kroA150) and "Ours"; Table III MoE means (kroA100).
//   Min-max mTSP, shared depot at TSPLIB node 1: best-known values and the
//     published DAN x64, ScheduleNet x64, NCE and OR-Tools results.
//   Classic min-sum mTSP, shared depot at node 1, TSPLIB rounded distances: LKH-3.
//   DAN's test set (500 uniform instances, shared depot, min-max): DAN Table 1's
//     mean makespans of OR-Tools, DAN (greedy and best of 64 samples), Hu et al.
//     2020 and ScheduleNet (Cao et al., DARS 2022).
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace mrta::bench {

struct Published {
  std::string method;  // e.g. "CPLEX (paper)", "DAN x64"
  double cost = 0.0;
};

// The paper's four instances, in its tables' order.
inline const std::vector<std::string> paper_instances = {"kroA100", "kroA150", "kroB150", "kroA200"};

std::optional<double> paper_cplex(std::string_view instance, int robots);
std::optional<double> paper_ours(std::string_view instance, int robots);         // Table I "Ours"
std::optional<double> paper_moe_means(std::string_view instance, int robots);    // Table III
std::optional<double> minmax_best_known(std::string_view instance, int robots);  // eil51, berlin52
std::vector<Published> minmax_published(std::string_view instance, int robots);
std::optional<double> classic_lkh3(std::string_view instance, int robots);
// DAN Table 1 for n waypoints (the depot counted) and `robots`; empty for other cells.
// Hu et al. 2020 has no n = 200 results.
std::vector<Published> dan_published(int n, int robots);

}  // namespace mrta::bench
