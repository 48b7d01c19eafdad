// `mrta plot curve --metrics RUN[/metrics.csv] --out FILE.svg [--title T]`
// `mrta plot bench --table FILE.csv --out FILE.svg [--view gap|cost] [--title T]`
// `mrta plot routes --plan PLAN.json --out FILE.svg [--instance FILE | --scenario FILE]
//   [--grid-resolution M] [--title T]`
#include <fmt/format.h>

#include <cmath>
#include <iostream>
#include <optional>
#include <nlohmann/json.hpp>

#include "cli/bench_table.hpp"
#include "cli/commands.hpp"
#include "cli/route_picture.hpp"
#include "env/atomic_file.hpp"
#include "env/error.hpp"
#include "env/json_file.hpp"
#include "env/loaders.hpp"
#include "env/rollout/rollout_def.hpp"
#include "env/rollout/scenario.hpp"
#include "env/text_parse.hpp"
#include "learners/metrics.hpp"
#include "learners/trainer.hpp"
#include "plots/bar_chart.hpp"
#include "plots/training_curve.hpp"

namespace mrta::cli {

namespace {
namespace fs = std::filesystem;
using nlohmann::json;

struct PlotArgs {
  std::string input;     // --metrics, --table or --plan
  std::string instance;  // plot routes --instance
  std::string scenario;  // plot routes --scenario
  std::optional<double> grid_resolution;  // plot routes --grid-resolution
  std::string view = "gap";               // plot bench --view
  std::string out;
  std::string title;
};

// ---------------------------------------------------------------- curve

void plot_curve(const PlotArgs& args) {
  fs::path metrics = args.input;
  if (fs::is_directory(metrics)) metrics /= "metrics.csv";
  const std::vector<MetricsRow> rows = read_metrics_csv(metrics);
  std::string title = args.title;
  if (title.empty()) {
    // The title `mrta train` gives its own curve.svg, when the run's config.json is beside the metrics.
    const fs::path run = metrics.has_parent_path() ? metrics.parent_path() : fs::path(".");
    try {
      title = curve_title(read_train_def(run / "config.json"));
    } catch (const Error&) {
      title = "training curve: " + fs::absolute(run).lexically_normal().filename().string();
    }
  }
  write_file_atomically(args.out, plots::training_curve_svg(training_curve(rows, title)));
  std::cout << fmt::format("{}: {} steps from {}\n", args.out, rows.size(), metrics.string());
}

// ---------------------------------------------------------------- bench

void plot_bench(const PlotArgs& args) {
  plots::BarChart chart = bench_chart(args.input, args.view == "gap" ? BenchView::gap : BenchView::cost);
  chart.title = args.title.empty() ? bench_chart_title(fs::path(args.input).stem().string(), chart) : args.title;
  std::size_t bars = 0;
  for (const auto& group : chart.groups) bars += group.bars.size();
  write_file_atomically(args.out, plots::bar_chart_svg(chart));
  std::cout << fmt::format("{}: {} groups, {} bars from {}\n", args.out, chart.groups.size(), bars, args.input);
}

// ---------------------------------------------------------------- routes

struct PlanFile {
  const std::string& source;
  const json& document;

  [[noreturn]] void fail(const std::string& problem) const { text::fail(source, 0, problem); }

