#include "benchmarks/suite/suites.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <filesystem>

#include "benchmarks/suite/bench_runner.hpp"
#include "benchmarks/suite/dan_test_set.hpp"
#include "benchmarks/suite/published.hpp"
#include "benchmarks/suite/shift_families.hpp"
#include "env/error.hpp"
#include "env/generators.hpp"
#include "env/loaders.hpp"
#include "learners/agent_allocator.hpp"

namespace mrta::bench {

namespace {

const std::vector<std::string> baselines = {"random", "kmeans", "spectral", "mincut", "single-link"};

// One cell of a suite and everything measured or quoted in it.
struct CellPlan {
  Cell cell;
  std::vector<Method> methods;
  int repetitions = 0;
  bool search_reference = true;       // a `search` row first; the others' gaps are to it
  bool single_thread = false;         // timing rows: one allocate-and-plan at a time
  std::string reference_name;
  std::optional<double> reference_cost;
  std::string reference_row;          // when set: this measured row's mean is the reference_cost
  std::vector<Published> published;   // quoted rows after the measured ones
  std::optional<double> published_seconds;  // Table II: the paper's time for this cell
};

Instance tsplib_instance(const SuiteDef& def, const std::string& name) {
  const auto path = def.tsplib / (name + ".tsp");
  if (!std::filesystem::exists(path))
    throw Error("bench: TSPLIB file " + path.string() + " not found (pass --tsplib DIR or set MRTA_DATA)");
  return load_instance(path);
}

Cell fixed_cell(const std::string& suite, const Instance& instance, ProblemDef problem, Metric metric) {
  Cell cell;
  cell.suite = suite;
  cell.name = instance.name;
  cell.waypoints = instance.size();
  cell.instance = [instance](int) { return instance; };
  cell.problem = problem;
  cell.metric = metric;
  return cell;
}

Cell uniform_cell(const std::string& suite, int waypoints, ProblemDef problem) {
  Cell cell;
  cell.suite = suite;
  cell.name = fmt::format("uniform N={}", waypoints);
  cell.waypoints = waypoints;
  cell.instance = [waypoints](int r) { return uniform_instance(waypoints, static_cast<std::uint64_t>(r)); };
  cell.fixed = false;
  cell.problem = problem;
  return cell;
}

// Repetition r of a DAN cell is the test set's instance r.
Cell dan_cell(int waypoints, ProblemDef problem) {
  Cell cell;
  cell.suite = "dan";
  cell.name = fmt::format("DAN n={}", waypoints);
  cell.waypoints = waypoints;
  cell.instance = [waypoints](int r) { return dan_instance(waypoints, r); };
  cell.fixed = false;
  cell.problem = problem;
  return cell;
}

ProblemDef problem_of(int robots, Objective objective, bool shared_depot) {
  ProblemDef problem;
  problem.robots = robots;
  problem.objective = objective;
  if (shared_depot) {
    problem.depot = DepotKind::shared;
    problem.depot_index = 0;  // TSPLIB node 1; DAN's depot
  }
  return problem;
}

// An agent to measure in a cell: its spec, the label of its rows, and whether
// it runs outside its training record (bench --force).
struct AgentPick {
  std::string spec, label;
  bool force = false;
};

std::string agent_label(const std::string& spec) { return std::filesystem::path(spec).stem().string(); }

// `spec` if its training fits the cell; with --force also a misfit that can
// still be asked for the cell's K, labelled as such; else nothing.
void pick_agent(const SuiteDef& def, const std::string& spec, const ProblemDef& problem, int waypoints,
                std::vector<AgentPick>& picks) {
  const auto agent = resolve_agent(spec, default_models_dir());
  if (fits_problem(*agent, problem, waypoints))
    picks.push_back({spec, agent_label(spec), false});
  else if (def.force && (agent->any_robots() || agent->dims().robots == problem.robots))
    picks.push_back({spec, agent_label(spec) + " [outside training]", true});
}

// The agents for a cell: the shipped moe models trained at each of `trained_at`
// waypoints for its K and the shipped models for any K, where their training
// fits the cell (or, with --force, also where it does not), then the user's agents.
std::vector<AgentPick> agents_for(const SuiteDef& def, const ProblemDef& problem, int waypoints,
                                  const std::vector<int>& trained_at) {
  std::vector<AgentPick> picks;
  if (def.shipped) {
    for (int n : trained_at) {
      const std::string name = fmt::format("moe-n{}-k{}", n, problem.robots);
      if (std::filesystem::exists(default_models_dir() / (name + ".agent"))) pick_agent(def, name, problem, waypoints, picks);
    }
    for (const auto& model : shipped_models(default_models_dir()))
      if (!model.stem().string().starts_with("moe-")) pick_agent(def, model.stem().string(), problem, waypoints, picks);
  }
  for (const auto& spec : def.agents) pick_agent(def, spec, problem, waypoints, picks);
  return picks;
}

Method agent_method(const std::string& label, const AgentPick& pick, bool sample) {
  Method m = bench::agent_method(label, pick.spec, sample);
  m.force = pick.force;
  return m;
}

// Every baseline and agent, each alone and (with refine) followed by search.
std::vector<Method> methods_for(const SuiteDef& def, const std::vector<AgentPick>& agents, bool refine) {
  std::vector<Method> plain;
  for (const auto& name : baselines) plain.push_back(allocator_method(name, name));
  for (const auto& pick : agents) plain.push_back(agent_method(pick.label, pick, true));
  std::vector<Method> all;
  for (const Method& m : plain) {
    all.push_back(m);
    if (refine) {
      Method refined = m;
      refined.label += "+refine";
      refined.refine = def.refine;
      all.push_back(refined);
    }
  }
  return all;
}

int repetitions_or(const SuiteDef& def, int fallback) {
  if (def.quick) return 2;
  return def.repetitions > 0 ? def.repetitions : fallback;
}

std::vector<CellPlan> paper_plans(const SuiteDef& def) {
  std::vector<CellPlan> plans;
  const std::vector<std::string> instances = def.quick ? std::vector<std::string>{"kroA100"} : paper_instances;
  const std::vector<int> fleet = def.quick ? std::vector<int>{3} : std::vector<int>{3, 4, 5};
  for (int k : fleet)
    for (const auto& name : instances) {
      CellPlan plan;
      plan.cell = fixed_cell("paper", tsplib_instance(def, name), problem_of(k, Objective::sum, false), Metric::euclidean);
      plan.methods = methods_for(def, agents_for(def, plan.cell.problem, plan.cell.waypoints, {100}), true);
      plan.repetitions = repetitions_or(def, 65);
      plan.reference_name = "CPLEX";
      plan.reference_cost = paper_cplex(name, k);
      if (plan.reference_cost) plan.published.push_back({"CPLEX (paper)", *plan.reference_cost});
      if (auto v = paper_ours(name, k)) plan.published.push_back({"Ours (paper Table I)", *v});
      if (auto v = paper_moe_means(name, k)) plan.published.push_back({"MoE (paper Table III)", *v});
      plans.push_back(std::move(plan));
    }
  // Table II: one allocate-and-plan, timed alone.
  const std::vector<std::pair<int, int>> timing =
      def.quick ? std::vector<std::pair<int, int>>{{15, 3}} : std::vector<std::pair<int, int>>{{35, 5}, {15, 3}};
  for (auto [n, k] : timing) {
    CellPlan plan;
    plan.cell = uniform_cell("paper-timing", n, problem_of(k, Objective::sum, false));
    plan.methods = methods_for(def, agents_for(def, plan.cell.problem, n, {50}), false);
    plan.repetitions = repetitions_or(def, 65);
    plan.search_reference = false;
    plan.single_thread = true;
    plan.published_seconds = n == 35 ? 0.23 : 0.11;
    plans.push_back(std::move(plan));
  }
  return plans;
}

std::vector<CellPlan> generalisation_plans(const SuiteDef& def) {
  std::vector<CellPlan> plans;
  const std::vector<int> sizes = def.quick ? std::vector<int>{50, 100} : std::vector<int>{50, 100, 150, 300};
  for (int n : sizes) {
    CellPlan plan;
    plan.cell = uniform_cell("generalisation", n, problem_of(3, Objective::sum, false));
    plan.methods.push_back(allocator_method("kmeans", "kmeans"));
    for (const auto& pick : agents_for(def, plan.cell.problem, n, {50, 100}))
      plan.methods.push_back(agent_method(pick.label + " (greedy)", pick, false));
    plan.repetitions = repetitions_or(def, 20);
    plans.push_back(std::move(plan));
  }
  return plans;
}

std::vector<CellPlan> minmax_plans(const SuiteDef& def) {
  std::vector<CellPlan> plans;
  const std::vector<std::string> instances = def.quick ? std::vector<std::string>{"eil51"}
                                                       : std::vector<std::string>{"eil51", "berlin52"};
  const std::vector<int> fleet = def.quick ? std::vector<int>{3} : std::vector<int>{2, 3, 5, 7};
  for (const auto& name : instances)
    for (int k : fleet) {
      CellPlan plan;
      plan.cell = fixed_cell("minmax", tsplib_instance(def, name), problem_of(k, Objective::max, true), Metric::euclidean);
      plan.methods = methods_for(def, agents_for(def, plan.cell.problem, plan.cell.waypoints, {50}), true);
      plan.repetitions = repetitions_or(def, 65);
      plan.reference_name = "best known";
      plan.reference_cost = minmax_best_known(name, k);
      plan.published = minmax_published(name, k);
      plans.push_back(std::move(plan));
    }
  if (def.quick) return plans;
  for (int k : {3, 4, 5})
    for (const auto& name : paper_instances) {
      CellPlan plan;
      plan.cell = fixed_cell("minmax-free", tsplib_instance(def, name), problem_of(k, Objective::max, false),
                             Metric::euclidean);
      plan.methods = methods_for(def, agents_for(def, plan.cell.problem, plan.cell.waypoints, {100}), true);
      plan.repetitions = repetitions_or(def, 65);
      plans.push_back(std::move(plan));
    }
  return plans;
}

std::vector<CellPlan> classic_plans(const SuiteDef& def) {
  std::vector<CellPlan> plans;
  const std::vector<std::string> instances = def.quick ? std::vector<std::string>{"kroA100"} : paper_instances;
  const std::vector<int> fleet = def.quick ? std::vector<int>{3} : std::vector<int>{3, 5};
  for (int k : fleet)
    for (const auto& name : instances) {
      CellPlan plan;
      plan.cell = fixed_cell("classic", tsplib_instance(def, name), problem_of(k, Objective::sum, true), Metric::tsplib);
      plan.methods = methods_for(def, agents_for(def, plan.cell.problem, plan.cell.waypoints, {100}), true);
      plan.repetitions = repetitions_or(def, 65);
      plan.reference_name = "LKH-3";
      plan.reference_cost = classic_lkh3(name, k);
      if (plan.reference_cost) plan.published.push_back({"LKH-3 (published)", *plan.reference_cost});
      plans.push_back(std::move(plan));
    }
  return plans;
}

// DAN's Table 1: n (counting the depot) x m robots.
const std::vector<std::pair<int, int>> dan_cells = {{50, 5}, {50, 10}, {100, 5}, {100, 10}, {200, 10}, {200, 20}};
constexpr int dan_samples = 64;  // DAN's "s.64": the best of 64 sampled solutions

// Each agent fitting the cell (a min-max depot model) greedy, best of 64, best
// of 8 samples in each of the unit square's 8 symmetric views (POMO's
// augmentation: the same 64 plans), and greedy +refine.
void add_min_max_agent_rows(const SuiteDef& def, CellPlan& plan) {
  for (const auto& pick : agents_for(def, plan.cell.problem, plan.cell.waypoints, {})) {
    const std::string& label = pick.label;
    plan.methods.push_back(agent_method(label + " (greedy)", pick, false));
    Method best = agent_method(fmt::format("{} (best of {})", label, dan_samples), pick, false);
    best.samples = dan_samples;
    plan.methods.push_back(best);
    Method views = agent_method(fmt::format("{} (8 views x {})", label, dan_samples / 8), pick, false);
    views.samples = dan_samples / 8;
    views.augment = 8;
    plan.methods.push_back(views);
    Method refined = agent_method(label + " (greedy)+refine", pick, false);
    refined.refine = def.refine;
    plan.methods.push_back(refined);
  }
}

// Per cell every baseline alone and +refine, then each fitting agent greedy,
// best of 64, best of 8 samples in each of 8 views, and greedy +refine; the reference is the best published learned
// result (DAN s.64 or Hu et al. 2020), the bar the issue sets for a model.
std::vector<CellPlan> dan_plans(const SuiteDef& def) {
  if (def.repetitions != 0)
    throw Error("bench dan: each test instance is solved once, seeded with its index; choose how many with "
                "--instances, not --repetitions");
  if (def.instances < 0 || def.instances > dan_test_size)
    throw Error(fmt::format("bench dan: --instances must be 1..{} (DAN's test set), got {}", dan_test_size,
                            def.instances));
  for (const auto& cell : def.cells)
    if (std::find(dan_cells.begin(), dan_cells.end(), cell) == dan_cells.end()) {
      std::string known;
      for (auto [n, m] : dan_cells) known += fmt::format("{}{}x{}", known.empty() ? "" : ", ", n, m);
      throw Error(fmt::format("bench dan: --cells {}x{} is not a cell of DAN's Table 1 ({})", cell.first, cell.second,
                              known));
    }
  const int instances = def.quick ? 2 : def.instances > 0 ? def.instances : dan_test_size;
  std::vector<CellPlan> plans;
  for (auto [n, m] : dan_cells) {
    if (!def.cells.empty() && std::find(def.cells.begin(), def.cells.end(), std::pair{n, m}) == def.cells.end())
      continue;
    CellPlan plan;
    plan.cell = dan_cell(n, problem_of(m, Objective::max, true));
    plan.methods = methods_for(def, {}, true);
    add_min_max_agent_rows(def, plan);
    plan.repetitions = instances;
    plan.published = dan_published(n, m);
    for (const Published& quoted : plan.published)
      if (quoted.method == "DAN s.64" || quoted.method == "Hu et al. 2020")
        if (!plan.reference_cost || quoted.cost < *plan.reference_cost) plan.reference_cost = quoted.cost;
    plan.reference_name = "best published learned";
    plans.push_back(std::move(plan));
  }
  return plans;
}

// N of every shift cell, counting the depot: inside the shipped min-max model's 20..200.
constexpr int shift_waypoints = 100;

// Repetition r of a shift cell is instance r of its family.
Cell shift_cell(const std::string& family, ProblemDef problem) {
  Cell cell;
  cell.suite = "shift";
  cell.name = fmt::format("{} N={}", family, shift_waypoints);
  cell.waypoints = shift_waypoints;
  cell.instance = [family](int r) { return shift_instance(family, shift_waypoints, static_cast<std::uint64_t>(r)); };
  cell.fixed = false;
  cell.problem = problem;
  return cell;
}

// Every family x K = 2, 5, 10, min-max from the depot: kmeans alone and
// +refine, then the min-max models' rows; the reference is kmeans' mean, the
// bar a learned agent must clear on whatever instances a user brings.
std::vector<CellPlan> shift_plans(const SuiteDef& def) {
  const std::vector<std::string> families =
      def.quick ? std::vector<std::string>{"uniform", "ring"} : shift_family_names();
  const std::vector<int> fleet = def.quick ? std::vector<int>{5} : std::vector<int>{2, 5, 10};
  std::vector<CellPlan> plans;
  for (const auto& family : families)
    for (int k : fleet) {
      CellPlan plan;
      plan.cell = shift_cell(family, problem_of(k, Objective::max, true));
      Method kmeans = allocator_method("kmeans", "kmeans");
      Method refined = allocator_method("kmeans+refine", "kmeans");
      refined.refine = def.refine;
      plan.methods = {kmeans, refined};
      add_min_max_agent_rows(def, plan);
      plan.repetitions = repetitions_or(def, 20);
      plan.reference_name = "kmeans";
      plan.reference_row = "kmeans";
      plans.push_back(std::move(plan));
    }
  return plans;
}

std::vector<CellPlan> plans_of(const std::string& name, const SuiteDef& def) {
  if (name != "dan" && def.instances != 0)
    throw Error("bench " + name + ": --instances is for the dan suite; the others repeat with --repetitions");
  if (name != "dan" && !def.cells.empty()) throw Error("bench " + name + ": --cells is for the dan suite");
  if (name == "dan") return dan_plans(def);
  if (name == "paper") return paper_plans(def);
  if (name == "generalisation") return generalisation_plans(def);
  if (name == "minmax") return minmax_plans(def);
  if (name == "classic") return classic_plans(def);
  if (name == "shift") return shift_plans(def);
  std::string known;
  for (const auto& s : suite_names) known += (known.empty() ? "" : ", ") + s;
  throw Error("bench: unknown suite '" + name + "' (known: " + known + ")");
}

}  // namespace

std::string default_refine(const std::string& suite) { return suite == "dan" || suite == "shift" ? "50ms" : "20"; }

std::string suite_notes(const std::string& suite) {
  if (suite == "shift")
    return "Instance families a fleet's user brings (benchmarks/suite/shift_families.hpp): uniform and clustered "
           "are drawn as the shipped min-max model was trained, the others are shapes it never saw. N = 100 counts the "
           "depot, waypoint 0; min-max (makespan), closed tours, real distances in the unit square. Repetition r "
           "is the family's instance r, seeded with r. `search` runs once per instance; \"vs search\" is the gap "
           "to its mean. Reference: kmeans' mean in the same cell.";
  if (suite != "dan") return "";
  return "DAN's test set, reproduced bit for bit (NumPy's legacy seeding, float32 coordinates): each row is "
         "the mean over the first `repetitions` of its 500 instances, each solved once with its index as the seed. "
         "Min-max (makespan) from the shared depot, waypoint 0, closed tours, real distances in the unit square. "
         "`search` runs once per instance; \"vs search\" is the gap to its mean. `exact-mtsp` is left out: it "
         "solves at most 16 waypoints. Reference: the best published learned result of the cell (DAN s.64 or "
         "Hu et al. 2020), quoted with the other italic rows from DAN Table 1 (Cao et al., DARS 2022).";
}

std::vector<BenchRow> run_suite(const std::string& name, const SuiteDef& def, bool quiet, distributed::Communicator& job) {
  const auto plans = plans_of(name, def);
  int total = 0, done = 0;
  for (const auto& plan : plans) total += static_cast<int>(plan.methods.size()) + plan.search_reference;
  Progress progress("bench " + name, total, stderr, quiet);
  WorkerPool pool(def.threads), alone(1);
  std::vector<BenchRow> rows;
  for (const CellPlan& plan : plans) {
    WorkerPool& workers = plan.single_thread ? alone : pool;
    auto advance = [&](const std::string& method) {
      progress.update(++done, plan.cell.name + " K=" + std::to_string(plan.cell.problem.robots) + " " + method);
    };
    std::optional<double> search_best;
    const std::size_t first = rows.size();
    if (plan.search_reference) {
      Method search = allocator_method("search", "search");
      search.search = def.search;
      // A fixed instance: the best of a few seeded runs. Generated instances:
      // one run per instance, and the others' gaps are to its mean.
      const bool fixed = plan.cell.fixed;
      BenchRow row = measure(plan.cell, search, fixed ? (def.quick ? 1 : def.search_runs) : plan.repetitions, workers, job);
      search_best = fixed ? row.best_cost : row.mean_cost;
      rows.push_back(row);
      advance("search");
    }
    for (const Method& method : plan.methods) {
      rows.push_back(measure(plan.cell, method, plan.repetitions, workers, job));
      advance(method.label);
    }
    for (const Published& quoted : plan.published) rows.push_back(published_row(plan.cell, quoted.method, quoted.cost));
    if (plan.published_seconds) {
      BenchRow paper = published_row(plan.cell, "Ours (paper Table II)", 0.0);
      paper.mean_seconds = *plan.published_seconds;
      rows.push_back(paper);
    }
    std::optional<double> reference_cost = plan.reference_cost;
    for (std::size_t i = first; i < rows.size(); ++i)
      if (!plan.reference_row.empty() && rows[i].method == plan.reference_row) reference_cost = rows[i].mean_cost;
    for (std::size_t i = first; i < rows.size(); ++i) {
      rows[i].search_best = search_best;
      rows[i].reference_name = plan.reference_name;
      rows[i].reference_cost = reference_cost;
    }
  }
  progress.finish(std::to_string(rows.size()) + " rows");
  return rows;
}

}  // namespace mrta::bench
