#include "cli/solve_request.hpp"

#include <fmt/format.h>

#include <chrono>
#include <filesystem>

#include "agents/checkpoint.hpp"
#include "env/error.hpp"
#include "env/generators.hpp"
#include "env/loaders.hpp"
#include "env/rollout/grid.hpp"
#include "env/rollout/map_sites.hpp"
#include "learners/agent_allocator.hpp"
#include "solvers/allocator.hpp"
#include "solvers/search_allocator.hpp"

namespace mrta::cli {

namespace {

Instance load_or_generate(const SolveRequest& request, const std::optional<rollout::Scenario>& scenario) {
  if (scenario) {
    Instance instance = rollout::to_instance(*scenario);
    if (!request.from_starts) instance.starts = Points(0, 2);
    return instance;
  }
  Instance instance = request.given                     ? *request.given
                      : !request.instance_file.empty() ? load_instance(request.instance_file)
                      : request.clusters > 0           ? clustered_instance(request.random, request.seed, {request.clusters})
                                                       : uniform_instance(request.random, request.seed);
  if (!request.starts_file.empty()) instance.starts = load_starts(request.starts_file);
  if (request.starts) instance.starts = *request.starts;
  return instance;
}

ProblemDef problem_of(const SolveRequest& request, const Instance& instance) {
  ProblemDef problem;
  problem.robots = *request.robots;
  problem.objective = parse_objective(request.objective);
  problem.min_per_robot = request.min_per_robot;
  problem.open = request.open;
  if (request.depot >= 0) {
    if (instance.starts.rows() > 0)
      throw Error(instance.name + ": --depot cannot be combined with start positions (from --starts or the instance's \"starts\")");
    problem.depot = DepotKind::shared;
    problem.depot_index = request.depot;
  } else if (instance.starts.rows() > 0) {
    problem.depot = DepotKind::starts;
  }
  return problem;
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

nlohmann::json rows_json(const Points& points) {
  nlohmann::json list = nlohmann::json::array();
  for (Eigen::Index i = 0; i < points.rows(); ++i) list.push_back({points(i, 0), points(i, 1)});
  return list;
}

}  // namespace

SolveOutcome run_solve(SolveRequest& request) {
  const int sources = (request.given ? 1 : 0) + (!request.instance_file.empty() ? 1 : 0) + (request.random > 0 ? 1 : 0) +
                      (!request.scenario_file.empty() ? 1 : 0);
  if (sources == 0) throw Error("solve: give --instance FILE or --random N (or --scenario FILE)");
  if (sources > 1) throw Error("solve: give one of an instance, --instance FILE, --random N or --scenario FILE");
  const bool grid = request.distance == "grid";
  if (grid && request.scenario_file.empty()) throw Error("solve: --distance grid needs --scenario FILE");
  SolveOutcome out;
  if (!request.scenario_file.empty()) {
    out.scenario = rollout::load_scenario(request.scenario_file);
    // One robot per start pose: --robots, if given, must agree.
    const int robots = static_cast<int>(out.scenario->starts.size());
    if (request.robots && *request.robots != robots)
      throw Error(fmt::format("{}: --robots {} but the scenario has {} robots", request.scenario_file, *request.robots, robots));
    request.robots = robots;
  }
  // A model built for one K sets K when --robots is not given.
  std::unique_ptr<Agent> agent;
  if (!request.agent.empty()) {
    std::filesystem::path loaded;
    agent = resolve_agent(request.agent, default_models_dir(), &loaded);
    out.agent_file = loaded.string();
    if (!agent->any_robots() && !request.robots) request.robots = agent->dims().robots;
    if (!agent->any_robots() && request.robots != agent->dims().robots)
      throw Error(wrong_k_message(request.agent, *agent, *request.robots));
  }
  if (!request.robots) request.robots = 3;
  out.instance = load_or_generate(request, out.scenario);
  SolveDef& def = out.def;
  def.allocator = request.allocator;
  def.planner = request.planner;
  def.planner_options.ils_iterations = request.ils_iterations;
  def.planner_options.ils_seconds = request.ils_seconds;
  def.problem = problem_of(request, out.instance);
  def.metric = grid ? Metric::euclidean : parse_metric(request.distance);
  def.seed = request.seed;
  // A scenario's allocator sees the workspace frame, as an agent trained on that map (`train --scenario`) did.
  if (out.scenario) def.frame = rollout::workspace_frame(*out.scenario);
  def.samples = request.samples;
  if (!request.refine.empty()) def.refine = parse_search_budget(request.refine);
  if (!request.search_budget.empty() && def.allocator != "search")
    throw Error("solve: --search-budget is for --allocator search (to improve another allocator's plan: --refine)");
  // --distance grid: obstacle-aware path lengths in place of the Euclidean matrix,
  // over the waypoints only unless the docks are the depots (a shared depot is a waypoint).
  std::optional<DistanceMatrix> grid_dist;
  const auto grid_start = std::chrono::steady_clock::now();
  if (grid) {
    rollout::GridDef grid_def = rollout::RolloutDef{}.grid;
    grid_def.resolution = request.grid_resolution;
    grid_dist = rollout::grid_distances(*out.scenario, rollout::OccupancyGrid(*out.scenario, grid_def),
                                        def.problem.depot == DepotKind::starts, request.scenario_file);
  }
  // The reported time is the whole solve, the grid distances' search included.
  const double grid_seconds =
      grid ? std::chrono::duration<double>(std::chrono::steady_clock::now() - grid_start).count() : 0.0;
  auto run = [&](Allocator& allocator) {
    Solution solution =
        grid_dist ? solve(out.instance, def, allocator, *grid_dist) : solve(out.instance, def, allocator);
    solution.seconds += grid_seconds;
    return solution;
  };
  if (agent) {
    AgentAllocator allocator(std::move(agent), {request.augment, request.force});
    def.allocator = request.agent;
    out.solution = run(allocator);
    out.warnings = allocator.warnings();
  } else if (!request.search_budget.empty()) {
    SearchAllocator allocator(parse_search_budget(request.search_budget));
    out.solution = run(allocator);
  } else {
    out.solution = run(*make_allocator(def.allocator));
  }
  return out;
}

nlohmann::json plan_json(const SolveOutcome& outcome, const SolveRequest& request) {
  const Instance& instance = outcome.instance;
  const SolveDef& def = outcome.def;
  const Solution& s = outcome.solution;
  nlohmann::json routes = nlohmann::json::array(), sizes = nlohmann::json::array();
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
          {"distance", request.distance},
          {"depot", depot_name(def.problem)},
          {"open", def.problem.open},
          {"min_per_robot", def.problem.min_per_robot},
          {"seed", def.seed},
          {"refine", request.refine.empty() ? nlohmann::json(nullptr) : nlohmann::json(request.refine)},
          {"coordinates", rows_json(instance.waypoints)},
          {"starts", rows_json(instance.starts)},
          {"cost", s.plan.cost},
          {"routes", routes},
          {"route_lengths", s.plan.route_lengths},
          {"route_sizes", sizes},
          {"degenerate", s.plan.degenerate},
          {"seconds", s.seconds},
          // `mrta plot routes` draws a scenario's plan on its map (and grid paths) from these.
          {"scenario", request.scenario_file.empty() ? nlohmann::json(nullptr) : nlohmann::json(request.scenario_file)},
          {"grid_resolution",
           request.distance == "grid" ? nlohmann::json(request.grid_resolution) : nlohmann::json(nullptr)}};
}

std::string method_of(const SolveOutcome& outcome, const SolveRequest& request) {
  const std::string& allocator = outcome.def.allocator;
  std::string method = outcome.solution.planner == allocator ? allocator : allocator + " + " + outcome.solution.planner;
  if (outcome.def.refine) method += " + refine " + request.refine;
  return method;
}

}  // namespace mrta::cli