  const json& need(const char* key) const {
    if (!document.contains(key)) fail(std::string("missing \"") + key + "\" (expected the output of `mrta solve --json`)");
    return document[key];
  }
  std::string string(const char* key) const {
    const json& v = need(key);
    if (!v.is_string()) fail(std::string("\"") + key + "\" must be a string");
    return v.get<std::string>();
  }
  long long integer(const char* key) const {
    const json& v = need(key);
    if (!v.is_number_integer()) fail(std::string("\"") + key + "\" must be a whole number");
    return v.get<long long>();
  }
  double number(const char* key) const {
    const json& v = need(key);
    if (!v.is_number()) fail(std::string("\"") + key + "\" must be a number");
    return v.get<double>();
  }
  Points points(const char* key) const {
    const json& v = need(key);
    if (!v.is_array()) fail(std::string("\"") + key + "\" must be an array of [x, y] pairs");
    Points points(static_cast<Eigen::Index>(v.size()), 2);
    for (std::size_t i = 0; i < v.size(); ++i) {
      const json& p = v[i];
      if (!p.is_array() || p.size() != 2 || !p[0].is_number() || !p[1].is_number())
        fail(fmt::format("{}[{}] is not an array of 2 numbers", key, i));
      points.row(static_cast<Eigen::Index>(i)) << p[0].get<double>(), p[1].get<double>();
    }
    return points;
  }
};

void plot_routes(const PlotArgs& args) {
  const std::string source = args.input;
  const json document = parse_json_file(args.input);
  if (!document.is_object()) text::fail(source, 0, "expected a JSON object (the output of `mrta solve --json`)");
  const PlanFile plan{source, document};

  ProblemDef problem;
  const long long robots = plan.integer("robots");
  if (robots < 1 || robots > 1'000'000) plan.fail(fmt::format("\"robots\" is {}, expected at least 1", robots));
  problem.robots = static_cast<int>(robots);
  // Read before the try: a missing key is its own error, and document["objective"] must exist below.
  const std::string objective = plan.string("objective");
  try {
    problem.objective = parse_objective(objective);
  } catch (const Error&) {
    plan.fail("\"objective\" is " + json_excerpt(document["objective"]) + " (known: sum, max)");
  }
  const std::string depot = plan.string("depot");
  long long depot_index = -1;
  if (depot == "starts") {
    problem.depot = DepotKind::starts;
  } else if (depot != "none") {
    if (text::parse_integer(depot, depot_index) != text::NumberStatus::ok || depot_index < 0)
      plan.fail("\"depot\" is " + json_excerpt(document["depot"]) + ", expected \"none\", \"starts\" or a waypoint index");
    problem.depot = DepotKind::shared;
  }
  if (!plan.need("open").is_boolean()) plan.fail("\"open\" must be true or false");
  problem.open = document["open"].get<bool>();
  const long long min_per_robot = plan.integer("min_per_robot");
  problem.min_per_robot = static_cast<int>(std::clamp<long long>(min_per_robot, -1, 1'000'000'000));

  // The instance: the plan's own coordinates, or --instance FILE of the same size.
  Instance instance;
  if (!args.instance.empty()) {
    instance = load_instance(args.instance);
    const long long expected = document.contains("coordinates") ? static_cast<long long>(plan.points("coordinates").rows())
                               : document.contains("waypoints") ? plan.integer("waypoints")
                                                                : -1;
    if (expected >= 0 && expected != instance.size())
      plan.fail(fmt::format("the plan has {} waypoints but {} has {}", expected, args.instance, instance.size()));
  } else {
    if (!document.contains("coordinates"))
      plan.fail("missing \"coordinates\" (a plan from an older `mrta solve`? pass --instance FILE)");
    instance.name = plan.string("instance");
    instance.waypoints = plan.points("coordinates");
  }
  if (problem.depot == DepotKind::starts && instance.starts.rows() == 0) instance.starts = plan.points("starts");
  validate(instance, source);
  const int n = instance.size();
  if (problem.depot == DepotKind::shared) {
    if (depot_index >= n) plan.fail(fmt::format("depot index {} is outside 0..{}", depot_index, n - 1));
    problem.depot_index = static_cast<int>(depot_index);
  }
  validate(problem, n, static_cast<int>(instance.starts.rows()), source);

  // The routes: every allocatable waypoint exactly once, the shared depot on none.
  Plan result;
  const json& routes = plan.need("routes");
  if (!routes.is_array() || routes.size() != static_cast<std::size_t>(problem.robots))
    plan.fail(fmt::format("\"routes\" must be a list of {} routes, one per robot", problem.robots));
  std::vector<int> robot_of(n, -1);
  for (std::size_t k = 0; k < routes.size(); ++k) {
    if (!routes[k].is_array()) plan.fail(fmt::format("routes[{}] must be a list of waypoint indices", k));
    std::vector<int> route;
    for (std::size_t j = 0; j < routes[k].size(); ++j) {
      const json& v = routes[k][j];
      if (!v.is_number_integer()) plan.fail(fmt::format("routes[{}][{}] is not a whole number", k, j));
      const long long node = v.get<long long>();
      if (node < 0 || node >= n)
        plan.fail(fmt::format("routes[{}][{}] = {} is outside the waypoints 0..{}", k, j, node, n - 1));
      if (problem.depot == DepotKind::shared && node == problem.depot_index)
        plan.fail(fmt::format("routes[{}] visits the depot {} as a waypoint", k, node));
      if (robot_of[node] >= 0)
        plan.fail(fmt::format("waypoint {} is on route {} and again on route {}", node, robot_of[node], k));
      robot_of[node] = static_cast<int>(k);
      route.push_back(static_cast<int>(node));
    }
    result.routes.push_back(std::move(route));
  }
  for (int node = 0; node < n; ++node)
    if (robot_of[node] < 0 && !(problem.depot == DepotKind::shared && node == problem.depot_index))
      plan.fail(fmt::format("waypoint {} is on no route", node));
  const json& lengths = plan.need("route_lengths");
  if (!lengths.is_array() || lengths.size() != routes.size())
    plan.fail(fmt::format("\"route_lengths\" must be a list of {} numbers, one per route", routes.size()));
  for (std::size_t k = 0; k < lengths.size(); ++k) {
    if (!lengths[k].is_number()) plan.fail(fmt::format("route_lengths[{}] is not a number", k));
    result.route_lengths.push_back(lengths[k].get<double>());
  }
  result.cost = plan.number("cost");
  for (const auto& route : result.routes)
    result.degenerate |= static_cast<int>(route.size()) < problem.min_per_robot;

  std::string title = args.title;
  if (title.empty()) {
    const std::string name = plan.string("instance");
    std::string method;
    if (document.contains("allocator") && document["allocator"].is_string()) {
      method = document["allocator"].get<std::string>();
      if (document.contains("refine") && document["refine"].is_string()) method += " + refine";
      if (document.contains("planner") && document["planner"].is_string())
        method += " + " + document["planner"].get<std::string>();
      method += ", ";
    }
    title = fmt::format("{}: {}K={}, {} {:.2f}", name, method, problem.robots, to_string(problem.objective),
                        result.cost);
  }
  // A plan of a rollout scenario is drawn on its map; with grid distances, along the grid paths.
  std::optional<rollout::Scenario> scenario;
  std::string scenario_file = args.scenario;
  if (scenario_file.empty() && document.contains("scenario") && document["scenario"].is_string()) {
    scenario_file = document["scenario"].get<std::string>();
    if (!fs::exists(scenario_file))
      plan.fail("its \"scenario\" " + scenario_file + " is not there from here (pass --scenario FILE)");
  }
  ScenarioMap map;
  if (!scenario_file.empty()) {
    scenario = rollout::load_scenario(scenario_file);
    bool same = static_cast<int>(scenario->waypoints.size()) == n;
    for (int i = 0; same && i < n; ++i)
      same = std::hypot(instance.waypoints(i, 0) - scenario->waypoints[static_cast<std::size_t>(i)].x,
                        instance.waypoints(i, 1) - scenario->waypoints[static_cast<std::size_t>(i)].y) <= 1e-6;
    if (!same) plan.fail("its waypoints are not those of scenario " + scenario_file + ": a plan of another map?");
    map.scenario = &*scenario;
    if (document.contains("distance") && document["distance"] == "grid") {
      map.grid_resolution = rollout::RolloutDef{}.grid.resolution;
      if (document.contains("grid_resolution") && document["grid_resolution"].is_number())
        map.grid_resolution = document["grid_resolution"].get<double>();
      if (args.grid_resolution) map.grid_resolution = args.grid_resolution;
      if (!(*map.grid_resolution > 0) || !std::isfinite(*map.grid_resolution))
        plan.fail("\"grid_resolution\" must be a positive number of metres");
    }
  }
  write_file_atomically(args.out, route_picture(instance, problem, result, title, map));
  std::cout << fmt::format("{}: {} routes over {} waypoints from {}\n", args.out, result.routes.size(), n, source);
}
}  // namespace

void add_plot(CLI::App& app) {
  auto* plot = app.add_subcommand("plot", "Draw SVG pictures: a training curve, a bench table, a plan's routes");
  plot->require_subcommand(1);

  auto curve_args = std::make_shared<PlotArgs>();
  auto* curve = plot->add_subcommand("curve", "Training curve (training, validation and kmeans cost per step) of a run");
  curve->add_option("--metrics", curve_args->input, "A run's metrics.csv, or the run folder holding it")->required();
  curve->add_option("--out", curve_args->out, "SVG file to write")->required();
  curve->add_option("--title", curve_args->title, "Title (default: the run's agent, N, K and objective)");
  curve->callback([curve_args] { plot_curve(*curve_args); });

  auto bench_args = std::make_shared<PlotArgs>();
  auto* bench = plot->add_subcommand(
      "bench", "Grouped bar chart of a `mrta bench` table: each method's cost (as % above search) per instance and K");
  bench->add_option("--table", bench_args->input, "The bench table (CSV)")->required();
  bench->add_option("--out", bench_args->out, "SVG file to write")->required();
  bench->add_option("--view", bench_args->view,
                    "gap: % above the search reference in each group; cost: the mean cost itself")
      ->check(CLI::IsMember({"gap", "cost"}))
      ->capture_default_str();
  bench->add_option("--title", bench_args->title, "Title (default: the table's file name)");
  bench->callback([bench_args] { plot_bench(*bench_args); });

  auto routes_args = std::make_shared<PlotArgs>();
  auto* routes = plot->add_subcommand("routes", "Route map of a plan printed by `mrta solve --json`");
  routes->add_option("--plan", routes_args->input, "The plan (JSON from `mrta solve --json`)")->required();
  routes->add_option("--out", routes_args->out, "SVG file to write")->required();
  routes->add_option("--instance", routes_args->instance,
                     "Take the waypoints from this instance file instead of the plan's \"coordinates\"");
  auto* scenario = routes->add_option("--scenario", routes_args->scenario,
                                      "Draw on this rollout scenario's map (default: the plan's \"scenario\", if any)");
  scenario->excludes(routes->get_option("--instance"));
  routes->add_option("--grid-resolution", routes_args->grid_resolution,
                     "Grid cell side for the driven paths of a --distance grid plan, m (default: the plan's)")
      ->check(CLI::PositiveNumber);
  routes->add_option("--title", routes_args->title, "Title (default: instance, method, K and cost)");
  routes->callback([routes_args] { plot_routes(*routes_args); });
}

}  // namespace mrta::cli
