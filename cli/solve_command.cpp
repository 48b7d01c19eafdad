// `mrta solve (--instance FILE | --random N --seed S) --robots K [--allocator NAME]
//   [--planner NAME] [--objective sum|max] [--min-per-robot M] [--depot INDEX | --starts FILE]
//   [--open] [--distance euclidean|tsplib] [--refine BUDGET] [--search-budget BUDGET]
//   [--json] [--plot FILE.svg]`
// `mrta solve --scenario FILE [--from-starts | --depot INDEX] [--distance euclidean|grid]
//   [--grid-resolution M] ...`: a rollout scenario's waypoints, one robot per start pose (env/rollout/).
#include <fmt/format.h>

#include <filesystem>
#include <iostream>

#include "cli/commands.hpp"
#include "cli/route_picture.hpp"
#include "cli/solve_request.hpp"
#include "env/atomic_file.hpp"
#include "env/json_file.hpp"

namespace mrta::cli {

namespace {

void print_summary(const SolveOutcome& outcome, const SolveRequest& request) {
  const Instance& instance = outcome.instance;
  const SolveDef& def = outcome.def;
  const Solution& s = outcome.solution;
  std::cout << fmt::format("{}: {} waypoints, {} robots, {}: cost {:.2f} ({} objective) in {:.3f} ms\n",
                           instance.name, instance.size(), def.problem.robots, method_of(outcome, request), s.plan.cost,
                           to_string(def.problem.objective), s.seconds * 1e3);
  for (std::size_t k = 0; k < s.plan.routes.size(); ++k)
    std::cout << fmt::format("  robot {}: {:4} waypoints, length {:.2f}\n", k, s.plan.routes[k].size(),
                             s.plan.route_lengths[k]);
  if (s.plan.degenerate)
    std::cout << fmt::format("  degenerate: a robot has fewer than {} waypoints\n", def.problem.min_per_robot);
}

}  // namespace

void add_solve(CLI::App& app) {
  auto args = std::make_shared<SolveRequest>();
  auto robots = std::make_shared<int>(3);  // --robots; the request's K only when given
  auto json = std::make_shared<bool>(false);
  auto plot = std::make_shared<std::string>();
  auto* cmd = app.add_subcommand("solve", "Allocate an instance's waypoints to robots and plan each robot's tour");
  auto* instance = cmd->add_option("--instance", args->instance_file, "Instance file: .tsp (TSPLIB), .json or .csv");
  auto* random = cmd->add_option("--random", args->random, "Solve a seeded uniform instance of N waypoints instead")
                     ->check(CLI::PositiveNumber);
  instance->excludes(random);
  cmd->add_option("--clustered", args->clusters, "With --random: draw from this many Gaussian blobs")
      ->needs(random)
      ->check(CLI::PositiveNumber);
  cmd->add_option("--seed", args->seed, "Seeds the generator and every random choice of allocator and planner")
      ->capture_default_str();
  cmd->add_option("--robots,-k", *robots, "Number of robots K")->capture_default_str();
  cmd->add_option("--allocator", args->allocator, "Allocator (see `mrta allocators`)")->capture_default_str();
  auto* agent = cmd->add_option("--agent", args->agent,
                                "Allocate with a trained agent: checkpoint file, training folder, or shipped model name");
  cmd->add_option("--samples", args->samples, "Best of S candidate allocations: samples of the agent's policy, or reseeded baselines")
      ->check(CLI::NonNegativeNumber);
  cmd->get_option("--allocator")->excludes(agent);
  cmd->add_option("--augment", args->augment,
                  "With --agent: also allocate from the unit square's 8 symmetries (8) and keep the best plan")
      ->needs(agent)
      ->check(CLI::IsMember({1, 8}));
  cmd->add_flag("--force", args->force,
                "With --agent: run a model on a problem it was not trained for (another depot kind, a K outside its range)")
      ->needs(agent);
  cmd->add_option("--planner", args->planner, "TSP planner (see `mrta planners`)")->capture_default_str();
  cmd->add_option("--objective", args->objective, "sum (total length) or max (makespan)")->capture_default_str();
  cmd->add_option("--min-per-robot", args->min_per_robot, "Fewer waypoints than this on a robot is degenerate")
      ->capture_default_str();
  auto* depot = cmd->add_option("--depot", args->depot, "Shared depot: 0-based waypoint index every robot leaves from")
                    ->check(CLI::NonNegativeNumber);
  auto* starts = cmd->add_option("--starts", args->starts_file, "Per-robot start positions: JSON [[x,y],...] or CSV");
  depot->excludes(starts);
  cmd->add_flag("--open", args->open, "End each tour at its last waypoint instead of returning");
  cmd->add_option("--distance", args->distance,
                  "euclidean (real distances), tsplib (the file's rounding) or grid (--scenario: around obstacles)")
      ->capture_default_str();
  cmd->add_option("--ils-iterations", args->ils_iterations, "ils planner: kicks per tour")->capture_default_str();
  cmd->add_option("--ils-seconds", args->ils_seconds, "ils planner: time budget per tour, 0 = none")
      ->capture_default_str();
  cmd->add_option("--refine", args->refine,
                  "Improve the plan by route-to-route search for BUDGET: rounds (500) or time (50ms, 2s; bounds the whole "
                  "search but its first descent)");
  cmd->add_option("--search-budget", args->search_budget,
                  "With --allocator search: its BUDGET, rounds or time (default: 1000 rounds)");
  auto* scenario = cmd->add_option("--scenario", args->scenario_file,
                                   "Solve a rollout scenario's waypoints (JSON), one robot per start pose");
  scenario->excludes(instance)->excludes(random)->excludes(starts);
  cmd->add_flag("--from-starts", args->from_starts, "With --scenario: tours leave from the robots' start poses (fixed depots)")
      ->needs(scenario)
      ->excludes(depot);
  cmd->add_option("--grid-resolution", args->grid_resolution, "With --distance grid: cell side of the occupancy grid, m")
      ->needs(scenario)
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  cmd->add_flag("--json", *json, "Print the plan as one JSON object");
  cmd->add_option("--plot", *plot, "Write an SVG route map to this file");

  cmd->callback([args, robots, json, plot, cmd] {
    if (cmd->count("--robots") > 0) args->robots = *robots;
    const SolveOutcome outcome = run_solve(*args);
    if (!args->agent.empty() && std::filesystem::is_directory(args->agent))
      std::cerr << "mrta: using " << outcome.agent_file << "\n";
    for (const auto& warning : outcome.warnings)
      std::cerr << "mrta: warning: " << args->agent << " was " << warning << "\n";
    if (!plot->empty()) {
      const Solution& s = outcome.solution;
      const std::string title = fmt::format("{}: {}, K={}, {} {:.2f}", outcome.instance.name, method_of(outcome, *args),
                                            outcome.def.problem.robots, to_string(outcome.def.problem.objective), s.plan.cost);
      ScenarioMap map{outcome.scenario ? &*outcome.scenario : nullptr, std::nullopt};
      if (args->distance == "grid") map.grid_resolution = args->grid_resolution;
      write_file_atomically(*plot, route_picture(outcome.instance, outcome.def.problem, s.plan, title, map));
    }
    if (*json)
      std::cout << dump_json(plan_json(outcome, *args)) << "\n";
    else
      print_summary(outcome, *args);
  });
}

}  // namespace mrta::cli
