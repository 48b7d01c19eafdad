// `mrta solve (--instance FILE | --random N --seed S) --robots K [--allocator NAME]
//   [--planner NAME] [--objective sum|max] [--min-per-robot M] [--depot INDEX | --starts FILE]
//   [--open] [--distance euclidean|tsplib] [--refine BUDGET] [--search-budget BUDGET]
//   [--json] [--plot FILE.svg]`
// `mrta solve --scenario FILE [--from-starts | --depot INDEX] [--distance euclidean|grid]
//   [--grid-resolution M] ...`: a rollout scenario's waypoints, one robot per start pose (env/rollout/).
#include <fmt/format.h>

#include <iostream>
#include <nlohmann/json.hpp>
#include <optional>

#include "cli/commands.hpp"
#include "cli/route_picture.hpp"
#include "env/atomic_file.hpp"
#include "env/error.hpp"
#include "env/json_file.hpp"
#include "env/generators.hpp"
#include "env/loaders.hpp"
#include "env/rollout/grid.hpp"
#include "env/rollout/map_sites.hpp"
#include "env/rollout/rollout.hpp"
#include "agents/checkpoint.hpp"
#include "learners/agent_allocator.hpp"
#include "solvers/allocator.hpp"
#include "solvers/search_allocator.hpp"
#include "solvers/solve.hpp"

