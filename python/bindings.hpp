// The parts of the _mrta extension module, one file each; python/module.cpp
// calls them in order. The Python package python/mrta/ wraps them.
#pragma once

#include <pybind11/pybind11.h>

namespace mrta::python {

namespace py = pybind11;

void bind_instance(py::module_& m);  // Instance, load_instance, generate
void bind_env(py::module_& m);       // EnvCore: TaskAllocationEnv with NumPy in and out
void bind_solve(py::module_& m);     // solve (mrta solve --json as a dict), score
void bind_registry(py::module_& m);  // planners, allocators, agents

}  // namespace mrta::python
