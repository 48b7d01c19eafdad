// mrta's agents from Python: a PyTorch policy's weights into an mrta checkpoint,
// so `mrta solve --agent`, `mrta bench ... --agent` and mrta.solve(agent=...) run it
// in C++, and a C++ agent's logits back out to check the export.
//
//   agent_parameters(name, robots=3, options={}) -> {parameter: (rows, cols)}, in order
//     (linear layers: weight (in, out) with y = x·W + b, bias (1, out): a torch Linear's
//     weight transposed and its bias as one row)
//   save_agent(path, name, parameters, robots=3, options={}): the agent `name` with exactly
//     these parameters (float arrays of the listed shapes), written as a checkpoint
//     (agents/checkpoint.hpp) without a training record
//   agent_logits(agent, obs (M, N, F), robots=None (M, K, G)) -> float64 (M, N, K): the forward
//     of a checkpoint file, a training folder or a shipped model name
#include <pybind11/numpy.h>
#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include <filesystem>
#include <map>
#include <string>

#include "agents/registry.hpp"
#include "learners/agent_allocator.hpp"
#include "python/arrays.hpp"
#include "python/bindings.hpp"

namespace mrta::python {

namespace {

std::unique_ptr<Agent> make(const std::string& name, int robots, const AgentOptions& options) {
  if (robots < 1) throw py::value_error("robots must be >= 1, got " + std::to_string(robots));
  AgentDims dims;
  dims.robots = robots;
  return make_agent(name, dims, options);
}

std::string shape_of(const RowMatrix& m) { return "(" + std::to_string(m.rows()) + ", " + std::to_string(m.cols()) + ")"; }

py::dict parameters_of(const std::string& name, int robots, const AgentOptions& options) {
  auto agent = make(name, robots, options);
  py::dict out;
  for (const ParamRef& p : agent->parameters()) out[py::str(p.name)] = py::make_tuple(p.value->rows(), p.value->cols());
  return out;
}

void save(const std::filesystem::path& path, const std::string& name, const py::dict& parameters, int robots,
          const AgentOptions& options) {
  auto agent = make(name, robots, options);
  std::size_t matched = 0;
  for (const ParamRef& p : agent->parameters()) {
    if (!parameters.contains(p.name)) throw py::value_error("parameters has no '" + p.name + "' " + shape_of(*p.value));
    const std::string label = "parameters['" + p.name + "']";
    const int rows = static_cast<int>(p.value->rows()), cols = static_cast<int>(p.value->cols());
    const py::array value = py::array::ensure(parameters[py::str(p.name)]);
    // (rows, cols) exactly, or (cols,) for a one-row bias: never a reshape that would hide a missing transpose.
    const bool exact = value && value.ndim() == 2 && value.shape(0) == rows && value.shape(1) == cols;
    const bool bias = value && value.ndim() == 1 && rows == 1 && value.shape(0) == cols;
    if (!exact && !bias)
      throw py::value_error(label + " must have shape " + shape_of(*p.value) +
                            (rows == 1 ? " or (" + std::to_string(cols) + ",)" : "") + ", got " +
                            (value ? shape_text(value) : std::string(py::str(parameters[py::str(p.name)].get_type()))));
    const Batch values = batch_from(value.attr("reshape")(1, rows, cols), label, 1, rows, cols);
    *p.value = values.data;
    ++matched;
  }
  if (matched != parameters.size()) {
    std::string extra;
    for (const auto& [key, value] : parameters) {
      const std::string k = py::str(key);
      bool known = false;
      for (const ParamRef& p : agent->parameters()) known = known || p.name == k;
      if (!known) extra += (extra.empty() ? "" : ", ") + k;
    }
    throw py::value_error("parameters has entries " + name + " does not: " + extra);
  }
  agent->save(path);
}

py::array_t<double> logits(const py::object& spec, py::handle obs_array, py::handle robots_array) {
  const std::string path = py::module_::import("os").attr("fspath")(spec).cast<std::string>();
  auto agent = resolve_agent(path, default_models_dir());
  const py::array obs_view = py::array::ensure(obs_array);
  if (!obs_view || obs_view.ndim() != 3) throw py::value_error("obs must be a float array (M, N, F)");
  const int m = static_cast<int>(obs_view.shape(0)), n = static_cast<int>(obs_view.shape(1));
  const Batch obs = batch_from(obs_view, "obs", m, n, agent->dims().features);
  Batch robots;
  if (!robots_array.is_none()) {
    const py::array view = py::array::ensure(robots_array);
    if (!view || view.ndim() != 3) throw py::value_error("robots must be a float array (M, K, G)");
    robots = batch_from(view, "robots", m, static_cast<int>(view.shape(1)), static_cast<int>(view.shape(2)));
  } else {
    if (agent->any_robots()) throw py::value_error(path + " takes any K: give robots (M, K, G) tokens");
    robots = Batch(m, agent->dims().robots, agent->dims().robot_features);
  }
  const Batch& out = agent->forward(obs, robots);
  return float64_array(out.data.data(), {m, n, out.c});
}

}  // namespace

void bind_agent(py::module_& m) {
  m.def("agent_parameters", &parameters_of, py::arg("name"), py::kw_only(), py::arg("robots") = 3,
        py::arg("options") = AgentOptions{}, "The parameters agent `name` has: {name: (rows, cols)}");
  m.def("save_agent", &save, py::arg("path"), py::arg("name"), py::arg("parameters"), py::kw_only(),
        py::arg("robots") = 3, py::arg("options") = AgentOptions{},
        "Write agent `name` with the given parameters as an mrta checkpoint");
  m.def("agent_logits", &logits, py::arg("agent"), py::arg("obs"), py::arg("robots") = py::none(),
        "Logits (M, N, K) of an mrta agent (checkpoint, training folder or shipped model) on obs (M, N, F)");
}

}  // namespace mrta::python
