#include "env/problem.hpp"

#include <string>

#include "env/error.hpp"

namespace mrta {

Objective parse_objective(std::string_view name) {
  if (name == "sum") return Objective::sum;
  if (name == "max") return Objective::max;
  throw Error("unknown objective '" + std::string(name) + "' (known: sum, max)");
}

std::string_view to_string(Objective objective) { return objective == Objective::sum ? "sum" : "max"; }

void validate(const ProblemDef& problem, int waypoints, int starts, std::string_view source) {
  const std::string where(source);
  if (problem.robots <= 0)
    throw Error(where + ": the number of robots must be at least 1 (got " + std::to_string(problem.robots) + ")");
  if (problem.min_per_robot < 0)
    throw Error(where + ": min_per_robot must be >= 0 (got " + std::to_string(problem.min_per_robot) + ")");
  if (problem.depot == DepotKind::shared && (problem.depot_index < 0 || problem.depot_index >= waypoints))
    throw Error(where + ": depot index " + std::to_string(problem.depot_index) + " is outside 0.." +
                std::to_string(waypoints - 1));
  if (problem.depot == DepotKind::starts && starts != problem.robots)
    throw Error(where + ": " + std::to_string(starts) + " start positions given for " +
                std::to_string(problem.robots) + " robots");
  const int shared = allocatable(problem, waypoints);
  if (shared < problem.robots)
    throw Error(where + ": " + std::to_string(shared) + " allocatable waypoints are fewer than the " +
                std::to_string(problem.robots) + " robots");
}

std::string depot_name(const ProblemDef& problem) {
  switch (problem.depot) {
    case DepotKind::none: return "none";
    case DepotKind::shared: return std::to_string(problem.depot_index);
    case DepotKind::starts: return "starts";
  }
  return "none";
}

}  // namespace mrta
