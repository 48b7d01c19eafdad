#include "solvers/exact_mtsp.hpp"

#include <algorithm>
#include <bit>
#include <cassert>
#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "env/error.hpp"
#include "solvers/planner.hpp"

namespace mrta {

namespace {

using Mask = std::uint32_t;
constexpr double inf = std::numeric_limits<double>::infinity();

int popcount(Mask set) { return std::popcount(set); }
int lowest(Mask set) { return std::countr_zero(set); }
Mask bit(int i) { return Mask{1} << i; }

// choice[k][S]: the subset robot k takes when robots 0..k share S (16 bits: n <= 16).
using Choices = std::vector<std::vector<std::uint16_t>>;

// The optimal route over every subset of the local stops for one kind of ends.
struct RouteTable {
  std::vector<double> cost;        // [subset]: optimal tour_length over it (0 for the empty set)
  std::vector<std::int8_t> last;   // [subset]: local stop the optimal route ends at (-1: empty)
  std::vector<std::int8_t> pred;   // [subset · n + j]: stop before j on the best path over subset ending
                                   // at j (-1: j is the first)
};

// Local stop i is node nodes[i] of the distance matrix.
struct Stops {
  const DistanceMatrix& dist;
  std::vector<int> nodes;
  std::vector<double> local;  // n×n row-major copy of their distances: the DP's inner loop stays in cache

