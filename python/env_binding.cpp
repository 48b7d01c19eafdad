// EnvCore: TaskAllocationEnv (env/task_allocation_env.hpp) with NumPy in and
// out, for mrta.VectorEnv (python/mrta/vector_env.py), which adds Gymnasium's
// shape (spaces, seeding, same-step autoreset) around it.
//
//   reset(seed) -> (obs float32 (M, N, F), robots float32 (M, K, G), scales float64 (M,))
//   step(actions int (M, N), probabilities float (M, N, K) | None, routes: bool, next_seed: int | None)
//     -> dict: cost float64 (M,) R0 in unit-square units, rc float64 (M,), degenerate bool (M,),
//        route_sizes int64 (M, K), routes (list per instance of K lists, on request); with
//        next_seed, also the next reset's obs, robots and scales.
//   time_steps(actions, repeats, seeds) -> seconds of each of `repeats` C++ steps (step i
//     followed by reset(seeds[i]) when seeds are given), timed in C++ with no Python in the
//     loop: the baseline of python/bench/bench_vector_env.py.
// step plans with the GIL released (and resets in the same release); a call
// while another thread is inside the same env raises mrta.Error. Every array
// returned is a fresh copy; the environment keeps no reference to it.
#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include <atomic>
#include <chrono>
#include <optional>

#include "env/error.hpp"
#include "env/task_allocation_env.hpp"
#include "python/arrays.hpp"
#include "python/bindings.hpp"

namespace mrta::python {

namespace {

struct EnvArgs {
  int num_envs, waypoints, robots;
  std::string objective;
  int min_per_robot;
  py::object depot;   // None, a waypoint index, or "starts"
  py::object starts;  // with depot="starts": (K, 2) unit-square docks, or "random"
  bool open;
  std::string planner, distribution, features;
  int kappa, threads;
};

EnvDef env_def(const EnvArgs& a) {
  EnvDef def;
  def.batch = a.num_envs;
  def.waypoints = a.waypoints;
  def.problem.robots = a.robots;
  def.problem.objective = parse_objective(a.objective);
  def.problem.min_per_robot = a.min_per_robot;
  def.problem.open = a.open;
  const bool starts_given = !a.starts.is_none();
  if (py::isinstance<py::str>(a.depot) && a.depot.cast<std::string>() == "starts") {
    def.problem.depot = DepotKind::starts;
    if (!starts_given) throw py::value_error("depot='starts' needs starts: a (K, 2) array of docks or 'random'");
    if (py::isinstance<py::str>(a.starts)) {
      if (a.starts.cast<std::string>() != "random")
        throw py::value_error("starts must be a (K, 2) array of docks or 'random', got '" + a.starts.cast<std::string>() + "'");
      def.random_starts = true;
    } else {
      def.starts = points_from(a.starts, "starts");
    }
  } else if (!a.depot.is_none()) {
    if (!py::isinstance<py::int_>(a.depot) || py::isinstance<py::bool_>(a.depot))
      throw py::value_error("depot must be None, a waypoint index or 'starts', got " + std::string(py::repr(a.depot)));
    def.problem.depot = DepotKind::shared;
    def.problem.depot_index = a.depot.cast<int>();
  }
  if (starts_given && def.problem.depot != DepotKind::starts)
    throw py::value_error("starts are docks: give them with depot='starts'");
  def.planner = a.planner;
  def.distribution = parse_distribution(a.distribution);
  def.features = parse_waypoint_layout(a.features);
  def.kappa = a.kappa;
  if (a.threads < 0) throw py::value_error("threads must be >= 0 (0: all cores), got " + std::to_string(a.threads));
  def.threads = a.threads;
  return def;
}

// One call into an env at a time: its calls release the GIL, so without this a
// second Python thread could enter the same env mid-step.
class OneCaller {
 public:
  explicit OneCaller(std::atomic<bool>& busy) : busy_(busy) {
    if (busy_.exchange(true)) throw Error("environment: in use by another thread (one env serves one thread at a time)");
  }
  ~OneCaller() { busy_ = false; }
  OneCaller(const OneCaller&) = delete;
  OneCaller& operator=(const OneCaller&) = delete;

 private:
  std::atomic<bool>& busy_;
};

class EnvCore {
 public:
  explicit EnvCore(const EnvArgs& args) : env_(env_def(args)) {}

  py::tuple reset(std::uint64_t seed) {
    const OneCaller one(busy_);
    {
      py::gil_scoped_release release;
      env_.reset(seed);
    }
    return observation();
  }

