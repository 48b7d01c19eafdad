// Bench tables as the cli tests write them (`mrta plot bench`, read_bench_groups).
#pragma once

#include <string>

namespace mrta::test {

// The header `mrta bench` writes: every column, in order.
inline const std::string bench_header =
    "suite,instance,waypoints,robots,objective,depot,distance,method,source,repetitions,mean_cost,sd_cost,best_cost,"
    "mean_seconds,sd_seconds,mean_route_sizes,degenerate_rate,search_best,gap_to_search_pct,reference_name,"
    "reference_cost,gap_to_reference_pct\n";

inline std::string bench_row(const std::string& instance, int robots, const std::string& method, const std::string& source,
                      const std::string& mean, const std::string& sd, const std::string& reference_name = "",
                      const std::string& reference_cost = "", const std::string& objective = "sum") {
  return "paper," + instance + ",100," + std::to_string(robots) + "," + objective + ",none,euclidean," + method + "," +
         source + ",5," + mean + "," + sd + "," + mean + ",0.01,0.001,33.3/33.3/33.4,0,," + "," + reference_name +
         "," + reference_cost + ",\n";
}

inline const std::string sample_table =
    bench_header + bench_row("kroA100", 3, "kmeans", "measured", "23000.5", "120.5", "CPLEX", "20905") +
    bench_row("kroA100", 3, "\"DAN x64\"", "published", "21500", "", "CPLEX", "20905") +
    bench_row("eil51", 2, "kmeans", "measured", "470.25", "0") +
    bench_row("kroA100", 3, "\"moe, \"\"n100\"\"\"", "measured", "22100", "80");  // a quoted, comma'd method

// A row compared with a search reference: search_best, gap_to_search_pct and degenerate_rate filled.
inline std::string bench_row_vs_search(const std::string& instance, int robots, const std::string& method,
                                       const std::string& source, double mean, double sd, double search_best,
                                       double degenerate_rate = 0.0) {
  return "paper," + instance + ",100," + std::to_string(robots) + ",sum,none,euclidean," + method + "," + source +
         ",5," + std::to_string(mean) + "," + std::to_string(sd) + "," + std::to_string(mean) +
         ",0.01,0.001,33.3/33.3/33.4," + std::to_string(degenerate_rate) + "," + std::to_string(search_best) + "," +
         std::to_string(100.0 * (mean / search_best - 1.0)) + ",CPLEX,20905,\n";
}

}  // namespace mrta::test