  Stops(const DistanceMatrix& d, std::vector<int> ids) : dist(d), nodes(std::move(ids)) {
    const int n = size();
    local.resize(static_cast<std::size_t>(n) * n);
    for (int i = 0; i < n; ++i)
      for (int j = 0; j < n; ++j) local[static_cast<std::size_t>(i) * n + j] = dist(nodes[i], nodes[j]);
  }
  int size() const { return static_cast<int>(nodes.size()); }
  double operator()(int i, int j) const { return local[static_cast<std::size_t>(i) * size() + j]; }
};

// Held-Karp over all subsets at once: path[S·n + j] is the cheapest path that
// covers S and ends at j, and pred[S·n + j] the stop before j on it. It starts
// at the origin if there is one; a free closed cycle is anchored at the lowest
// stop of S (every cycle passes it, so nothing is lost, and S \ {j} keeps the
// same anchor for j != lowest); a free open path may start anywhere.
void fill_paths(const Stops& stops, TourEnds ends, std::vector<double>& path, std::vector<std::int8_t>& pred) {
  const int n = stops.size();
  const Mask subsets = bit(n);
  const bool anchored = ends.origin < 0 && !ends.open;
  auto at = [n](Mask set, int j) { return static_cast<std::size_t>(set) * n + j; };
  path.assign(static_cast<std::size_t>(subsets) * n, inf);
  pred.assign(path.size(), -1);
  // Subsets in increasing order: S \ {j} < S is always done before S.
  for (Mask set = 1; set < subsets; ++set) {
    if (popcount(set) == 1) {
      const int j = lowest(set);
      path[at(set, j)] = ends.origin >= 0 ? stops.dist(ends.origin, stops.nodes[j]) : 0.0;
      continue;
    }
    for (Mask js = set; js; js &= js - 1) {
      const int j = lowest(js);
      if (anchored && j == lowest(set)) continue;  // the anchor only begins a cycle: stays inf
      const Mask before = set ^ bit(j);
      double best = inf;
      int arg = -1;
      for (Mask is = before; is; is &= is - 1) {
        const int i = lowest(is);
        const double via = path[at(before, i)] + stops(i, j);
        if (via < best) {
          best = via;
          arg = i;
        }
      }
      path[at(set, j)] = best;
      pred[at(set, j)] = static_cast<std::int8_t>(arg);
    }
  }
}

// Closes each subset's best path: back to the origin, back to the anchor, or
// (open) not at all; the cheapest end is the route's cost.
void close_paths(const Stops& stops, TourEnds ends, const std::vector<double>& path, RouteTable& table) {
  const int n = stops.size();
  const Mask subsets = bit(n);
  table.cost.assign(subsets, 0.0);
  table.last.assign(subsets, -1);
  for (Mask set = 1; set < subsets; ++set) {
    double best = inf;
    for (Mask js = set; js; js &= js - 1) {
      const int j = lowest(js);
      double back = 0.0;
      if (!ends.open) back = ends.origin >= 0 ? stops.dist(stops.nodes[j], ends.origin) : stops(j, lowest(set));
      const double total = path[static_cast<std::size_t>(set) * n + j] + back;
      if (total < best) {
        best = total;
        table.last[set] = static_cast<std::int8_t>(j);
      }
    }
    table.cost[set] = best;
  }
}

// `path` is scratch (2^n·n doubles), reused across calls.
RouteTable route_table(const Stops& stops, TourEnds ends, std::vector<double>& path) {
  RouteTable table;
  fill_paths(stops, ends, path, table.pred);
  close_paths(stops, ends, path, table);
  return table;
}

// The optimal route over `set` in visiting order, as nodes of the distance matrix.
std::vector<int> route_of(const RouteTable& table, const Stops& stops, Mask set) {
  const int n = stops.size();
  std::vector<int> route;
  for (int j = table.last[set]; set != 0;) {
    route.push_back(stops.nodes[j]);
    const int before = table.pred[static_cast<std::size_t>(set) * n + j];
    set ^= bit(j);
    j = before;
  }
  std::reverse(route.begin(), route.end());
  return route;
}

// costs[k][T]: robot k's route cost over T, inf where T is not allowed (fewer
// than `min_size` stops, or over a cap). Returns the choices of robots 1..K-1
// (robot 0 takes what is left) and the optimal objective in `value` (inf: no
// partition allowed).
template <class Combine>
Choices partition(const std::vector<const std::vector<double>*>& costs, Mask all, int min_size, Combine combine,
                  double& value) {
  const int robots = static_cast<int>(costs.size()), n = popcount(all);
  Choices choice(static_cast<std::size_t>(robots));
  std::vector<double> previous = *costs[0], current(previous.size(), inf);  // f_0 = c_0
  for (int k = 1; k < robots; ++k) {
    const std::vector<double>& cost = *costs[k];
    choice[k].assign(previous.size(), 0);
    // Robots 0..k need (k+1)·min_size stops and leave the others (K-1-k)·min_size:
    // sets outside that range are inf, without enumerating their submasks.
    const int fewest = (k + 1) * min_size, most = n - (robots - 1 - k) * min_size;
    // The last robot is asked about the whole set only: 2^n instead of 3^n.
    for (Mask set = k + 1 == robots ? all : 0; set <= all; ++set) {
      current[set] = inf;
      if (popcount(set) < fewest || popcount(set) > most) continue;
      double best = inf;
      std::uint16_t arg = 0;
      // Every submask T of set, set itself first and the empty set last.
      for (Mask take = set;; take = (take - 1) & set) {
        const double v = combine(previous[set ^ take], cost[take]);
        if (v < best) {
          best = v;
          arg = static_cast<std::uint16_t>(take);
        }
        if (take == 0) break;
      }
      current[set] = best;
      choice[k][set] = arg;
    }
    std::swap(previous, current);
  }
  value = previous[all];
  return choice;
}

// Subsets per robot, from the partition's choices: the last robot's first.
std::vector<Mask> subsets_of(const Choices& choice, Mask all) {
  std::vector<Mask> taken(choice.size());
  for (std::size_t k = choice.size(); k-- > 1;) {
    taken[k] = choice[k][all];
    all ^= taken[k];
  }
  taken[0] = all;
  return taken;
}

// Robot costs with the subsets it may not take set to inf: fewer than
// `min_size` stops, or a cost above `cap`.
std::vector<double> allowed(const std::vector<double>& cost, int min_size, double cap) {
  std::vector<double> out(cost);
  for (Mask set = 0; set < out.size(); ++set)
    if (popcount(set) < min_size || out[set] > cap) out[set] = inf;
  return out;
}

// Route tables of every kind of ends: one shared by all robots, or one per
// robot when each leaves from its own start. Robot k's is table_of(tables, k).
std::vector<RouteTable> route_tables(const Stops& stops, const ProblemDef& problem, int waypoints) {
  std::vector<RouteTable> tables;
  std::vector<double> scratch;  // 2^n·n doubles, shared by the tables' programmes
  const int kinds = problem.depot == DepotKind::starts ? problem.robots : 1;
  for (int k = 0; k < kinds; ++k) tables.push_back(route_table(stops, tour_ends(problem, waypoints, k), scratch));
  return tables;
}

const RouteTable& table_of(const std::vector<RouteTable>& tables, int robot) {
  return tables[tables.size() == 1 ? 0 : robot];
}

// Every robot's allowed costs (see allowed()), one pointer per robot.
struct RobotCosts {
  std::vector<std::vector<double>> per_kind;
  std::vector<const std::vector<double>*> per_robot;  // into per_kind