  py::dict step(py::handle actions, py::handle probabilities, bool routes, std::optional<std::uint64_t> next_seed) {
    const OneCaller one(busy_);
    if (!has_reset_) throw Error("environment: step() called before reset()");
    const int m = env_.batch(), n = env_.waypoints(), k = env_.robots();
    const int ignored = env_.problem().depot == DepotKind::shared ? env_.problem().depot_index : -1;
    const Labels labels = labels_from(actions, "actions", "(M, N)", m, n, k, ignored);
    std::optional<Batch> probs;
    if (!probabilities.is_none()) probs = batch_from(probabilities, "probabilities", m, n, k);
    const StepResult* result = nullptr;
    {
      py::gil_scoped_release release;
      result = &env_.step(labels, probs ? &*probs : nullptr);
      if (next_seed) env_.reset(*next_seed);  // leaves the step's result as it is
    }
    const StepResult& r = *result;
    py::array_t<double> cost(m), rc(m);
    py::array_t<bool> degenerate(m);
    py::array_t<std::int64_t> sizes({m, k});
    auto s = sizes.mutable_unchecked<2>();
    for (int i = 0; i < m; ++i) {
      cost.mutable_at(i) = r.r0(i);
      rc.mutable_at(i) = r.rc(i);
      degenerate.mutable_at(i) = r.degenerate(i);
      for (int j = 0; j < k; ++j) s(i, j) = static_cast<std::int64_t>(r.plans[i].routes[j].size());
    }
    py::dict out;
    out["cost"] = cost;
    out["rc"] = rc;
    out["degenerate"] = degenerate;
    out["route_sizes"] = sizes;
    if (routes) {
      py::list all;
      for (int i = 0; i < m; ++i) all.append(py::cast(r.plans[i].routes));
      out["routes"] = all;
    }
    if (next_seed) {
      const py::tuple next = observation();
      out["obs"] = next[0];
      out["robots"] = next[1];
      out["scales"] = next[2];
    }
    return out;
  }

  std::vector<double> time_steps(py::handle actions, int repeats, std::optional<std::vector<std::uint64_t>> seeds) {
    const OneCaller one(busy_);
    if (!has_reset_) throw Error("environment: step() called before reset()");
    if (seeds && static_cast<int>(seeds->size()) != repeats)
      throw py::value_error("seeds must hold one seed per repeat (" + std::to_string(repeats) + "), got " +
                            std::to_string(seeds->size()));
    const Labels labels = labels_from(actions, "actions", "(M, N)", env_.batch(), env_.waypoints(), env_.robots(),
                                      env_.problem().depot == DepotKind::shared ? env_.problem().depot_index : -1);
    std::vector<double> seconds;
    py::gil_scoped_release release;
    for (int i = 0; i < repeats; ++i) {
      const auto start = std::chrono::steady_clock::now();
      env_.step(labels);
      if (seeds) env_.reset((*seeds)[static_cast<std::size_t>(i)]);
      seconds.push_back(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
    }
    return seconds;
  }

  const TaskAllocationEnv& env() const { return env_; }

 private:
  py::tuple observation() {
    has_reset_ = true;
    const Observation& o = env_.observation();
    const py::ssize_t m = o.features.m;
    return py::make_tuple(float32_array(o.features.data.data(), {m, o.features.n, o.features.c}),
                          float32_array(o.robots.data.data(), {m, o.robots.n, o.robots.c}),
                          float64_array(o.info.scales.data(), {m}));
  }

  TaskAllocationEnv env_;
  bool has_reset_ = false;
  std::atomic<bool> busy_ = false;
};

std::vector<std::string> names(std::span<const std::string_view> views) { return {views.begin(), views.end()}; }

}  // namespace

void bind_env(py::module_& m) {
  py::class_<EnvCore>(m, "EnvCore", "TaskAllocationEnv with NumPy arrays; use mrta.VectorEnv")
      .def(py::init([](int num_envs, int waypoints, int robots, std::string objective, int min_per_robot, py::object depot,
                       py::object starts, bool open, std::string planner, std::string distribution, std::string features,
                       int kappa, int threads) {
             return std::make_unique<EnvCore>(EnvArgs{num_envs, waypoints, robots, std::move(objective), min_per_robot,
                                                      std::move(depot), std::move(starts), open, std::move(planner),
                                                      std::move(distribution), std::move(features), kappa, threads});
           }),
           py::kw_only(), py::arg("num_envs"), py::arg("waypoints"), py::arg("robots"), py::arg("objective"),
           py::arg("min_per_robot"), py::arg("depot"), py::arg("starts"), py::arg("open"), py::arg("planner"),
           py::arg("distribution"), py::arg("features"), py::arg("kappa"), py::arg("threads"))
      .def("reset", &EnvCore::reset, py::arg("seed"))
      .def("step", &EnvCore::step, py::arg("actions"), py::arg("probabilities") = py::none(), py::arg("routes") = false,
           py::arg("next_seed") = py::none())
      .def("time_steps", &EnvCore::time_steps, py::arg("actions"), py::arg("repeats"), py::arg("seeds") = py::none())
      .def_property_readonly("num_envs", [](const EnvCore& e) { return e.env().batch(); })
      .def_property_readonly("waypoints", [](const EnvCore& e) { return e.env().waypoints(); })
      .def_property_readonly("robots", [](const EnvCore& e) { return e.env().robots(); })
      .def_property_readonly("depot_index", [](const EnvCore& e) { return e.env().problem().depot_index; })
      .def_property_readonly("feature_names", [](const EnvCore& e) { return names(feature_names(e.env().def().features)); })
      .def_property_readonly("robot_feature_names", [](const EnvCore&) { return names(robot_feature_names()); });
}

}  // namespace mrta::python