namespace mrta::cli {

namespace {

struct SolveArgs {
  std::string instance_file;
  int random = 0;
  int clusters = 0;
  std::uint64_t seed = 0;
  int robots = 3;
  std::string allocator = "kmeans";
  std::string agent;
  int samples = 0;
  int augment = 1;     // --augment: views of the unit square an agent allocates from
  bool force = false;  // --force: run a model on a problem it was not trained for
  std::string planner = std::string(default_planner);
  std::string objective = "sum";
  int min_per_robot = ProblemDef{}.min_per_robot;
  int depot = -1;
  std::string starts_file;
  bool open = false;
  std::string distance = "euclidean";
  int ils_iterations = PlannerOptions{}.ils_iterations;
  double ils_seconds = PlannerOptions{}.ils_seconds;
  std::string refine;         // BUDGET of route-to-route search after the allocation: 500, 50ms, 2s
  std::string search_budget;  // BUDGET of --allocator search (default: its 1000 rounds)
  bool json = false;
  std::string plot;
  std::string scenario_file;  // a rollout scenario instead of an instance
  bool from_starts = false;   // scenario: the robots' start poses are fixed depots
  double grid_resolution = rollout::RolloutDef{}.grid.resolution;  // --distance grid, m
};

Instance load_or_generate(const SolveArgs& args, const std::optional<rollout::Scenario>& scenario) {
  if (scenario) {
    Instance instance = rollout::to_instance(*scenario);
    if (!args.from_starts) instance.starts = Points(0, 2);
    return instance;
  }
  Instance instance = !args.instance_file.empty() ? load_instance(args.instance_file)
                      : args.clusters > 0        ? clustered_instance(args.random, args.seed, {args.clusters})
                                                 : uniform_instance(args.random, args.seed);
  if (!args.starts_file.empty()) instance.starts = load_starts(args.starts_file);
  return instance;
}

ProblemDef problem_of(const SolveArgs& args, const Instance& instance) {
  ProblemDef problem;
  problem.robots = args.robots;
  problem.objective = parse_objective(args.objective);
  problem.min_per_robot = args.min_per_robot;
  problem.open = args.open;
  if (args.depot >= 0) {
    if (instance.starts.rows() > 0)
      throw Error(instance.name + ": --depot cannot be combined with start positions (from --starts or the instance's \"starts\")");
    problem.depot = DepotKind::shared;
    problem.depot_index = args.depot;
  } else if (instance.starts.rows() > 0) {
    problem.depot = DepotKind::starts;
  }
  return problem;
}

nlohmann::json to_json(const Instance& instance, const SolveDef& def, const SolveArgs& args, const Solution& s) {
  nlohmann::json routes = nlohmann::json::array(), sizes = nlohmann::json::array();
  auto rows = [](const Points& points) {
    nlohmann::json list = nlohmann::json::array();
    for (Eigen::Index i = 0; i < points.rows(); ++i) list.push_back({points(i, 0), points(i, 1)});
    return list;
  };
  for (const auto& route : s.plan.routes) {
    routes.push_back(route);
    sizes.push_back(route.size());
  }
  return {{"instance", instance.name},
          {"waypoints", instance.size()},
          {"robots", def.problem.robots},
          {"objective", std::string(to_string(def.problem.objective))},
          {"allocator", def.allocator},
          {"planner", s.planner},
          {"distance", args.distance},
          {"depot", depot_name(def.problem)},
          {"open", def.problem.open},
          {"min_per_robot", def.problem.min_per_robot},
          {"seed", def.seed},
          {"refine", args.refine.empty() ? nlohmann::json(nullptr) : nlohmann::json(args.refine)},
          {"coordinates", rows(instance.waypoints)},
          {"starts", rows(instance.starts)},
          {"cost", s.plan.cost},
          {"routes", routes},
          {"route_lengths", s.plan.route_lengths},
          {"route_sizes", sizes},
          {"degenerate", s.plan.degenerate},
          {"seconds", s.seconds},
          // `mrta plot routes` draws a scenario's plan on its map (and grid paths) from these.
          {"scenario", args.scenario_file.empty() ? nlohmann::json(nullptr) : nlohmann::json(args.scenario_file)},
          {"grid_resolution", args.distance == "grid" ? nlohmann::json(args.grid_resolution) : nlohmann::json(nullptr)}};
}

// What produced the plan: the allocator and the planner that ordered its tours (one name when
// the allocator planned them itself), then the refinement.
std::string method_of(const SolveDef& def, const SolveArgs& args, const Solution& s) {
  std::string method = s.planner == def.allocator ? def.allocator : def.allocator + " + " + s.planner;
  if (def.refine) method += " + refine " + args.refine;
  return method;
}

void print_summary(const Instance& instance, const SolveDef& def, const SolveArgs& args, const Solution& s) {
  std::cout << fmt::format("{}: {} waypoints, {} robots, {}: cost {:.2f} ({} objective) in {:.3f} ms\n",
                           instance.name, instance.size(), def.problem.robots, method_of(def, args, s), s.plan.cost,
                           to_string(def.problem.objective), s.seconds * 1e3);
  for (std::size_t k = 0; k < s.plan.routes.size(); ++k)
    std::cout << fmt::format("  robot {}: {:4} waypoints, length {:.2f}\n", k, s.plan.routes[k].size(),
                             s.plan.route_lengths[k]);
  if (s.plan.degenerate)
    std::cout << fmt::format("  degenerate: a robot has fewer than {} waypoints\n", def.problem.min_per_robot);
}

// "moe-n100-k3 allocates to 3 robots, not 4; shipped models for 4 robots: moe-n50-k4, moe-n100-k4".
std::string wrong_k_message(const std::string& spec, const Agent& agent, int robots) {
  std::string others;
  for (const auto& model : shipped_models(default_models_dir())) {
    const auto candidate = load_agent(model);
    const bool fits = candidate->any_robots()
                          ? !candidate->trained_for() || (candidate->trained_for()->robots_min <= robots &&
                                                          robots <= candidate->trained_for()->robots_max)
                          : candidate->dims().robots == robots;
    if (fits) others += (others.empty() ? "" : ", ") + model.stem().string();
  }
  return fmt::format("{} ({}) allocates to {} robots, not {}; {}", spec, agent.name(), agent.dims().robots, robots,
                     others.empty() ? "no shipped model takes that many (train one: mrta train --robots " +
                                          std::to_string(robots) + ")"
                                    : "shipped models for " + std::to_string(robots) + " robots: " + others);
}

}  // namespace

void add_solve(CLI::App& app) {
  auto args = std::make_shared<SolveArgs>();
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
  cmd->add_option("--robots,-k", args->robots, "Number of robots K")->capture_default_str();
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
                  "Improve the plan by route-to-route search for BUDGET: rounds (500) or time (50ms, 2s)");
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
  cmd->add_flag("--json", args->json, "Print the plan as one JSON object");
  cmd->add_option("--plot", args->plot, "Write an SVG route map to this file");