  RobotCosts(const RobotCosts&) = delete;
  RobotCosts(const std::vector<RouteTable>& tables, int robots, int min_size, double cap) {
    for (const RouteTable& table : tables) per_kind.push_back(allowed(table.cost, min_size, cap));
    for (int k = 0; k < robots; ++k) per_robot.push_back(&per_kind[tables.size() == 1 ? 0 : k]);
  }
};

// The subset each robot takes in an optimal partition of `all`.
std::vector<Mask> best_partition(const std::vector<RouteTable>& tables, const ProblemDef& problem, Mask all) {
  const int robots = problem.robots, min_size = problem.min_per_robot;
  const auto plus = [](double a, double b) { return a + b; };
  const RobotCosts costs(tables, robots, min_size, inf);
  double value = inf;
  if (problem.objective == Objective::sum)
    return subsets_of(partition(costs.per_robot, all, min_size, plus, value), all);

  partition(costs.per_robot, all, min_size, [](double a, double b) { return std::max(a, b); }, value);
  // Many partitions share the optimal makespan; take the shortest in total
  // among them, so the routes other than the longest are not needlessly long.
  // `value` is one route's cost exactly (max does no arithmetic), so capping
  // at it keeps every optimal partition; the cap's 1e-12 also keeps routes
  // that tie with it but were summed in another order (duplicate points).
  const RobotCosts capped(tables, robots, min_size, value * (1 + 1e-12));
  double total = inf;
  return subsets_of(partition(capped.per_robot, all, min_size, plus, total), all);
}

std::vector<int> allocatable_nodes(const ProblemDef& problem, int waypoints) {
  std::vector<int> nodes;
  for (int i = 0; i < waypoints; ++i)
    if (problem.depot != DepotKind::shared || i != problem.depot_index) nodes.push_back(i);
  return nodes;
}

// mrta::Error unless the problem can be solved exactly on these distances.
void check(const ProblemDef& problem, int waypoints, const DistanceMatrix& dist) {
  const std::string who = "allocator 'exact-mtsp'";
  if (dist.size() < waypoints)
    throw Error(who + ": distance matrix over " + std::to_string(dist.size()) + " nodes for " +
                std::to_string(waypoints) + " waypoints");
  validate(problem, waypoints, problem.depot == DepotKind::starts ? dist.size() - waypoints : 0, who);
  const int allocatable_count = allocatable(problem, waypoints);
  if (allocatable_count > ExactMtspAllocator::max_waypoints)
    throw Error(who + " solves at most " + std::to_string(ExactMtspAllocator::max_waypoints) +
                " allocatable waypoints, got " + std::to_string(allocatable_count) +
                "; use 'kmeans' or another allocator");
  if (static_cast<long long>(problem.robots) * problem.min_per_robot > allocatable_count)
    throw Error(who + ": min_per_robot " + std::to_string(problem.min_per_robot) + " for " +
                std::to_string(problem.robots) + " robots needs more than the " +
                std::to_string(allocatable_count) + " allocatable waypoints");
}

}  // namespace

std::optional<Plan> ExactMtspAllocator::plan(const Points& points, const DistanceMatrix& dist,
                                             const ProblemDef& problem, std::uint64_t) {
  const int waypoints = static_cast<int>(points.rows());
  check(problem, waypoints, dist);
  const Stops stops(dist, allocatable_nodes(problem, waypoints));
  const std::vector<RouteTable> tables = route_tables(stops, problem, waypoints);
  const std::vector<Mask> taken = best_partition(tables, problem, bit(stops.size()) - 1);

  Plan plan;
  for (int k = 0; k < problem.robots; ++k) {
    const TourEnds ends = tour_ends(problem, waypoints, k);
    plan.routes.push_back(route_of(table_of(tables, k), stops, taken[k]));
    plan.route_lengths.push_back(tour_length(dist, plan.routes.back(), ends));
    [[maybe_unused]] const double planned = table_of(tables, k).cost[taken[k]];
    assert(std::abs(plan.route_lengths.back() - planned) <= 1e-9 * std::max(1.0, planned));
  }
  plan.cost = objective_cost(problem.objective, plan.route_lengths);
  plan.degenerate = false;  // every robot's subset has min_per_robot stops or more
  return plan;
}

}  // namespace mrta
