// One `mrta solve` request, run and turned into its JSON plan: the command's
// options as plain fields, so the CLI (cli/solve_command.cpp) and the Python
// module's mrta.solve (python/) run the same code and print the same keys.
//
// The instance comes from exactly one of: `given` (an Instance built by the
// caller, e.g. from a NumPy array), `instance_file`, `random` N (seeded, with
// `clusters` blobs if > 0), or `scenario_file` (one robot per start pose).
#pragma once

#include <cstdint>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "env/instance.hpp"
#include "env/rollout/rollout_def.hpp"
#include "env/rollout/scenario.hpp"
#include "solvers/planner.hpp"
#include "solvers/solve.hpp"

namespace mrta::cli {

struct SolveRequest {
  std::optional<Instance> given;  // an instance built by the caller, in its own units
  std::string instance_file;
  int random = 0;
  int clusters = 0;
  std::uint64_t seed = 0;
  std::optional<int> robots;  // K; unset: 3, a fixed-K agent's K, or the scenario's robots
  std::string allocator = "kmeans";
  std::string agent;   // checkpoint, training folder or shipped model name: allocate with it
  int samples = 0;
  int augment = 1;     // views of the unit square an agent allocates from (1 or 8)
  bool force = false;  // run a model on a problem it was not trained for
  std::string planner = std::string(default_planner);
  std::string objective = "sum";
  int min_per_robot = ProblemDef{}.min_per_robot;
  int depot = -1;  // >= 0: a shared depot at this waypoint
  std::string starts_file;
  std::optional<Points> starts;  // K×2 docks in instance units, instead of starts_file
  bool open = false;
  std::string distance = "euclidean";
  int ils_iterations = PlannerOptions{}.ils_iterations;
  double ils_seconds = PlannerOptions{}.ils_seconds;
  std::string refine;         // BUDGET of route-to-route search after the allocation: 500, 50ms, 2s
  std::string search_budget;  // BUDGET of --allocator search (default: its 1000 rounds)
  std::string scenario_file;  // a rollout scenario instead of an instance
  bool from_starts = false;   // scenario: the robots' start poses are fixed depots
  double grid_resolution = rollout::RolloutDef{}.grid.resolution;  // --distance grid, m
};

struct SolveOutcome {
  Instance instance;
  SolveDef def;  // def.allocator names the agent spec when an agent allocated
  Solution solution;
  std::optional<rollout::Scenario> scenario;
  std::vector<std::string> warnings;  // an agent run on a problem unlike its training ("was trained for ...")
  std::string agent_file;             // the checkpoint an agent spec resolved to (empty without an agent)
};

// Loads or builds the instance, checks the options (mrta::Error naming the
// problem) and solves. `request.robots` is filled in when it was unset.
SolveOutcome run_solve(SolveRequest& request);

// The plan as `mrta solve --json` prints it (README: instance, robots, ..., seconds).
nlohmann::json plan_json(const SolveOutcome& outcome, const SolveRequest& request);

// "kmeans + two-opt + refine 50": what produced the plan.
std::string method_of(const SolveOutcome& outcome, const SolveRequest& request);

}  // namespace mrta::cli
