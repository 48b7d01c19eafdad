// What is registered, as `mrta planners`, `mrta allocators` and `mrta agents` list it:
//   planners(), allocators() -> {name: one-line summary}
//   agents() -> {name: {"summary", "any_robots", "options": {key: {"default", "description"}}}}
#include <pybind11/stl.h>

#include "agents/registry.hpp"
#include "python/bindings.hpp"
#include "solvers/allocator.hpp"
#include "solvers/planner.hpp"

namespace mrta::python {

void bind_registry(py::module_& m) {
  m.def("planners", [] {
    py::dict out;
    for (const auto& name : planner_names()) out[py::str(name)] = std::string(planner_summary(name));
    return out;
  });
  m.def("allocators", [] {
    py::dict out;
    for (const auto& name : allocator_names()) out[py::str(name)] = std::string(allocator_summary(name));
    return out;
  });
  m.def("agents", [] {
    py::dict out;
    for (const auto& name : agent_names()) {
      const AgentSpec& spec = agent_spec(name);
      py::dict options;
      for (const auto& option : spec.options) {
        py::dict entry;
        entry["default"] = std::string(option.default_value);
        entry["description"] = std::string(option.description);
        options[py::str(std::string(option.key))] = entry;
      }
      py::dict entry;
      entry["summary"] = std::string(spec.summary);
      entry["any_robots"] = spec.any_robots;
      entry["options"] = options;
      out[py::str(name)] = entry;
    }
    return out;
  });
}

}  // namespace mrta::python
