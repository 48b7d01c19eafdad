// What is asked of an allocation besides the waypoints: how many robots, what
// counts as cost, where robots leave from. Defaults are the paper's.
#pragma once

#include <string>
#include <string_view>

namespace mrta {

enum class Objective {
  sum,  // total length of the K tours (the paper's eq. 1)
  max,  // makespan: the longest tour
};

Objective parse_objective(std::string_view name);  // "sum" | "max"; mrta::Error otherwise
std::string_view to_string(Objective objective);

enum class DepotKind {
  none,    // the paper's free depots: each tour is a closed cycle over its own waypoints
  shared,  // every robot leaves from waypoint `depot_index`, which is not allocated
  starts,  // robot k leaves from its own start (a dock that is not a waypoint)
};

struct ProblemDef;
// "none", "starts", or a shared depot's 0-based index ("0"): the `depot` field of plans and tables.
std::string depot_name(const ProblemDef& problem);

struct ProblemDef {
  int robots = 3;                        // K >= 1
  Objective objective = Objective::sum;
  int min_per_robot = 1;                 // fewer allocated waypoints than this makes a plan degenerate
  DepotKind depot = DepotKind::none;
  int depot_index = -1;                  // shared: 0-based waypoint index
  bool open = false;                     // tours end at their last waypoint instead of returning
};

// Throws mrta::Error naming `source` when the problem cannot be posed on N
// waypoints and `starts` docks: K = 0, fewer allocatable waypoints than robots,
// min_per_robot < 0, a depot index out of range, or a number of starts != K.
void validate(const ProblemDef& problem, int waypoints, int starts, std::string_view source);

// Waypoints that robots share out: all of them, less a shared depot.
inline int allocatable(const ProblemDef& problem, int waypoints) {
  return problem.depot == DepotKind::shared ? waypoints - 1 : waypoints;
}

}  // namespace mrta
