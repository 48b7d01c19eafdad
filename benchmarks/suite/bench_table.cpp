#include "benchmarks/suite/bench_table.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <functional>

namespace mrta::bench {

namespace {

struct MeanSd {
  double mean = 0.0, sd = 0.0;
};

MeanSd mean_sd(const std::vector<double>& values) {
  MeanSd out;
  if (values.empty()) return out;
  for (double v : values) out.mean += v;
  out.mean /= static_cast<double>(values.size());
  if (values.size() > 1) {
    double squares = 0.0;
    for (double v : values) squares += (v - out.mean) * (v - out.mean);
    out.sd = std::sqrt(squares / static_cast<double>(values.size() - 1));
  }
  return out;
}

std::string number(std::optional<double> value, int decimals) {
  return value ? fmt::format("{:.{}f}", *value, decimals) : "";
}

// RFC 4180: quote a field holding a comma, quote or line break.
std::string csv_field(const std::string& text) {
  if (text.find_first_of(",\"\n") == std::string::npos) return text;
  std::string quoted = "\"";
  for (char c : text) quoted += c == '"' ? std::string("\"\"") : std::string(1, c);
  return quoted + "\"";
}

// A quoted row may carry a time and no cost (Table II).
bool has_cost(const BenchRow& r) { return r.source == "measured" || r.mean_cost > 0.0; }
std::string cost_field(const BenchRow& r) { return has_cost(r) ? fmt::format("{:.6f}", r.mean_cost) : ""; }

}  // namespace

std::optional<double> BenchRow::gap_to_search_pct() const {
  if (!has_cost(*this) || !search_best || *search_best <= 0.0) return std::nullopt;
  return 100.0 * (mean_cost / *search_best - 1.0);
}

std::optional<double> BenchRow::gap_to_reference_pct() const {
  if (!has_cost(*this) || !reference_cost || *reference_cost <= 0.0) return std::nullopt;
  return 100.0 * (mean_cost / *reference_cost - 1.0);
}

SolutionSummary summary_of(const Solution& solution) {
  SolutionSummary s{solution.plan.cost, solution.seconds, solution.plan.degenerate, {}};
  for (const auto& route : solution.plan.routes) s.route_sizes.push_back(static_cast<int>(route.size()));
  return s;
}

void summarise(const std::vector<Solution>& solutions, BenchRow& row) {
  std::vector<SolutionSummary> summaries;
  for (const Solution& s : solutions) summaries.push_back(summary_of(s));
  summarise(summaries, row);
}

void summarise(const std::vector<SolutionSummary>& solutions, BenchRow& row) {
  std::vector<double> costs, seconds;
  std::vector<double> sizes;  // per robot, largest first, summed over solutions
  int degenerate = 0;
  for (const SolutionSummary& s : solutions) {
    costs.push_back(s.cost);
    seconds.push_back(s.seconds);
    degenerate += s.degenerate;
    std::vector<double> own(s.route_sizes.begin(), s.route_sizes.end());
    std::sort(own.begin(), own.end(), std::greater<>());
    sizes.resize(std::max(sizes.size(), own.size()), 0.0);
    for (std::size_t k = 0; k < own.size(); ++k) sizes[k] += own[k];
  }
  const MeanSd cost = mean_sd(costs), time = mean_sd(seconds);
  row.repetitions = static_cast<int>(solutions.size());
  row.mean_cost = cost.mean;
  row.sd_cost = cost.sd;
  row.best_cost = costs.empty() ? 0.0 : *std::min_element(costs.begin(), costs.end());
  row.mean_seconds = time.mean;
  row.sd_seconds = time.sd;
  row.degenerate_rate = solutions.empty() ? 0.0 : static_cast<double>(degenerate) / static_cast<double>(solutions.size());
  row.mean_route_sizes.clear();
  for (std::size_t k = 0; k < sizes.size(); ++k)
    row.mean_route_sizes += (k ? "/" : "") + fmt::format("{:.1f}", sizes[k] / static_cast<double>(solutions.size()));
}

std::string bench_csv(const std::vector<BenchRow>& rows) {
  std::string out =
      "suite,instance,waypoints,robots,objective,depot,distance,method,source,repetitions,mean_cost,sd_cost,"
      "best_cost,mean_seconds,sd_seconds,mean_route_sizes,degenerate_rate,search_best,gap_to_search_pct,"
      "reference_name,reference_cost,gap_to_reference_pct\n";
  for (const BenchRow& r : rows) {
    const bool measured = r.source == "measured";
    out += fmt::format("{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{}\n", csv_field(r.suite),
                       csv_field(r.instance), r.waypoints, r.robots, r.objective, r.depot, r.distance,
                       csv_field(r.method), r.source, r.repetitions, cost_field(r),
                       measured ? fmt::format("{:.6f}", r.sd_cost) : "", measured ? fmt::format("{:.6f}", r.best_cost) : "",
                       measured || r.mean_seconds > 0.0 ? fmt::format("{:.6g}", r.mean_seconds) : "",
                       measured ? fmt::format("{:.6g}", r.sd_seconds) : "", r.mean_route_sizes,
                       measured ? fmt::format("{:.4f}", r.degenerate_rate) : "", number(r.search_best, 6),
                       number(r.gap_to_search_pct(), 3), csv_field(r.reference_name), number(r.reference_cost, 6),
                       number(r.gap_to_reference_pct(), 3));
  }
  return out;
}

std::string bench_markdown(const std::vector<BenchRow>& rows) {
  std::string out =
      "| instance | K | method | mean cost | SD | best | time ms (mean ± SD) | route sizes | degenerate | vs search | "
      "reference | vs reference |\n|---|---|---|---|---|---|---|---|---|---|---|---|\n";
  auto percent = [](std::optional<double> v) { return v ? fmt::format("{:+.2f} %", *v) : std::string("—"); };
  for (const BenchRow& r : rows) {
    const bool measured = r.source == "measured";
    const std::string method = measured ? r.method : "*" + r.method + "*";
    out += fmt::format("| {} | {} | {} | {} | {} | {} | {} | {} | {} | {} | {} | {} |\n", r.instance, r.robots,
                       method, has_cost(r) ? fmt::format("{:.2f}", r.mean_cost) : "—", measured ? fmt::format("{:.2f}", r.sd_cost) : "—",
                       measured ? fmt::format("{:.2f}", r.best_cost) : "—",
                       measured                ? fmt::format("{:.2f} ± {:.2f}", r.mean_seconds * 1e3, r.sd_seconds * 1e3)
                       : r.mean_seconds > 0.0  ? fmt::format("{:.0f}", r.mean_seconds * 1e3)
                                               : "—",
                       r.mean_route_sizes.empty() ? "—" : r.mean_route_sizes,
                       measured ? fmt::format("{:.0f} %", 100.0 * r.degenerate_rate) : "—",
                       percent(r.gap_to_search_pct()),
                       r.reference_cost ? fmt::format("{} {:.2f}", r.reference_name, *r.reference_cost) : "—",
                       percent(r.gap_to_reference_pct()));
  }
  return out;
}

}  // namespace mrta::bench
