#include "benchmarks/suite/published.hpp"

#include <map>
#include <utility>

namespace mrta::bench {

namespace {

using Table = std::map<std::pair<std::string, int>, double, std::less<>>;

std::optional<double> look_up(const Table& table, std::string_view instance, int robots) {
  if (auto it = table.find(std::pair{std::string(instance), robots}); it != table.end()) return it->second;
  return std::nullopt;
}

const Table cplex = {
    {{"kroA100", 3}, 20905}, {{"kroB150", 3}, 25741}, {{"kroA200", 3}, 29287},
    {{"kroA100", 4}, 20831}, {{"kroB150", 4}, 25678}, {{"kroA200", 4}, 29256},
    {{"kroA100", 5}, 20721}, {{"kroB150", 5}, 25749}, {{"kroA200", 5}, 29305},
};

const Table ours = {
    {{"kroA100", 3}, 22728.72}, {{"kroA150", 3}, 30194.03}, {{"kroB150", 3}, 29374.46}, {{"kroA200", 3}, 34762.93},
    {{"kroA100", 4}, 22769.33}, {{"kroA150", 4}, 28999.84}, {{"kroB150", 4}, 28859.81}, {{"kroA200", 4}, 33434.20},
    {{"kroA100", 5}, 23375.24}, {{"kroA150", 5}, 29621.99}, {{"kroB150", 5}, 28986.89}, {{"kroA200", 5}, 33086.35},
};

const Table moe_means = {{{"kroA100", 3}, 25337.92}, {{"kroA100", 4}, 24561.65}, {{"kroA100", 5}, 25399.37}};

const Table best_known = {
    {{"eil51", 2}, 222.73},    {{"eil51", 3}, 159.57},    {{"eil51", 5}, 118.13},    {{"eil51", 7}, 112.07},
    {{"berlin52", 2}, 4110.21}, {{"berlin52", 3}, 3069.59}, {{"berlin52", 5}, 2440.92}, {{"berlin52", 7}, 2440.92},
};

// Per method, K = 2, 3, 5, 7.
const std::vector<std::pair<std::string, std::vector<double>>> eil51_published = {
    {"DAN x64", {252.9, 178.9, 128.2, 114.3}},
    {"ScheduleNet x64", {239.3, 173.5, 125.8, 112.2}},
    {"NCE", {226.1, 166.3, 119.9, 112.1}},
    {"OR-Tools", {243.0, 170.1, 127.5, 112.1}},
};
const std::vector<std::pair<std::string, std::vector<double>>> berlin52_published = {
    {"DAN x64", {5098, 3456, 2677, 2495}},
    {"ScheduleNet x64", {4592, 3276, 2517, 2441}},
    {"NCE", {4128, 3191, 2474, 2441}},
    {"OR-Tools", {4665, 3311, 2482, 2441}},
};

const Table lkh3 = {
    {{"kroA100", 3}, 22059}, {{"kroA150", 3}, 26943}, {{"kroB150", 3}, 26476}, {{"kroA200", 3}, 29538},
    {{"kroA100", 5}, 23139}, {{"kroA150", 5}, 27990}, {{"kroB150", 5}, 27616}, {{"kroA200", 5}, 29916},
};

// DAN Table 1, mean makespan over the 500 test instances; -1: not published.
struct DanCell {
  int n, robots;
  std::vector<double> costs;  // in the order of dan_methods
};
const std::vector<std::string> dan_methods = {"OR-Tools", "DAN greedy", "DAN s.64", "Hu et al. 2020", "ScheduleNet"};
const std::vector<DanCell> dan_table1 = {
    {50, 5, {2.04, 2.29, 2.12, 2.12, 2.37}},  {50, 10, {1.96, 2.03, 1.95, 1.95, 2.10}},
    {100, 5, {2.36, 2.72, 2.55, 2.48, 2.88}}, {100, 10, {2.29, 2.17, 2.05, 2.09, 2.23}},
    {200, 10, {2.57, 2.40, 2.29, -1, 2.50}},  {200, 20, {2.59, 2.15, 2.07, -1, 2.44}},
};

}  // namespace

std::optional<double> paper_cplex(std::string_view instance, int robots) { return look_up(cplex, instance, robots); }
std::optional<double> paper_ours(std::string_view instance, int robots) { return look_up(ours, instance, robots); }
std::optional<double> paper_moe_means(std::string_view instance, int robots) {
  return look_up(moe_means, instance, robots);
}
std::optional<double> minmax_best_known(std::string_view instance, int robots) {
  return look_up(best_known, instance, robots);
}
std::optional<double> classic_lkh3(std::string_view instance, int robots) { return look_up(lkh3, instance, robots); }

std::vector<Published> minmax_published(std::string_view instance, int robots) {
  const auto* table = instance == "eil51" ? &eil51_published : instance == "berlin52" ? &berlin52_published : nullptr;
  const std::vector<int> columns = {2, 3, 5, 7};
  std::vector<Published> out;
  if (!table) return out;
  for (std::size_t c = 0; c < columns.size(); ++c)
    if (columns[c] == robots)
      for (const auto& [method, costs] : *table) out.push_back({method, costs[c]});
  return out;
}

std::vector<Published> dan_published(int n, int robots) {
  std::vector<Published> out;
  for (const DanCell& cell : dan_table1)
    if (cell.n == n && cell.robots == robots)
      for (std::size_t c = 0; c < dan_methods.size(); ++c)
        if (cell.costs[c] > 0.0) out.push_back({dan_methods[c], cell.costs[c]});
  return out;
}

}  // namespace mrta::bench
