// The planner registry and tour_length.
#include "solvers/planner.hpp"

#include <algorithm>
#include <array>
#include <functional>

#include "env/error.hpp"
#include "solvers/cycle_planner.hpp"

namespace mrta {

double tour_length(const DistanceMatrix& dist, std::span<const int> stops, TourEnds ends) {
  if (stops.empty()) return 0.0;
  double length = 0.0;
  for (std::size_t i = 1; i < stops.size(); ++i) length += dist(stops[i - 1], stops[i]);
  if (ends.origin >= 0) {
    length += dist(ends.origin, stops.front());
    if (!ends.open) length += dist(stops.back(), ends.origin);
  } else if (!ends.open && stops.size() > 1) {
    length += dist(stops.back(), stops.front());  // two stops: there and back
  }
  return length;
}

namespace {

struct Entry {
  std::string_view name;
  std::string_view summary;  // one line for `mrta planners`
  std::function<std::unique_ptr<Planner>(const PlannerOptions&)> make;
};

const std::array<Entry, 4>& registry() {
  static const std::array<Entry, 4> entries{{
      {"exact", "Held-Karp dynamic programming: the optimal tour, up to 12 stops per robot",
       [](const PlannerOptions&) { return make_exact_planner(); }},
      {"nearest", "nearest-neighbour construction alone: microseconds, about 20 % above optimal",
       [](const PlannerOptions&) { return make_nearest_planner(); }},
      {"two-opt", "greedy and nearest-neighbour starts improved by 2-opt and Or-opt: within ~1 % in < 0.1 ms at N=100",
       [](const PlannerOptions&) { return make_two_opt_planner(); }},
      {"ils", "iterated local search (double-bridge kicks) around two-opt: within ~0.3 %, a few ms per tour",
       [](const PlannerOptions& options) { return make_ils_planner(options); }},
  }};
  return entries;
}

}  // namespace

std::unique_ptr<Planner> make_planner(std::string_view name, const PlannerOptions& options) {
  for (const Entry& entry : registry())
    if (entry.name == name) return entry.make(options);
  std::vector<std::string> names = planner_names();
  std::sort(names.begin(), names.end());
  std::string known;
  for (const auto& n : names) known += (known.empty() ? "" : ", ") + n;
  throw Error("unknown planner '" + std::string(name) + "' (known: " + known + ")");
}

std::string_view planner_summary(std::string_view name) {
  for (const Entry& entry : registry())
    if (entry.name == name) return entry.summary;
  return {};
}

std::vector<std::string> planner_names() {
  std::vector<std::string> names;
  for (const Entry& entry : registry()) names.emplace_back(entry.name);
  return names;
}

}  // namespace mrta
