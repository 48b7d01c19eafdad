// mrta.solve and mrta.score: one instance, in its own units.
//
//   solve(instance, **options) -> dict with the keys and values of `mrta solve --json`
//     (cli/solve_request.hpp runs both); instance: a path, an mrta.Instance, an (N, 2)
//     array, or None with random=N. Runs with the GIL released; an agent's warnings
//     (a problem unlike its training) become Python warnings.
//   score(instance, labels (N,) or (S, N), robots, ...) -> dict: cost, route_lengths (K per row),
//     route_sizes, degenerate, routes on request; each allocation planned as solve plans
//     an allocator's labels (the same planner seed), so score(solve's labels) = solve's cost
//     for allocators that do not plan their own tours and without refine.
#include <pybind11/numpy.h>
#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include <optional>

#include "cli/solve_request.hpp"
#include "env/distance.hpp"
#include "env/error.hpp"
#include "env/loaders.hpp"
#include "env/routing.hpp"
#include "python/arrays.hpp"
#include "python/bindings.hpp"

namespace mrta::python {

namespace {

py::object to_python(const nlohmann::json& j) {
  switch (j.type()) {
    case nlohmann::json::value_t::null: return py::none();
    case nlohmann::json::value_t::boolean: return py::bool_(j.get<bool>());
    case nlohmann::json::value_t::number_integer: return py::int_(j.get<std::int64_t>());
    case nlohmann::json::value_t::number_unsigned: return py::int_(j.get<std::uint64_t>());
    case nlohmann::json::value_t::number_float: return py::float_(j.get<double>());
    case nlohmann::json::value_t::string: return py::str(j.get<std::string>());
    case nlohmann::json::value_t::array: {
      py::list list;
      for (const auto& item : j) list.append(to_python(item));
      return list;
    }
    case nlohmann::json::value_t::object: {
      py::dict dict;
      for (const auto& [key, value] : j.items()) dict[py::str(key)] = to_python(value);
      return dict;
    }
    default: throw Error("solve: a JSON value of an unexpected type");
  }
}

bool is_path(py::handle object) {
  return py::isinstance<py::str>(object) || py::hasattr(object, "__fspath__");
}
std::string path_of(py::handle object) { return py::module_::import("os").attr("fspath")(object).cast<std::string>(); }

// A path, an mrta.Instance or an (N, 2) array, as an Instance (a path is loaded).
Instance instance_of(py::handle object) {
  if (is_path(object)) return load_instance(path_of(object));
  if (py::isinstance<Instance>(object)) return object.cast<Instance>();
  Instance instance;
  instance.name = "array";
  instance.waypoints = points_from(object, "instance");
  return instance;
}

py::object solve_py(py::object instance, py::object starts, int random, int clusters, std::uint64_t seed,
                  std::optional<int> robots, std::string allocator, py::object agent, int samples, int augment, bool force,
                  std::string planner, std::string objective, int min_per_robot, std::optional<int> depot, bool open,
                  std::string distance, int ils_iterations, double ils_seconds, py::object refine,
                  std::optional<std::string> search_budget, py::object scenario, bool from_starts, double grid_resolution) {
  cli::SolveRequest r;
  if (is_path(instance))
    r.instance_file = path_of(instance);
  else if (!instance.is_none())
    r.given = instance_of(instance);
  if (random < 0) throw py::value_error("random must be >= 1 waypoints, got " + std::to_string(random));
  if (samples < 0) throw py::value_error("samples must be >= 0, got " + std::to_string(samples));
  if (augment != 1 && augment != 8) throw py::value_error("augment must be 1 or 8, got " + std::to_string(augment));
  if (depot && *depot < 0) throw py::value_error("depot must be a waypoint index >= 0, got " + std::to_string(*depot));
  if (robots && *robots < 1) throw py::value_error("robots must be >= 1, got " + std::to_string(*robots));
  r.random = random;
  r.clusters = clusters;
  r.seed = seed;
  r.robots = robots;
  r.allocator = std::move(allocator);
  if (!agent.is_none()) {
    r.agent = path_of(agent);
    if (r.allocator != "kmeans") throw py::value_error("give allocator or agent, not both");
  }
  if (!starts.is_none()) {
    if (is_path(starts))
      r.starts_file = path_of(starts);
    else
      r.starts = points_from(starts, "starts");
  }
  r.samples = samples;
  r.augment = augment;
  r.force = force;
  r.planner = std::move(planner);
  r.objective = std::move(objective);
  r.min_per_robot = min_per_robot;
  r.depot = depot.value_or(-1);
  r.open = open;
  r.distance = std::move(distance);
  r.ils_iterations = ils_iterations;
  r.ils_seconds = ils_seconds;
  if (!refine.is_none()) r.refine = py::str(refine).cast<std::string>();
  r.search_budget = search_budget.value_or("");
  if (!scenario.is_none()) r.scenario_file = path_of(scenario);
  r.from_starts = from_starts;
  r.grid_resolution = grid_resolution;

  std::optional<cli::SolveOutcome> outcome;
  {
    py::gil_scoped_release release;
    outcome = cli::run_solve(r);
  }
  const auto warn = py::module_::import("warnings").attr("warn");
  for (const auto& warning : outcome->warnings) warn(r.agent + " was " + warning);
  return to_python(cli::plan_json(*outcome, r));
}

py::object score_py(py::object instance_object, py::handle labels_object, int robots, std::string objective,
                  int min_per_robot, std::optional<int> depot, bool open, std::string planner, std::string distance,
                  std::uint64_t seed, bool routes) {
  const Instance instance = instance_of(instance_object);
  const int n = instance.size();
  ProblemDef problem;
  if (robots < 1) throw py::value_error("robots must be >= 1, got " + std::to_string(robots));
  problem.robots = robots;
  problem.objective = parse_objective(objective);
  problem.min_per_robot = min_per_robot;
  problem.open = open;
  if (depot) {
    if (instance.starts.rows() > 0) throw py::value_error("depot cannot be combined with the instance's starts");
    problem.depot = DepotKind::shared;
    problem.depot_index = *depot;
  } else if (instance.starts.rows() > 0) {
    problem.depot = DepotKind::starts;
  }
  validate(instance, instance.name);
  validate(problem, n, static_cast<int>(instance.starts.rows()), instance.name);

  const py::array array = py::array::ensure(labels_object);
  const bool single = array && array.ndim() == 1;
  const py::object rows = single ? py::object(array.attr("reshape")(1, -1)) : py::reinterpret_borrow<py::object>(labels_object);
  const Labels labels = labels_from(rows, "labels", "(S, N)", -1, n, robots, depot.value_or(-1));
  const int count = static_cast<int>(labels.rows());

  std::vector<Plan> plans(count);
  {
    py::gil_scoped_release release;
    const DistanceMatrix dist = plan_distances(instance, problem, parse_metric(distance));
    Router router(make_planner(planner));
    for (int s = 0; s < count; ++s) {
      const std::span<const int> row(labels.row(s).data(), n);
      router.route(dist, row, problem, seed, plans[s]);
    }
  }
  py::array_t<double> cost(count), lengths({count, robots});
  py::array_t<std::int64_t> sizes({count, robots});
  py::array_t<bool> degenerate(count);
  for (int s = 0; s < count; ++s) {
    cost.mutable_at(s) = plans[s].cost;
    degenerate.mutable_at(s) = plans[s].degenerate;
    for (int k = 0; k < robots; ++k) {
      lengths.mutable_at(s, k) = plans[s].route_lengths[k];
      sizes.mutable_at(s, k) = static_cast<std::int64_t>(plans[s].routes[k].size());
    }
  }
  py::dict out;
  auto first = [&](const py::array& a) { return single ? py::object(a[py::int_(0)]) : py::object(a); };
  out["cost"] = first(cost);
  out["route_lengths"] = first(lengths);
  out["route_sizes"] = first(sizes);
  out["degenerate"] = first(degenerate);
  if (routes) {
    py::list all;
    for (const auto& plan : plans) all.append(py::cast(plan.routes));
    out["routes"] = single ? py::object(all[0]) : py::object(all);
  }
  return out;
}

}  // namespace

void bind_solve(py::module_& m) {
  const cli::SolveRequest d;
  m.def("solve", &solve_py, py::arg("instance") = py::none(), py::kw_only(), py::arg("starts") = py::none(),
        py::arg("random") = 0, py::arg("clustered") = 0, py::arg("seed") = 0, py::arg("robots") = py::none(),
        py::arg("allocator") = d.allocator, py::arg("agent") = py::none(), py::arg("samples") = 0,
        py::arg("augment") = 1, py::arg("force") = false, py::arg("planner") = d.planner,
        py::arg("objective") = d.objective, py::arg("min_per_robot") = d.min_per_robot, py::arg("depot") = py::none(),
        py::arg("open") = false, py::arg("distance") = d.distance, py::arg("ils_iterations") = d.ils_iterations,
        py::arg("ils_seconds") = d.ils_seconds, py::arg("refine") = py::none(), py::arg("search_budget") = py::none(),
        py::arg("scenario") = py::none(), py::arg("from_starts") = false, py::arg("grid_resolution") = d.grid_resolution,
        "mrta solve: the plan as the dict of `mrta solve --json` (docs/python.md)");
  m.def("score", &score_py, py::arg("instance"), py::arg("labels"), py::kw_only(), py::arg("robots"),
        py::arg("objective") = d.objective, py::arg("min_per_robot") = d.min_per_robot, py::arg("depot") = py::none(),
        py::arg("open") = false, py::arg("planner") = d.planner, py::arg("distance") = d.distance, py::arg("seed") = 0,
        py::arg("routes") = false, "Plan and score given allocations (labels (N,) or (S, N)) of one instance");
}

}  // namespace mrta::python