  cmd->callback([args, cmd] {
    if (args->instance_file.empty() && args->random == 0 && args->scenario_file.empty())
      throw Error("solve: give --instance FILE or --random N (or --scenario FILE)");
    const bool grid = args->distance == "grid";
    if (grid && args->scenario_file.empty()) throw Error("solve: --distance grid needs --scenario FILE");
    std::optional<rollout::Scenario> scenario;
    if (!args->scenario_file.empty()) {
      scenario = rollout::load_scenario(args->scenario_file);
      // One robot per start pose: --robots, if given, must agree.
      const int robots = static_cast<int>(scenario->starts.size());
      if (cmd->count("--robots") > 0 && args->robots != robots)
        throw Error(fmt::format("{}: --robots {} but the scenario has {} robots", args->scenario_file, args->robots, robots));
      args->robots = robots;
    }
    // A model built for one K sets K when --robots is not given.
    std::unique_ptr<Agent> agent;
    if (!args->agent.empty()) {
      std::filesystem::path loaded;
      agent = resolve_agent(args->agent, default_models_dir(), &loaded);
      if (std::filesystem::is_directory(args->agent)) std::cerr << "mrta: using " << loaded.string() << "\n";
      if (!agent->any_robots() && cmd->count("--robots") == 0 && !scenario) args->robots = agent->dims().robots;
      if (!agent->any_robots() && args->robots != agent->dims().robots)
        throw Error(wrong_k_message(args->agent, *agent, args->robots));
    }
    const Instance instance = load_or_generate(*args, scenario);
    SolveDef def;
    def.allocator = args->allocator;
    def.planner = args->planner;
    def.planner_options.ils_iterations = args->ils_iterations;
    def.planner_options.ils_seconds = args->ils_seconds;
    def.problem = problem_of(*args, instance);
    def.metric = grid ? Metric::euclidean : parse_metric(args->distance);
    def.seed = args->seed;
    // A scenario's allocator sees the workspace frame, as an agent trained on that map (`train --scenario`) did.
    if (scenario) def.frame = rollout::workspace_frame(*scenario);
    def.samples = args->samples;
    if (!args->refine.empty()) def.refine = parse_search_budget(args->refine);
    if (!args->search_budget.empty() && def.allocator != "search")
      throw Error("solve: --search-budget is for --allocator search (to improve another allocator's plan: --refine)");
    // --distance grid: obstacle-aware path lengths in place of the Euclidean matrix,
    // over the waypoints only unless the docks are the depots (a shared depot is a waypoint).
    std::optional<DistanceMatrix> grid_dist;
    if (grid) {
      rollout::GridDef grid_def = rollout::RolloutDef{}.grid;
      grid_def.resolution = args->grid_resolution;
      grid_dist = rollout::grid_distances(*scenario, rollout::OccupancyGrid(*scenario, grid_def),
                                          def.problem.depot == DepotKind::starts, args->scenario_file);
    }
    auto run = [&](Allocator& allocator) {
      return grid_dist ? solve(instance, def, allocator, *grid_dist) : solve(instance, def, allocator);
    };
    Solution solution;
    if (agent) {
      AgentAllocator allocator(std::move(agent), {args->augment, args->force});
      def.allocator = args->agent;
      solution = run(allocator);
      for (const auto& warning : allocator.warnings())
        std::cerr << "mrta: warning: " << args->agent << " was " << warning << "\n";
    } else if (!args->search_budget.empty()) {
      SearchAllocator allocator(parse_search_budget(args->search_budget));
      solution = run(allocator);
    } else {
      solution = run(*make_allocator(def.allocator));
    }

    if (!args->plot.empty()) {
      const std::string title = fmt::format("{}: {}, K={}, {} {:.2f}", instance.name, method_of(def, *args, solution),
                                            def.problem.robots, to_string(def.problem.objective), solution.plan.cost);
      ScenarioMap map{scenario ? &*scenario : nullptr, std::nullopt};
      if (grid) map.grid_resolution = args->grid_resolution;
      write_file_atomically(args->plot, route_picture(instance, def.problem, solution.plan, title, map));
    }
    if (args->json)
      std::cout << dump_json(to_json(instance, def, *args, solution)) << "\n";
    else
      print_summary(instance, def, *args, solution);
  });
}

}  // namespace mrta::cli
